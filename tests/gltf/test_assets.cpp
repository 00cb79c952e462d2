// The project's own assets (assets/*.glb, written by tools/mkassets): each
// loads, is a valid solid, has the documented size, and has the volume of
// its closed form where there is one.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "test_support.h"

namespace freecut::test {
namespace {

struct AssetExpectation {
    const char* file;
    std::size_t minTriangles;
    std::size_t maxTriangles;
    long genus;
};

const std::vector<AssetExpectation> kAssets{
    {"crate.glb", 12, 12, 0},      {"box-3k.glb", 2900, 3200, 0}, {"knot.glb", 18000, 20000, 1},
    {"fruit.glb", 1000, 5000, 0},  {"capsule.glb", 1000, 4000, 0}, {"rock.glb", 100, 1500, 0},
    {"plank.glb", 200, 600, 0},    {"sphere-hi.glb", 110000, 130000, 0},
};

/// Float positions may sit a rounding step outside the analytic surface.
constexpr double kFloatSlack = 1e-6;

Mesh loadAsset(const std::string& file) {
    const gltf::ReadResult read = gltf::readGltfFile(assetPath(file).string());
    EXPECT_TRUE(read.ok) << read.error;
    return read.mesh;
}

std::vector<std::filesystem::path> assetFiles() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(assetPath(""))) {
        if (entry.path().extension() == ".glb") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

glm::dvec3 faceNormal(const Mesh& mesh, std::size_t t) {
    const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]];
    return glm::cross(mesh.positions[mesh.indices[3 * t + 1]] - a, mesh.positions[mesh.indices[3 * t + 2]] - a);
}

/// For a convex mesh: the largest rho such that the rho-neighbourhood of the
/// segment [a, b] lies behind every face plane, i.e. inside the mesh. With
/// a == b it is the radius of the inscribed ball about a.
double inscribedRadius(const Mesh& mesh, const glm::dvec3& a, const glm::dvec3& b) {
    double radius = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 n = glm::normalize(faceNormal(mesh, t));
        const double offset = glm::dot(n, mesh.positions[mesh.indices[3 * t]]);
        radius = std::min(radius, offset - std::max(glm::dot(n, a), glm::dot(n, b)));
    }
    return radius;
}

double capsuleVolume(double radius, double length) {
    return std::numbers::pi * radius * radius * length + 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

TEST(Assets, EveryAssetIsAValidSolidWithNormalsAndUvs) {
    const auto files = assetFiles();
    ASSERT_GE(files.size(), kAssets.size()) << "run tools/mkassets to regenerate " << assetPath("");
    for (const auto& path : files) {
        SCOPED_TRACE(path.filename().string());
        const gltf::ReadResult read = gltf::readGltfFile(path.string());
        ASSERT_TRUE(read.ok) << read.error;
        const MeshReport report = analyzeMesh(read.mesh);
        EXPECT_TRUE(report.closed);
        EXPECT_TRUE(report.manifold);
        EXPECT_TRUE(report.oriented);
        EXPECT_GT(report.volume, 0.0);
        EXPECT_EQ(report.degenerateTriangles, 0u) << "threshold kDegenerateAreaRelative = " << kDegenerateAreaRelative;
        EXPECT_EQ(report.components, 1u);
        EXPECT_TRUE(isValidSolid(report));
        EXPECT_TRUE(read.mesh.hasNormals());
        EXPECT_TRUE(read.mesh.hasUVs());
    }
}

TEST(Assets, KnownAssetsHaveTheirTriangleCountsAndTopology) {
    for (const AssetExpectation& expected : kAssets) {
        SCOPED_TRACE(expected.file);
        const Mesh mesh = loadAsset(expected.file);
        EXPECT_GE(mesh.triangleCount(), expected.minTriangles);
        EXPECT_LE(mesh.triangleCount(), expected.maxTriangles);
        EXPECT_EQ(analyzeMesh(mesh).genus, expected.genus);
    }
}

TEST(Assets, VertexNormalsAgreeWithTheWinding) {
    for (const AssetExpectation& expected : kAssets) {
        SCOPED_TRACE(expected.file);
        const Mesh mesh = loadAsset(expected.file);
        std::size_t disagreeing = 0;
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            const glm::dvec3 n = faceNormal(mesh, t);
            for (std::size_t c = 0; c < 3; ++c) disagreeing += glm::dot(n, glm::dvec3(mesh.normals[mesh.indices[3 * t + c]])) <= 0.0;
        }
        EXPECT_EQ(disagreeing, 0u) << "corner normals must point out of their triangle's front";
    }
}

TEST(Assets, BoxesHaveExactVolumes) {
    for (const char* file : {"crate.glb", "box-3k.glb", "plank.glb"}) {
        SCOPED_TRACE(file);
        const MeshReport report = analyzeMesh(loadAsset(file));
        const glm::dvec3 size = report.bbox.size();
        // Dyadic sizes and grids: every product in the divergence sum is exact.
        EXPECT_DOUBLE_EQ(report.volume, size.x * size.y * size.z);
        EXPECT_DOUBLE_EQ(report.area, 2.0 * (size.x * size.y + size.y * size.z + size.x * size.z));
    }
    const glm::dvec3 crate = boundingBox(loadAsset("crate.glb")).size();
    EXPECT_EQ(crate, glm::dvec3(1.0)) << "the crate is a 1 m cube";
    EXPECT_EQ(boundingBox(loadAsset("box-3k.glb")).size(), glm::dvec3(1.0));
    EXPECT_EQ(boundingBox(loadAsset("plank.glb")).size(), glm::dvec3(2.0, 0.125, 0.25));
}

TEST(Assets, CrateUsesItsAtlasCells) {
    const Mesh crate = loadAsset("crate.glb");
    for (std::size_t face = 0; face < 6; ++face) {
        // Each face (4 vertices) stays inside one of the 3 x 2 cells.
        const glm::vec2 cell(static_cast<float>(face % 3) / 3.0f, static_cast<float>(face / 3) / 2.0f);
        for (std::size_t v = 4 * face; v < 4 * face + 4; ++v) {
            const glm::vec2 uv = crate.uvs[v] - cell;
            EXPECT_GT(uv.x, 0.0f);
            EXPECT_LT(uv.x, 1.0f / 3.0f);
            EXPECT_GT(uv.y, 0.0f);
            EXPECT_LT(uv.y, 0.5f);
        }
    }
}

TEST(Assets, SpheresAreWithinTheInscribedPolyhedronBound) {
    for (const char* file : {"fruit.glb", "sphere-hi.glb"}) {
        SCOPED_TRACE(file);
        const Mesh mesh = loadAsset(file);
        const MeshReport report = analyzeMesh(mesh);
        const double radius = 0.5 * report.bbox.size().y;  // the poles are exact
        const glm::dvec3 centre = 0.5 * (report.bbox.min + report.bbox.max);
        for (const glm::dvec3& p : mesh.positions) ASSERT_NEAR(glm::length(p - centre), radius, radius * kFloatSlack);
        // Vertices on the sphere: the (convex) polyhedron lies inside the
        // sphere and contains the ball that touches its nearest face plane.
        const double inner = inscribedRadius(mesh, centre, centre);
        const double ball = 4.0 / 3.0 * std::numbers::pi;
        EXPECT_LE(report.volume, ball * std::pow(radius * (1.0 + kFloatSlack), 3));
        EXPECT_GE(report.volume, ball * std::pow(inner, 3));
        EXPECT_GT(inner, 0.99 * radius) << "tessellation finer than 1% of the radius";
    }
}

TEST(Assets, CapsuleIsWithinTheInscribedPolyhedronBound) {
    const Mesh mesh = loadAsset("capsule.glb");
    const MeshReport report = analyzeMesh(mesh);
    const double radius = 0.5 * report.bbox.size().x;
    const double length = report.bbox.size().y - 2.0 * radius;
    ASSERT_GT(length, 0.0);
    const glm::dvec3 top(0.0, 0.5 * length, 0.0), bottom(0.0, -0.5 * length, 0.0);
    const double inner = inscribedRadius(mesh, top, bottom);
    EXPECT_LE(report.volume, capsuleVolume(radius * (1.0 + kFloatSlack), length));
    EXPECT_GE(report.volume, capsuleVolume(inner, length));
    constexpr double kTolerance = 0.01;  // 32 slices, 12 rings per cap
    EXPECT_NEAR(report.volume, capsuleVolume(radius, length), kTolerance * capsuleVolume(radius, length));
}

TEST(Assets, RockIsStarShapedAboutItsCentroid) {
    const Mesh rock = loadAsset("rock.glb");
    const glm::dvec3 centroid = volumeCentroid(rock);
    for (std::size_t t = 0; t < rock.triangleCount(); ++t) {
        const glm::dvec3 toFace = rock.positions[rock.indices[3 * t]] - centroid;
        EXPECT_GT(glm::dot(faceNormal(rock, t), toFace), 0.0) << "face " << t << " faces the centroid";
    }
}

}  // namespace
}  // namespace freecut::test
