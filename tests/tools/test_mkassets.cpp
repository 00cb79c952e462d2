// mkassets is deterministic and the committed assets are its current output.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.h"

namespace {

std::vector<char> bytesOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

#ifdef FREECUT_MKASSETS_EXE
TEST(MkAssets, RegeneratedAssetsEqualTheCommittedOnesByteForByte) {
    const std::filesystem::path out = freecut::test::scratchDir() / "mkassets";
    std::filesystem::remove_all(out);
    std::filesystem::create_directories(out);
    const std::string command = std::string("\"") + FREECUT_MKASSETS_EXE + "\" \"" + out.string() + "\" > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    int compared = 0;
    for (const auto& entry : std::filesystem::directory_iterator(out)) {
        const std::filesystem::path committed = freecut::test::assetPath(entry.path().filename().string());
        ASSERT_TRUE(std::filesystem::exists(committed)) << committed << " is not committed (run mkassets)";
        EXPECT_TRUE(bytesOf(entry.path()) == bytesOf(committed))
            << entry.path().filename() << " differs from assets/: re-run tools/mkassets and commit";
        ++compared;
    }
    EXPECT_GE(compared, 8);
}
#endif

}  // namespace
