#pragma once
// Shared helpers for the GoogleTest suites: where test data lives, and a skip
// for tests that read ../shared/meshes (absent in a user's own clone).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace freecut::test {

/// ../shared/meshes beside the checkout (compiled in), or FREECUT_SHARED_MESHES from the environment.
std::filesystem::path sharedMeshesDir();
bool sharedMeshesAvailable();
std::filesystem::path sharedMesh(const std::string& name);
std::filesystem::path assetPath(const std::string& name);     ///< the project's assets/
std::filesystem::path testDataPath(const std::string& name);  ///< tests/data/
std::filesystem::path scratchDir();                           ///< a per-run folder under the build tree

}  // namespace freecut::test

/// Skips the current test with a clear message when ../shared/meshes is absent.
#define FREECUT_REQUIRE_SHARED_MESHES()                                                       \
    do {                                                                                      \
        if (!::freecut::test::sharedMeshesAvailable()) {                                      \
            GTEST_SKIP() << "shared test meshes not found at "                                \
                         << ::freecut::test::sharedMeshesDir()                                \
                         << " (they live beside the checkout in ../shared/meshes)";           \
        }                                                                                     \
    } while (false)
