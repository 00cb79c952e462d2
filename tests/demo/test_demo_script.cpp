// The demo's headless scripted mode, run as a user would run it: the built
// freecut_demo on a (private) X display, then its screenshot, report and
// exported pieces read back.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "gltf_validation.h"
#include "run_command.h"
#include "test_support.h"
#include "xvfb_display.h"

namespace freecut::test {
namespace {

// Two strokes with the default camera at 1280x720: a wavy one across the
// middle of the view (frame 10), a straight vertical one (frame 40).
constexpr const char* kTwoStrokes = R"({"frames": 80, "strokes": [
  {"frame": 10, "points": [[80, 380], [400, 372], [700, 368], [1000, 372], [1200, 380]], "mode": "freeform"},
  {"frame": 40, "points": [[700, 120], [720, 650]], "mode": "line"}]})";

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    [[nodiscard]] std::tuple<int, int, int> at(int x, int y) const {
        const std::size_t i =
            3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
};

Image readPng(const std::filesystem::path& path) {
    Image image;
    int channels = 0;
    unsigned char* pixels = stbi_load(path.string().c_str(), &image.width, &image.height, &channels, 3);
    if (!pixels) return image;
    image.rgb.assign(pixels,
                     pixels + 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
    stbi_image_free(pixels);
    return image;
}

class DemoScript : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!ensureDisplay().ok) return;
        // One folder per process: ctest runs each test of this suite in its own process, in parallel.
        dir_ = scratchDir() / ("demo_script_" + std::to_string(getpid()));
        std::error_code ignored;
        std::filesystem::remove_all(dir_, ignored);
        std::filesystem::create_directories(dir_, ignored);
        std::ofstream(dir_ / "two.json") << kTwoStrokes;
        run_ = runCommand(FREECUT_DEMO_EXE, "--script " + shellQuoted((dir_ / "two.json").string()) + " --screenshot " +
                                                shellQuoted((dir_ / "shot.png").string()) + " --export " +
                                                shellQuoted((dir_ / "pieces.glb").string()) + " --report " +
                                                shellQuoted((dir_ / "report.json").string()) + " --size 1280x720");
        std::ifstream in(dir_ / "report.json");
        report_ = nlohmann::json::parse(in, nullptr, false);
    }

    static void TearDownTestSuite() {
        std::error_code ignored;
        std::filesystem::remove_all(dir_, ignored);
    }

    void SetUp() override {
        FREECUT_REQUIRE_DISPLAY();
        ASSERT_EQ(run_.exitCode, 0) << run_.err;
        ASSERT_FALSE(report_.is_discarded()) << "report.json is not JSON";
    }

    static inline std::filesystem::path dir_;
    static inline RunResult run_;
    static inline nlohmann::json report_;
};

TEST_F(DemoScript, ReportShowsBothStrokesCuttingAndThePieces) {
    EXPECT_EQ(report_["frames"], 80);
    ASSERT_EQ(report_["cut_frames"].size(), 2u) << "each stroke cut at least one object";
    EXPECT_EQ(report_["cut_frames"][0]["frame"], 10);
    EXPECT_EQ(report_["cut_frames"][1]["frame"], 40);
    EXPECT_GE(report_["cuts"].get<int>(), 2);
    EXPECT_GE(report_["pieces"].get<int>(), 2 * report_["cuts"].get<int>() - 1) << "a cut object leaves >= 2 pieces";
    EXPECT_GT(report_["entities"].get<int>(), report_["pieces"].get<int>()) << "table and ground stay";
    ASSERT_EQ(report_["cut_ms"].size(), 2u);
    for (const nlohmann::json& cut : report_["cut_frames"]) {
        EXPECT_GT(cut["cut_ms"].get<double>(), 0.0);
        EXPECT_GE(cut["frame_ms"].get<double>(), cut["cut_ms"].get<double>()) << "the cut happens inside its frame";
    }
    EXPECT_GT(report_["frame_ms"]["median"].get<double>(), 0.0);
    EXPECT_GE(report_["frame_ms"]["max"].get<double>(), report_["frame_ms"]["median"].get<double>());
    EXPECT_GT(report_["gpu_uploads"].get<int>(), report_["pieces"].get<int>() / 2);
}

TEST_F(DemoScript, ScreenshotHasManyColoursAndTheOverlay) {
    const Image shot = readPng(dir_ / "shot.png");
    ASSERT_EQ(shot.width, 1280);
    ASSERT_EQ(shot.height, 720);
    std::set<std::tuple<int, int, int>> colours;
    for (int y = 0; y < shot.height; y += 2) {
        for (int x = 0; x < shot.width; x += 2) colours.insert(shot.at(x, y));
    }
    EXPECT_GT(colours.size(), 500u) << "lit, textured objects, pieces and the overlay";
    // The overlay panel: mostly ImGui's near-black neutral background, with light text.
    const nlohmann::json rect = report_["overlay_rect"];
    const int x0 = rect[0].get<int>(), y0 = rect[1].get<int>();
    const int x1 = x0 + rect[2].get<int>(), y1 = y0 + rect[3].get<int>();
    ASSERT_GT(x1 - x0, 100);
    ASSERT_GT(y1 - y0, 100);
    std::size_t panel = 0, text = 0, total = 0;
    for (int y = y0; y < std::min(y1, shot.height); ++y) {
        for (int x = x0; x < std::min(x1, shot.width); ++x) {
            const auto [r, g, b] = shot.at(x, y);
            panel += r < 45 && g < 45 && b < 60;
            text += r > 200 && g > 200 && b > 200;
            ++total;
        }
    }
    EXPECT_GT(panel, total / 3) << "the panel's background";
    EXPECT_GT(text, 200u) << "the panel's text";
}

TEST_F(DemoScript, ExportedPiecesPassTheKhronosValidatorAndASecondReader) {
    FREECUT_REQUIRE_VALIDATOR();
    expectFileAcceptedByThirdPartyTools(dir_ / "pieces.glb");
}

TEST_F(DemoScript, ExportedPiecesAreClosedSolids) {
    const gltf::ReadNodesResult read = gltf::readGltfNodes((dir_ / "pieces.glb").string());
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.nodes.size(), report_["pieces"].get<std::size_t>());
    EXPECT_EQ(report_["export"]["pieces"], report_["pieces"]);
    for (const gltf::NodeMesh& node : read.nodes) {
        EXPECT_TRUE(isClosed(node.mesh)) << node.name;
        EXPECT_GT(signedVolume(node.mesh), 0.0) << node.name;
    }
}

TEST(DemoCommandLine, BadArgumentsAreRefusedWithAMessage) {
    const RunResult unknown = runCommand(FREECUT_DEMO_EXE, "--frobnicate");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("--frobnicate"), std::string::npos);
    const RunResult size = runCommand(FREECUT_DEMO_EXE, "--script x.json --size 12by5");
    EXPECT_EQ(size.exitCode, 2);
    EXPECT_NE(size.err.find("--size"), std::string::npos);
    const RunResult orphan = runCommand(FREECUT_DEMO_EXE, "--screenshot a.png");
    EXPECT_EQ(orphan.exitCode, 2);
}

TEST(DemoCommandLine, MissingOrBadScriptIsABadInputError) {
    const std::filesystem::path dir = scratchDir() / "demo_bad_script";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "bad.json") << R"({"frames": 10, "strokes": [{"frame": 12, "points": [[0, 0], [5, 5]]}]})";
    const RunResult bad = runCommand(FREECUT_DEMO_EXE, "--script " + shellQuoted((dir / "bad.json").string()));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("frame"), std::string::npos) << bad.err;
    const RunResult missing = runCommand(FREECUT_DEMO_EXE, "--script " + shellQuoted((dir / "none.json").string()));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("none.json"), std::string::npos) << missing.err;
}

TEST(DemoCommandLine, WithoutADisplayItSaysSoInOneLineWithTheHeadlessCommand) {
    const RunResult run = runCommand("env", "-u DISPLAY -u WAYLAND_DISPLAY " + shellQuoted(FREECUT_DEMO_EXE));
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.err.find("no display"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("xvfb-run"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
}

}  // namespace
}  // namespace freecut::test
