// The meshslice CLI: exit codes, the report, and the pieces it writes.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "freecut/io/mesh_io.h"
#include "run_command.h"
#include "test_support.h"

#ifdef FREECUT_MESHSLICE_EXE
namespace freecut::test {
namespace {

RunResult runMeshslice(const std::string& arguments) { return runCommand(FREECUT_MESHSLICE_EXE, arguments); }

nlohmann::json readJson(const std::filesystem::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in, nullptr, false);
}

std::string quotedPath(const std::filesystem::path& path) { return shellQuoted(path.string()); }

TEST(Meshslice, ThreeStrokesCutTheCrateIntoEightClosedPieces) {
    const auto out = scratchDir() / "crate-puzzle.glb";
    const auto report = scratchDir() / "crate-puzzle.json";
    std::filesystem::remove(out);
    const RunResult run = runMeshslice(quotedPath(assetPath("crate.glb")) + " --stroke " +
                                       quotedPath(testDataPath("strokes/puzzle_three_strokes.json")) + " -o " +
                                       quotedPath(out) + " --report " + quotedPath(report) + " --repeat 2");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json r = readJson(report);
    ASSERT_FALSE(r.is_discarded());
    EXPECT_EQ(r["status"], "cut");
    ASSERT_EQ(r["cuts"].size(), 3u);
    EXPECT_EQ(r["cuts"][2]["pieces"], 8);
    for (const char* stage : {"ruled_surface", "candidates", "intersection", "split", "caps", "merge", "total"}) {
        EXPECT_TRUE(r["cuts"][0]["ms"].contains(stage)) << stage;
    }
    ASSERT_EQ(r["pieces"].size(), 8u);
    double volume = 0.0;
    for (const auto& piece : r["pieces"]) {
        EXPECT_TRUE(piece["closed"].get<bool>());
        EXPECT_GT(piece["cap_triangles"].get<int>(), 0);
        volume += piece["volume"].get<double>();
    }
    EXPECT_NEAR(volume, r["input"]["volume"].get<double>(), 1e-9);
    // The .glb holds the eight pieces: read back (all nodes into one mesh) it
    // has all their triangles and, to float precision, the input's volume.
    const io::LoadResult back = io::readMeshFile(out.string());
    ASSERT_TRUE(back.ok) << back.error;
    std::size_t triangles = 0;
    for (const auto& piece : r["pieces"]) triangles += piece["triangles"].get<std::size_t>();
    EXPECT_EQ(back.mesh.triangleCount(), triangles) << "cut for export: no triangle collapses in Draco";
    EXPECT_EQ(r["collapsed_triangles"], 0);
    EXPECT_NEAR(signedVolume(back.mesh), r["input"]["volume"].get<double>(), 1e-5);
    // The pieces wear the input's material and texture; caps the interior one.
    const io::LoadResult input = io::readMeshFile(assetPath("crate.glb").string());
    ASSERT_TRUE(input.surfaceMaterial && back.surfaceMaterial && back.interiorMaterial);
    EXPECT_EQ(back.surfaceMaterial->name, input.surfaceMaterial->name);
    EXPECT_EQ(back.surfaceMaterial->textureImage, input.surfaceMaterial->textureImage);
    EXPECT_EQ(back.interiorMaterial->name, "interior");
}

std::string crateCommand() {
    return quotedPath(assetPath("crate.glb")) + " --stroke " + quotedPath(testDataPath("strokes/puzzle_three_strokes.json"));
}

/// Runs the crate puzzle with `options` and returns the report's output_bytes (0 on failure).
std::size_t crateOutputBytes(const std::string& name, const std::string& options) {
    const auto out = scratchDir() / (name + ".glb");
    const auto report = scratchDir() / (name + ".json");
    const RunResult run = runMeshslice(crateCommand() + " -o " + quotedPath(out) + " --report " + quotedPath(report) +
                                       " " + options);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json r = readJson(report);
    if (r.is_discarded() || !r.contains("output_bytes")) return 0;
    EXPECT_EQ(r["output_bytes"].get<std::size_t>(), std::filesystem::file_size(out));
    return r["output_bytes"].get<std::size_t>();
}

TEST(Meshslice, DracoFlagsChangeTheOutput) {
    const std::size_t draco = crateOutputBytes("crate-draco", "");
    const std::size_t plain = crateOutputBytes("crate-plain", "--no-draco");
    const std::size_t fine = crateOutputBytes("crate-fine", "--draco-position-bits 20 --draco-normal-bits 12 --draco-uv-bits 16");
    const std::size_t fast = crateOutputBytes("crate-fast", "--draco-level 0");
    std::printf("crate puzzle: plain %zu bytes, Draco %zu (finer bits %zu, level 0 %zu)\n", plain, draco, fine, fast);
    EXPECT_LT(draco, plain) << "Draco is the default";
    EXPECT_GT(fine, draco) << "more quantization bits, more bytes";
    EXPECT_GT(fast, 0u);
    for (const char* bad : {"--draco-position-bits 0", "--draco-normal-bits 31", "--draco-uv-bits x", "--draco-level 11",
                            "--draco-level", "--format ply -o dir/"}) {
        EXPECT_EQ(runMeshslice(crateCommand() + " " + bad).exitCode, 2) << bad;
    }
    EXPECT_EQ(runMeshslice(crateCommand() + " --format stl -o one-file.stl").exitCode, 2) << "--format needs a folder";
}

TEST(Meshslice, RecenteredPiecesCarryTheirCentroidAsNodeTranslation) {
    const auto centred = scratchDir() / "crate-centred.glb";
    const auto inPlace = scratchDir() / "crate-in-place.glb";
    ASSERT_EQ(runMeshslice(crateCommand() + " --no-draco --recenter -o " + quotedPath(centred)).exitCode, 0);
    ASSERT_EQ(runMeshslice(crateCommand() + " --no-draco -o " + quotedPath(inPlace)).exitCode, 0);
    const gltf::ReadNodesResult a = gltf::readGltfNodes(centred.string());
    const gltf::ReadNodesResult b = gltf::readGltfNodes(inPlace.string());
    ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
    ASSERT_EQ(a.nodes.size(), 8u);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    std::ifstream file(centred, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    EXPECT_NE(bytes.find("\"translation\""), std::string::npos) << "the nodes carry the centroids";
    // The reader applies node transforms: in scene space the pieces are where
    // they were cut, to float precision of the stored local positions.
    constexpr double kFloatSlack = 1e-6;
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        const VolumeProperties moved = volumeProperties(a.nodes[i].mesh);
        const VolumeProperties still = volumeProperties(b.nodes[i].mesh);
        EXPECT_NEAR(glm::length(moved.centroid - still.centroid), 0.0, kFloatSlack) << a.nodes[i].name;
        EXPECT_NEAR(moved.volume, still.volume, kFloatSlack);
    }
    EXPECT_EQ(runMeshslice(crateCommand() + " --recenter --format stl -o " + quotedPath(scratchDir().string() + "/rc/"))
                  .exitCode,
              2)
        << "STL has no node to carry the translation";
}

TEST(Meshslice, FolderOutputWritesOneClosedFilePerPiece) {
    for (const std::string format : {"stl", "obj", "glb"}) {
        SCOPED_TRACE(format);
        const auto dir = scratchDir() / ("crate-pieces-" + format);
        std::filesystem::remove_all(dir);
        const auto report = scratchDir() / ("crate-pieces-" + format + ".json");
        const RunResult run = runMeshslice(crateCommand() + " -o " + quotedPath(dir.string() + "/") + " --format " +
                                           format + " --report " + quotedPath(report));
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const nlohmann::json r = readJson(report);
        ASSERT_EQ(r["pieces"].size(), 8u);
        std::size_t bytes = 0;
        for (std::size_t i = 0; i < 8; ++i) {
            const auto file = dir / ("piece_" + std::to_string(i) + "." + format);
            ASSERT_TRUE(std::filesystem::exists(file)) << file;
            bytes += std::filesystem::file_size(file);
            const io::LoadResult piece = io::readMeshFile(file.string());
            ASSERT_TRUE(piece.ok) << piece.error;
            EXPECT_TRUE(analyzeMesh(piece.mesh).closed) << file;
            EXPECT_EQ(piece.mesh.triangleCount(), r["pieces"][i]["triangles"].get<std::size_t>()) << file;
        }
        EXPECT_FALSE(std::filesystem::exists(dir / ("piece_8." + format)));
        EXPECT_EQ(r["output_bytes"].get<std::size_t>(), bytes);
    }
}

TEST(Meshslice, ExitCodesSayWhatHappened) {
    const std::string crate = quotedPath(assetPath("crate.glb"));
    const auto out = scratchDir() / "should-not-exist.glb";
    std::filesystem::remove(out);
    // 2: usage.
    EXPECT_EQ(runMeshslice("").exitCode, 2);
    EXPECT_EQ(runMeshslice(crate).exitCode, 2) << "no --stroke";
    EXPECT_EQ(runMeshslice(crate + " --stroke a.json --repeat x").exitCode, 2);
    // 1: bad input, nothing written, message names the file.
    const RunResult broken = runMeshslice(crate + " --stroke " + quotedPath(testDataPath("strokes/broken_trailing_comma.json")) +
                                          " -o " + quotedPath(out));
    EXPECT_EQ(broken.exitCode, 1);
    EXPECT_NE(broken.err.find("broken_trailing_comma.json"), std::string::npos) << broken.err;
    const RunResult missing = runMeshslice(quotedPath(scratchDir() / "no-such-mesh.obj") + " --stroke " +
                                           quotedPath(testDataPath("strokes/puzzle_three_strokes.json")));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_FALSE(std::filesystem::exists(out));
    // 3: valid input, nothing cut; the report says why.
    const auto misses = scratchDir() / "misses.json";
    std::ofstream(misses) << R"({"curve": [[-5, 3, 2], [5, 3, 2]], "direction": [0, 0, -1], "mode": "line"})";
    const auto report = scratchDir() / "misses-report.json";
    const RunResult nothing = runMeshslice(crate + " --stroke " + quotedPath(misses) + " -o " + quotedPath(out) +
                                           " --report " + quotedPath(report));
    EXPECT_EQ(nothing.exitCode, 3);
    EXPECT_FALSE(std::filesystem::exists(out));
    const nlohmann::json r = readJson(report);
    EXPECT_EQ(r["status"], "misses_mesh");
    EXPECT_FALSE(r["cuts"][0]["reason"].get<std::string>().empty());
}

}  // namespace
}  // namespace freecut::test
#endif
