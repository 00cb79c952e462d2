// Surfaces of revolution: the UV sphere and the capsule as profiles revolved
// about +y. The seam column copies the first column's positions, and the
// poles are real triangles.

#include <cmath>
#include <numbers>

#include "assetgen/mesh_builder.h"
#include "assetgen/shapes.h"

namespace freecut::assetgen {

namespace {

struct Angle {
    double cosine;
    double sine;
};

/// cos/sin of 2*pi*j/segments, j = 0..segments-1.
std::vector<Angle> sliceAngles(int segments) {
    std::vector<Angle> angles;
    for (int j = 0; j < segments; ++j) {
        const double phi = 2.0 * std::numbers::pi * j / segments;
        angles.push_back({std::cos(phi), std::sin(phi)});
    }
    return angles;
}

/// Adds row `point`: one vertex per slice plus the seam's copy of the first
/// (same position bit for bit, u = 1); returns the row's first index.
std::uint32_t addRow(MeshBuilder& builder, const ProfilePoint& point, const std::vector<Angle>& angles) {
    const std::uint32_t first = builder.vertexCount();
    const auto segments = static_cast<double>(angles.size());
    for (std::size_t j = 0; j < angles.size(); ++j) {
        const Angle& a = angles[j];
        const glm::dvec3 position(point.radius * a.cosine, point.height, point.radius * a.sine);
        const glm::dvec3 normal(point.normal.x * a.cosine, point.normal.y, point.normal.x * a.sine);
        builder.addVertex(position, normal, {static_cast<double>(j) / segments, point.v});
    }
    builder.duplicateVertex(first, {1.0, point.v});
    return first;
}

/// One vertex per slice at the pole, each with its slice's UV; returns the first.
std::uint32_t addPole(MeshBuilder& builder, const ProfilePoint& pole, int segments) {
    const std::uint32_t first = builder.vertexCount();
    for (int j = 0; j < segments; ++j) {
        builder.addVertex({0.0, pole.height, 0.0}, {0.0, pole.normal.y, 0.0}, {(j + 0.5) / segments, pole.v});
    }
    return first;
}

/// Rows run down the profile and slices around +y: (row k, slice j) -> (k, j+1)
/// -> (k+1, j+1) is counter-clockwise seen from outside.
void stitchRows(MeshBuilder& builder, std::uint32_t upper, std::uint32_t lower, int segments) {
    for (int j = 0; j < segments; ++j) {
        const auto s = static_cast<std::uint32_t>(j);
        builder.addQuad(upper + s, upper + s + 1, lower + s + 1, lower + s);
    }
}

}  // namespace

Mesh makeLathe(const std::vector<ProfilePoint>& profile, int segments) {
    MeshBuilder builder;
    const std::vector<Angle> angles = sliceAngles(segments);
    const std::uint32_t top = addPole(builder, profile.front(), segments);
    std::vector<std::uint32_t> rows;
    for (std::size_t k = 1; k + 1 < profile.size(); ++k) rows.push_back(addRow(builder, profile[k], angles));
    const std::uint32_t bottom = addPole(builder, profile.back(), segments);

    for (int j = 0; j < segments; ++j) {
        const auto s = static_cast<std::uint32_t>(j);
        builder.addTriangle(top + s, rows.front() + s + 1, rows.front() + s);
        builder.addTriangle(rows.back() + s, rows.back() + s + 1, bottom + s);
    }
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) stitchRows(builder, rows[k], rows[k + 1], segments);
    return builder.take();
}

Mesh makeUvSphere(double radius, int rings, int segments) {
    std::vector<ProfilePoint> profile;
    for (int k = 0; k <= rings; ++k) {
        const double theta = std::numbers::pi * k / rings;
        profile.push_back({radius * std::sin(theta), radius * std::cos(theta), {std::sin(theta), std::cos(theta)},
                           static_cast<double>(k) / rings});
    }
    // Exact poles and equator (sin(pi) and cos(pi/2) are not exactly 0 in floating point).
    profile.front() = {0.0, radius, {0.0, 1.0}, 0.0};
    profile.back() = {0.0, -radius, {0.0, -1.0}, 1.0};
    if (rings % 2 == 0) profile[static_cast<std::size_t>(rings / 2)] = {radius, 0.0, {1.0, 0.0}, 0.5};
    return makeLathe(profile, segments);
}

Mesh makeCapsule(double radius, double cylinderLength, int capRings, int bodyRings, int segments) {
    const double halfLength = 0.5 * cylinderLength;
    std::vector<ProfilePoint> profile;
    // Top cap: polar angle 0 .. pi/2 around (0, +halfLength, 0); the equator row is exact.
    for (int k = 0; k < capRings; ++k) {
        const double theta = 0.5 * std::numbers::pi * k / capRings;
        profile.push_back({radius * std::sin(theta), halfLength + radius * std::cos(theta),
                           {std::sin(theta), std::cos(theta)}, 0.0});
    }
    profile.front() = {0.0, halfLength + radius, {0.0, 1.0}, 0.0};
    // Body: straight rows from +halfLength down to -halfLength.
    for (int b = 0; b <= bodyRings; ++b) {
        profile.push_back({radius, halfLength - cylinderLength * (static_cast<double>(b) / bodyRings), {1.0, 0.0}, 0.0});
    }
    // Bottom cap, mirrored.
    for (int k = 1; k <= capRings; ++k) {
        const double theta = 0.5 * std::numbers::pi * k / capRings;
        profile.push_back({radius * std::cos(theta), -halfLength - radius * std::sin(theta),
                           {std::cos(theta), -std::sin(theta)}, 0.0});
    }
    profile.back() = {0.0, -halfLength - radius, {0.0, -1.0}, 0.0};
    // v by arc length, so the texture is not stretched on the body.
    double length = 0.0;
    for (std::size_t k = 1; k < profile.size(); ++k) {
        length += std::hypot(profile[k].radius - profile[k - 1].radius, profile[k].height - profile[k - 1].height);
        profile[k].v = length;
    }
    for (ProfilePoint& point : profile) point.v /= length;
    return makeLathe(profile, segments);
}

}  // namespace freecut::assetgen
