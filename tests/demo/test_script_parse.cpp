// The script file format and the command line, parsed without running the game.
#include <gtest/gtest.h>

#include "command_line.h"
#include "script.h"

namespace freecut::demo {
namespace {

TEST(DemoScriptFormat, ReadsFramesStrokesAndModes) {
    const ScriptResult parsed = parseScript(
        R"({"frames": 30, "strokes": [{"frame": 3, "points": [[1, 2], [3, 4], [5, 6]]},
                                       {"frame": 29, "points": [[0, 0], [9, 9]], "mode": "line"}]})",
        "test");
    ASSERT_TRUE(parsed.ok) << parsed.error;
    EXPECT_EQ(parsed.script.frames, 30);
    ASSERT_EQ(parsed.script.strokes.size(), 2u);
    EXPECT_EQ(parsed.script.strokes[0].mode, StrokeMode::Freeform);
    EXPECT_EQ(parsed.script.strokes[0].points[2], glm::dvec2(5, 6));
    EXPECT_EQ(parsed.script.strokes[1].mode, StrokeMode::Line);
}

TEST(DemoScriptFormat, RefusesWhatItCannotRun) {
    const char* bad[] = {
        "not json",
        R"({"frames": 0})",
        R"({"frames": 5, "strokes": [{"frame": 5, "points": [[0, 0], [1, 1]]}]})",
        R"({"frames": 5, "strokes": [{"frame": 1, "points": [[0, 0]]}]})",
        R"({"frames": 5, "strokes": [{"frame": 1, "points": [[0, 0], [1, "a"]]}]})",
        R"({"frames": 5, "strokes": [{"frame": 1, "points": [[0, 0], [1, 1]], "mode": "zigzag"}]})",
        R"({"frames": 5, "strokes": {}})",
    };
    for (const char* text : bad) {
        const ScriptResult parsed = parseScript(text, "script.json");
        EXPECT_FALSE(parsed.ok) << text;
        EXPECT_EQ(parsed.error.rfind("script.json: ", 0), 0u) << parsed.error;
    }
}

TEST(DemoCommandLineParse, SizeAndOutputs) {
    const char* argv[] = {"demo", "--script", "s.json", "--size", "640x360", "--report", "r.json"};
    const ParseResult parsed = parseCommandLine(7, argv);
    ASSERT_TRUE(parsed.ok) << parsed.error;
    EXPECT_EQ(parsed.args.width, 640);
    EXPECT_EQ(parsed.args.height, 360);
    EXPECT_EQ(parsed.args.report, "r.json");
    const char* zero[] = {"demo", "--size", "0x360"};
    EXPECT_FALSE(parseCommandLine(3, zero).ok);
    const char* dangling[] = {"demo", "--script"};
    EXPECT_FALSE(parseCommandLine(2, dangling).ok);
}

}  // namespace
}  // namespace freecut::demo
