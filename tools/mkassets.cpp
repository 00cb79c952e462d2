// mkassets [OUTDIR]: writes the project's procedural game assets as .glb
// (default: the project's assets/ directory). Deterministic: the same bytes
// on every run, so regenerated assets only show up in git when a recipe
// changes. Every mesh is checked with the validators before it is written;
// an asset that is not a valid solid is an error, not a file.

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "assetgen/crate_texture.h"
#include "assetgen/shapes.h"
#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"

namespace {

using namespace freecut;
using namespace freecut::assetgen;

struct Asset {
    Mesh mesh;
    gltf::MaterialDesc material;
};

struct Recipe {
    const char* name;  ///< file stem and node name
    std::function<Asset()> build;
};

constexpr int kCrateCellTexels = 128;
constexpr std::uint64_t kCrateTextureSeed = 1907;
constexpr double kPlankUvTile = 0.5;  ///< metres of plank per texture repeat

gltf::MaterialDesc material(const char* name, glm::vec3 colour, float metallic, float roughness) {
    return {name, glm::vec4(colour, 1.0f), metallic, roughness, {}};
}

Asset crate() {
    BoxSpec box;
    box.uv = [](const FacePoint& p) { return crateAtlasUv(p, kCrateCellTexels); };
    const RgbImage atlas = makeCrateAtlas(kCrateCellTexels, kCrateTextureSeed);
    gltf::MaterialDesc wood = material("crate", {1.0f, 1.0f, 1.0f}, 0.0f, 0.85f);
    wood.textureImage = gltf::encodePng(atlas.width, atlas.height, 3, atlas.pixels);
    return {makeBox(box), wood};
}

Asset refinedBox() {
    BoxSpec box;
    box.cells = {16, 16, 16};  // 6 * 16^2 * 2 = 3072 triangles
    return {makeBox(box), material("box", {0.7f, 0.7f, 0.72f}, 0.0f, 0.6f)};
}

Asset plank() {
    BoxSpec box;
    box.size = {2.0, 0.125, 0.25};  // dyadic sizes: the volume is exact in floating point
    box.cells = {32, 1, 2};
    box.uv = [](const FacePoint& p) { return glm::dvec2(p.s * p.extent.x, (1.0 - p.t) * p.extent.y) / kPlankUvTile; };
    return {makeBox(box), material("plank", {0.72f, 0.52f, 0.32f}, 0.0f, 0.8f)};
}

Asset knot() {
    TorusKnotSpec spec;  // (3,2): strands at least 0.84 apart before scaling, curvature radius >= 0.79
    constexpr double kScale = 0.25;
    spec.majorRadius = 1.0 * kScale;
    spec.minorRadius = 0.5 * kScale;
    spec.tubeRadius = 0.3 * kScale;
    return {makeTorusKnot(spec), material("knot", {0.85f, 0.65f, 0.2f}, 0.6f, 0.35f)};
}

Asset fruit() { return {makeUvSphere(0.12, 24, 48), material("fruit", {0.9f, 0.35f, 0.1f}, 0.0f, 0.55f)}; }

Asset capsule() {
    return {makeCapsule(0.25, 0.75, 12, 6, 32), material("capsule", {0.2f, 0.45f, 0.85f}, 0.0f, 0.5f)};
}

Asset rock() {
    RockSpec spec;
    spec.radius = 0.35;
    spec.seed = 42;
    return {makeRock(spec), material("rock", {0.45f, 0.42f, 0.4f}, 0.0f, 0.95f)};
}

Asset highResolutionSphere() {
    return {makeUvSphere(0.5, 174, 348), material("sphere", {0.75f, 0.75f, 0.75f}, 0.0f, 0.5f)};
}

const std::vector<Recipe>& recipes() {
    static const std::vector<Recipe> all{
        {"crate", crate},      {"box-3k", refinedBox}, {"knot", knot},   {"fruit", fruit},
        {"capsule", capsule},  {"rock", rock},         {"plank", plank}, {"sphere-hi", highResolutionSphere},
    };
    return all;
}

/// Builds, validates and writes one asset; false (with a message) when it fails.
bool makeAsset(const Recipe& recipe, const std::filesystem::path& directory) {
    const Asset asset = recipe.build();
    const MeshReport report = analyzeMesh(asset.mesh);
    if (!isValidSolid(report)) {
        std::fprintf(stderr,
                     "mkassets: %s is not a valid solid (boundary %zu, non-manifold %zu/%zu, misoriented %zu, "
                     "degenerate %zu, volume %g)\n",
                     recipe.name, report.boundaryEdges, report.nonManifoldEdges, report.nonManifoldVertices,
                     report.misorientedEdges, report.degenerateTriangles, report.volume);
        return false;
    }
    gltf::WriteOptions options;
    options.surface = asset.material;
    const std::string path = (directory / (std::string(recipe.name) + ".glb")).string();
    const gltf::WriteResult written = gltf::writeGlb(path, {{recipe.name, asset.mesh, glm::dvec3(0.0)}}, options);
    if (!written.ok) {
        std::fprintf(stderr, "mkassets: %s\n", written.error.c_str());
        return false;
    }
    std::printf("%-14s %7zu triangles %7zu vertices (%zu welded)  volume %.6f  genus %ld  %9zu bytes\n",
                (std::string(recipe.name) + ".glb").c_str(), report.triangles, report.storedVertices, report.vertices,
                report.volume, report.genus, written.bytes);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string firstArgument = argc > 1 ? argv[1] : "";
    if (argc > 2 || firstArgument == "-h" || firstArgument == "--help") {
        std::fprintf(stderr, "usage: mkassets [OUTDIR]   (default %s)\n", FREECUT_ASSETS_DIR);
        return argc > 2 ? 2 : 0;
    }
    const std::filesystem::path directory = argc > 1 ? firstArgument : std::string(FREECUT_ASSETS_DIR);
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error) {
        std::fprintf(stderr, "mkassets: cannot create %s: %s\n", directory.string().c_str(), error.message().c_str());
        return 1;
    }
    bool allWritten = true;
    for (const Recipe& recipe : recipes()) allWritten = makeAsset(recipe, directory) && allWritten;
    return allWritten ? 0 : 1;
}
