// Stroke files: the documented forms parse to the right values, writing
// round-trips bit for bit, and every malformed input gives an error that
// names the file and the JSON path (or byte) of the problem.

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "freecut/io/stroke_io.h"
#include "test_support.h"

namespace freecut::io {
namespace {

std::string strokeFile(const std::string& name) { return test::testDataPath("strokes/" + name).string(); }

/// The stroke.md screen example, with pieces replaceable for the malformed cases.
std::string screenJson(const std::string& camera = R"("eye": [0.0, 0.1, 0.6], "target": [0.0, 0.1, 0.0],
        "up": [0.0, 1.0, 0.0], "projection": "perspective", "fov_y_deg": 45.0, "viewport": [1280, 720])",
                       const std::string& rest = R"("points": [[120, 400], [300, 380], [640, 300], [1100, 330]])") {
    return "{\"camera\": {" + camera + "}, " + rest + "}";
}

std::string worldJson(const std::string& rest = "") {
    return R"({"curve": [[-1.0, 0.2, 0.5], [0.0, 0.0, 0.5], [1.0, 0.3, 0.5]], "direction": [0.0, 0.0, -1.0])" +
           (rest.empty() ? "" : ", " + rest) + "}";
}

/// "[a, b, ...]" (built by appending: GCC 12 warns falsely on "[" + string).
std::string jsonArray(std::initializer_list<std::string> items) {
    std::string array("[");
    for (const std::string& item : items) {
        array.append(array.size() > 1 ? ", " : "").append(item);
    }
    return array.append("]");
}

TEST(StrokeFile, ScreenPerspectiveExample) {
    const StrokeFileResult result = readStrokeFile(strokeFile("screen_perspective.json"));
    ASSERT_TRUE(result.ok) << result.error;
    ASSERT_EQ(result.strokes.size(), 1u);
    const Stroke& stroke = result.strokes[0];
    ASSERT_EQ(stroke.kind, Stroke::Kind::Screen);
    const Camera& camera = stroke.screen.camera;
    EXPECT_EQ(camera.eye, glm::dvec3(0.0, 0.1, 0.6));
    EXPECT_EQ(camera.target, glm::dvec3(0.0, 0.1, 0.0));
    EXPECT_EQ(camera.up, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_EQ(camera.projection, Projection::Perspective);
    EXPECT_EQ(camera.fovYDeg, 45.0);
    EXPECT_EQ(camera.viewport, glm::dvec2(1280.0, 720.0));
    const std::vector<glm::dvec2> points = {{120, 400}, {300, 380}, {640, 300}, {1100, 330}};
    EXPECT_EQ(stroke.screen.points, points);
    EXPECT_EQ(stroke.screen.mode, StrokeMode::Freeform);
    EXPECT_EQ(stroke.screen.tolerancePx, 1.0);  // the default
    EXPECT_FALSE(stroke.screen.interpolate);
    EXPECT_TRUE(result.error.empty());
}

TEST(StrokeFile, ScreenOrthographicLine) {
    const StrokeFileResult result = readStrokeFile(strokeFile("screen_orthographic_line.json"));
    ASSERT_TRUE(result.ok) << result.error;
    const ScreenStroke& stroke = result.strokes.at(0).screen;
    EXPECT_EQ(stroke.camera.projection, Projection::Orthographic);
    EXPECT_EQ(stroke.camera.orthoHeight, 1.5);
    EXPECT_EQ(stroke.camera.viewport, glm::dvec2(800.0, 600.0));
    EXPECT_EQ(stroke.points.front(), glm::dvec2(10.5, 20.25));
    EXPECT_EQ(stroke.mode, StrokeMode::Line);
    EXPECT_EQ(stroke.tolerancePx, 0.5);
}

TEST(StrokeFile, WorldForm) {
    const StrokeFileResult result = readStrokeFile(strokeFile("world_interpolate.json"));
    ASSERT_TRUE(result.ok) << result.error;
    const Stroke& stroke = result.strokes.at(0);
    ASSERT_EQ(stroke.kind, Stroke::Kind::World);
    const std::vector<glm::dvec3> curve = {{-1.0, 0.2, 0.5}, {0.0, 0.0, 0.5}, {1.0, 0.3, 0.5}};
    EXPECT_EQ(stroke.world.curve, curve);
    EXPECT_EQ(stroke.world.direction, glm::dvec3(0.0, 0.0, -1.0));
    EXPECT_EQ(stroke.world.tolerance, 0.002);
    EXPECT_TRUE(stroke.world.interpolate);

    const StrokeFileResult defaults = parseStrokeJson(worldJson(), "w.json");
    ASSERT_TRUE(defaults.ok) << defaults.error;
    EXPECT_EQ(defaults.strokes[0].world.tolerance, 0.0);  // 0: 1e-3 of the length, at fitting time
    EXPECT_FALSE(defaults.strokes[0].world.interpolate);
    EXPECT_EQ(defaults.strokes[0].world.mode, StrokeMode::Freeform);
}

TEST(StrokeFile, ArrayOfStrokesInOrder) {
    const StrokeFileResult result = readStrokeFile(strokeFile("puzzle_three_strokes.json"));
    ASSERT_TRUE(result.ok) << result.error;
    ASSERT_EQ(result.strokes.size(), 3u);
    EXPECT_EQ(result.strokes[0].kind, Stroke::Kind::World);
    EXPECT_EQ(result.strokes[0].world.curve.front(), glm::dvec3(-1.0, 0.0, 0.5));
    EXPECT_EQ(result.strokes[1].world.curve.front(), glm::dvec3(0.0, -1.0, 0.5));
    EXPECT_EQ(result.strokes[1].world.mode, StrokeMode::Line);
    EXPECT_EQ(result.strokes[2].kind, Stroke::Kind::Screen);
    EXPECT_EQ(result.strokes[2].screen.camera.fovYDeg, 60.0);  // an integer in the file
}

TEST(StrokeFile, WritingRoundTripsExactly) {
    Stroke screen;
    screen.kind = Stroke::Kind::Screen;
    screen.screen.camera.eye = {0.1, 1.0 / 3.0, -2e-300};
    screen.screen.camera.target = {std::nextafter(1.0, 2.0), -0.0, 5e300};
    screen.screen.camera.up = {0.0, 1.0, 1e-17};
    screen.screen.camera.fovYDeg = 33.333333333333336;
    screen.screen.camera.viewport = {1920.0, 1080.5};
    screen.screen.points = {{0.1, 0.2}, {1e5 / 7.0, 3.0}, {-4.0, 123456789.125}};
    screen.screen.mode = StrokeMode::Line;
    screen.screen.tolerancePx = 0.0;

    Stroke ortho = screen;
    ortho.screen.camera.projection = Projection::Orthographic;
    ortho.screen.camera.orthoHeight = 0.7;
    ortho.screen.mode = StrokeMode::Freeform;

    Stroke world;
    world.world.curve = {{0.1, 0.2, 0.3}, {2.0 / 3.0, -1e-9, 7.0}};
    world.world.direction = {0.3, -0.4, 0.5};
    world.world.tolerance = 1e-6;
    world.world.interpolate = true;

    const StrokeFileResult back = parseStrokeJson(strokesToJson({screen, ortho, world}), "round trip");
    ASSERT_TRUE(back.ok) << back.error;
    ASSERT_EQ(back.strokes.size(), 3u);
    const Camera& camera = back.strokes[0].screen.camera;
    EXPECT_EQ(camera.eye, screen.screen.camera.eye);
    EXPECT_EQ(camera.target, screen.screen.camera.target);
    EXPECT_TRUE(std::signbit(camera.target.y));
    EXPECT_EQ(camera.up, screen.screen.camera.up);
    EXPECT_EQ(camera.fovYDeg, screen.screen.camera.fovYDeg);
    EXPECT_EQ(camera.viewport, screen.screen.camera.viewport);
    EXPECT_EQ(back.strokes[0].screen.points, screen.screen.points);
    EXPECT_EQ(back.strokes[0].screen.mode, StrokeMode::Line);
    EXPECT_EQ(back.strokes[0].screen.tolerancePx, 0.0);
    EXPECT_EQ(back.strokes[1].screen.camera.projection, Projection::Orthographic);
    EXPECT_EQ(back.strokes[1].screen.camera.orthoHeight, 0.7);
    EXPECT_EQ(back.strokes[2].world.curve, world.world.curve);
    EXPECT_EQ(back.strokes[2].world.direction, world.world.direction);
    EXPECT_EQ(back.strokes[2].world.tolerance, 1e-6);
    EXPECT_TRUE(back.strokes[2].world.interpolate);

    const StrokeFileResult single = parseStrokeJson(strokeToJson(world), "single");
    ASSERT_TRUE(single.ok) << single.error;
    EXPECT_EQ(single.strokes.size(), 1u);
    EXPECT_EQ(single.strokes[0].world.curve, world.world.curve);
}

TEST(StrokeFile, WrittenFileIsTheDocumentedForm) {
    const StrokeFileResult example = readStrokeFile(strokeFile("screen_perspective.json"));
    ASSERT_TRUE(example.ok);
    const std::string json = strokeToJson(example.strokes[0]);
    for (const char* key : {"\"camera\"", "\"eye\"", "\"fov_y_deg\"", "\"viewport\"", "\"points\"", "\"mode\""}) {
        EXPECT_NE(json.find(key), std::string::npos) << key;
    }
    EXPECT_EQ(json.find("ortho_height"), std::string::npos);  // only the projection's own parameter
    const auto path = test::scratchDir() / "written_stroke.json";
    std::ofstream(path) << json;
    const StrokeFileResult reread = readStrokeFile(path.string());
    ASSERT_TRUE(reread.ok) << reread.error;
    EXPECT_EQ(reread.strokes[0].screen.points, example.strokes[0].screen.points);
}

struct Malformed {
    const char* what;
    std::string json;
    std::string expected;  ///< must appear in the error, after "bad.json: "
};

std::vector<Malformed> malformedCases() {
    const std::string camera = R"("eye": [0, 0, 1], "target": [0, 0, 0], "up": [0, 1, 0], "viewport": [640, 480])";
    const std::string points = R"("points": [[0, 0], [10, 10]])";
    return {
        // Broken JSON.
        {"empty text", "", "invalid JSON at byte 0"},
        {"unclosed object", "{\"curve\": [[0, 0, 0]", "invalid JSON at byte"},
        {"trailing comma", R"({"curve": [[0,0,0],[1,0,0]], "direction": [0,0,-1],})", "invalid JSON at byte 51"},
        {"trailing garbage", worldJson() + " x", "invalid JSON at byte"},
        {"NaN literal", R"({"curve": [[0, NaN, 0], [1, 0, 0]], "direction": [0, 0, -1]})", "invalid JSON at byte"},
        {"comment", "// a stroke\n" + worldJson(), "invalid JSON at byte"},
        // Document shape.
        {"number root", "42", "expected a stroke object or an array of strokes"},
        {"empty array", "[]", "strokes: expected at least one stroke"},
        {"array of numbers", "[1]", "strokes[0]: expected a stroke object"},
        {"neither form", R"({"mode": "line"})", "stroke: expected a screen stroke (camera, points) or a world stroke"},
        {"both forms", R"({"camera": {}, "curve": []})", "stroke: mixes the screen form"},
        // Unknown keys, at every level.
        {"unknown top-level key", worldJson(R"("colour": "red")"), "stroke.colour: unknown key in a world stroke"},
        {"unknown key without a form", R"({"colour": "red"})", "stroke.colour: unknown key"},
        {"unknown camera key", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45, "fovy": 45)"),
         "stroke.camera.fovy: unknown key in a camera"},
        {"world key in screen form", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45)",
                                                points + R"(, "tolerance": 1)"),
         "stroke.tolerance: unknown key in a screen stroke"},
        {"interpolate is world-only", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45)",
                                                 points + R"(, "interpolate": true)"),
         "stroke.interpolate: unknown key in a screen stroke"},
        {"screen key in world form", worldJson(R"("tolerance_px": 1)"), "stroke.tolerance_px: unknown key in a world stroke"},
        {"duplicate key", R"({"curve": [[0,0,0],[1,0,0]], "direction": [0,0,-1], "direction": [0,0,1]})",
         "stroke.direction: duplicate key"},
        {"duplicate nested key", screenJson(camera + R"(, "eye": [0, 0, 2], "projection": "perspective", "fov_y_deg": 45)"),
         "stroke.camera.eye: duplicate key"},
        // Missing keys.
        {"missing direction", R"({"curve": [[0,0,0],[1,0,0]]})", "stroke.direction: missing required key"},
        {"missing points", R"({"camera": {}})", "stroke.points: missing required key"},
        {"missing projection", screenJson(camera, points), "stroke.camera.projection: missing required key"},
        {"missing fov", screenJson(camera + R"(, "projection": "perspective")", points),
         "stroke.camera.fov_y_deg: missing required key"},
        {"missing ortho height", screenJson(camera + R"(, "projection": "orthographic")", points),
         "stroke.camera.ortho_height: missing required key"},
        {"missing eye", screenJson(R"("target": [0, 0, 0], "up": [0, 1, 0], "viewport": [640, 480], "projection": "perspective", "fov_y_deg": 45)", points),
         "stroke.camera.eye: missing required key"},
        {"other projection's parameter", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45, "ortho_height": 2)", points),
         "stroke.camera.ortho_height: not used by a perspective camera"},
        // Wrong types.
        {"fov as a string in an array",
         jsonArray({worldJson(), screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": "45")", points)}),
         "strokes[1].camera.fov_y_deg: expected a number"},
        {"camera not an object", R"({"camera": [1, 2], "points": [[0, 0], [1, 1]]})", "stroke.camera: expected an object"},
        {"points not an array", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45)", R"("points": 5)"),
         "stroke.points: expected an array of at least 2 points of 2 numbers"},
        {"3D screen point", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45)", R"("points": [[0, 0], [1, 1], [2, 2, 2]])"),
         "stroke.points[2]: expected an array of 2 numbers"},
        {"string coordinate", R"({"curve": [[0,0,0],[1,"0",0]], "direction": [0,0,-1]})", "stroke.curve[1][1]: expected a number"},
        {"boolean coordinate", R"({"curve": [[0,0,0],[1,0,0]], "direction": [0,true,-1]})", "stroke.direction[1]: expected a number"},
        {"NaN as a string", R"({"curve": [[0,0,0],[1,0,0]], "direction": [0,"NaN",-1]})", "stroke.direction[1]: expected a number"},
        {"2D direction", R"({"curve": [[0,0,0],[1,0,0]], "direction": [0,-1]})", "stroke.direction: expected an array of 3 numbers"},
        {"mode as a number", worldJson(R"("mode": 1)"), R"(stroke.mode: expected "freeform" or "line")"},
        {"unknown mode", worldJson(R"("mode": "curvy")"), R"(stroke.mode: expected "freeform" or "line")"},
        {"unknown projection", screenJson(camera + R"(, "projection": "fisheye")", points),
         R"(stroke.camera.projection: expected "perspective" or "orthographic")"},
        {"interpolate as a string", worldJson(R"("interpolate": "yes")"), "stroke.interpolate: expected true or false"},
        {"tolerance as null", worldJson(R"("tolerance": null)"), "stroke.tolerance: expected a number"},
        // Numbers out of range.
        {"overflowing number", R"({"curve": [[0,0,0],[1,0,0]], "direction": [0,1e999,-1]})",
         "stroke.direction[1]: expected a finite number, got 1e999 (byte 45)"},
        {"overflowing number in an array",
         jsonArray({worldJson(), R"({"curve": [[0,0,0],[-1e400,0,0]], "direction": [0,0,-1]})"}),
         "strokes[1].curve[1][0]: expected a finite number, got -1e400"},
        {"zero width", screenJson(R"("eye": [0, 0, 1], "target": [0, 0, 0], "up": [0, 1, 0], "viewport": [0, 480], "projection": "perspective", "fov_y_deg": 45)", points),
         "stroke.camera.viewport[0]: expected a positive width"},
        {"fov 180", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 180)", points),
         "stroke.camera.fov_y_deg: expected a number between 0 and 180"},
        {"negative ortho height", screenJson(camera + R"(, "projection": "orthographic", "ortho_height": -1)", points),
         "stroke.camera.ortho_height: expected a positive number"},
        {"negative pixel tolerance", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45)", points + R"(, "tolerance_px": -0.5)"),
         "stroke.tolerance_px: expected a number >= 0"},
        {"zero world tolerance", worldJson(R"("tolerance": 0)"), "stroke.tolerance: expected a positive number"},
        // Too few points.
        {"one screen point", screenJson(camera + R"(, "projection": "perspective", "fov_y_deg": 45)", R"("points": [[1, 2]])"),
         "stroke.points: expected an array of at least 2 points of 2 numbers, got 1"},
        {"empty curve", R"({"curve": [], "direction": [0,0,-1]})", "stroke.curve: expected an array of at least 2 points of 3 numbers, got 0"},
    };
}

TEST(StrokeFile, EveryMalformedInputNamesItsPath) {
    for (const Malformed& c : malformedCases()) {
        const StrokeFileResult result = parseStrokeJson(c.json, "bad.json");
        EXPECT_FALSE(result.ok) << c.what;
        EXPECT_TRUE(result.strokes.empty()) << c.what;
        EXPECT_EQ(result.error.rfind("bad.json: ", 0), 0u) << c.what << ": " << result.error;
        EXPECT_NE(result.error.find(c.expected), std::string::npos)
            << c.what << "\n  expected: " << c.expected << "\n  got:      " << result.error;
    }
}

TEST(StrokeFile, TheDocumentedExamplesAreValid) {
    // Sanity for the malformed cases: their valid bases parse.
    EXPECT_TRUE(parseStrokeJson(screenJson(), "s").ok) << parseStrokeJson(screenJson(), "s").error;
    EXPECT_TRUE(parseStrokeJson(worldJson(), "w").ok);
    EXPECT_TRUE(parseStrokeJson(jsonArray({worldJson(), screenJson()}), "a").ok);
}

TEST(StrokeFile, FileErrorsNameTheFile) {
    const std::string missing = strokeFile("does_not_exist.json");
    const StrokeFileResult absent = readStrokeFile(missing);
    EXPECT_FALSE(absent.ok);
    EXPECT_EQ(absent.error, missing + ": cannot open file");

    const std::string broken = strokeFile("broken_trailing_comma.json");
    const StrokeFileResult syntax = readStrokeFile(broken);
    EXPECT_FALSE(syntax.ok);
    EXPECT_EQ(syntax.error.rfind(broken + ": invalid JSON at byte ", 0), 0u) << syntax.error;

    const std::string badType = strokeFile("bad_fov_type.json");
    const StrokeFileResult type = readStrokeFile(badType);
    EXPECT_FALSE(type.ok);
    EXPECT_EQ(type.error, badType + ": strokes[1].camera.fov_y_deg: expected a number");

    const StrokeFileResult directory = readStrokeFile(test::testDataPath("strokes").string());
    EXPECT_FALSE(directory.ok);
}

TEST(StrokeFile, HostileInputNeverThrows) {
    const std::string deep(100000, '[');
    const StrokeFileResult unclosed = parseStrokeJson(deep, "deep");
    EXPECT_FALSE(unclosed.ok);
    EXPECT_NE(unclosed.error.find("nested deeper than 64 levels"), std::string::npos) << unclosed.error;
    EXPECT_FALSE(parseStrokeJson(deep + std::string(100000, ']'), "deep").ok);
    // Nesting up to the limit is only a type error, reported by its path.
    const StrokeFileResult nested = parseStrokeJson(std::string(64, '[') + std::string(64, ']'), "nested");
    EXPECT_FALSE(nested.ok);
    EXPECT_EQ(nested.error.find("nested deeper"), std::string::npos) << nested.error;
    std::string binary;
    for (int i = 0; i < 256; ++i) {
        binary.push_back(static_cast<char>(i));
    }
    EXPECT_FALSE(parseStrokeJson(binary, "binary").ok);
    EXPECT_FALSE(parseStrokeJson("{\"curve\": \"\xff\xfe\"}", "utf8").ok);
    EXPECT_FALSE(parseStrokeJson(std::string("{\"a\"\0:1}", 8), "nul").ok);
}

}  // namespace
}  // namespace freecut::io
