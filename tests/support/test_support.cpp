#include "test_support.h"

#include <cstdlib>

namespace freecut::test {

std::filesystem::path sharedMeshesDir() {
    if (const char* env = std::getenv("FREECUT_SHARED_MESHES"); env != nullptr && *env != '\0') {
        return env;
    }
    return FREECUT_SHARED_MESHES;
}

bool sharedMeshesAvailable() {
    std::error_code ec;
    return std::filesystem::is_directory(sharedMeshesDir(), ec);
}

std::filesystem::path sharedMesh(const std::string& name) { return sharedMeshesDir() / name; }
std::filesystem::path assetPath(const std::string& name) { return std::filesystem::path(FREECUT_ASSETS_DIR) / name; }
std::filesystem::path testDataPath(const std::string& name) { return std::filesystem::path(FREECUT_TEST_DATA) / name; }

std::filesystem::path scratchDir() {
    auto dir = std::filesystem::path(FREECUT_BINARY_DIR) / "test-scratch";
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace freecut::test
