// makeTorusKnot: a circular tube swept along a (p, q) torus knot.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "assetgen/mesh_builder.h"
#include "assetgen/shapes.h"

namespace freecut::assetgen {

namespace {

/// Point of the knot at parameter t in [0, 2*pi), y up.
glm::dvec3 knotPoint(const TorusKnotSpec& k, double t) {
    const double r = k.majorRadius + k.minorRadius * std::cos(k.q * t);
    return {r * std::cos(k.p * t), -k.minorRadius * std::sin(k.q * t), r * std::sin(k.p * t)};
}

glm::dvec3 knotTangent(const TorusKnotSpec& k, double t) {
    const double r = k.majorRadius + k.minorRadius * std::cos(k.q * t);
    const double dr = -k.minorRadius * k.q * std::sin(k.q * t);
    const glm::dvec3 d(dr * std::cos(k.p * t) - r * k.p * std::sin(k.p * t), -k.minorRadius * k.q * std::cos(k.q * t),
                       dr * std::sin(k.p * t) + r * k.p * std::cos(k.p * t));
    return glm::normalize(d);
}

/// `v` rotated by `angle` about the unit axis `axis` (v perpendicular to axis).
glm::dvec3 rotateAbout(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle);
}

struct Frame {
    glm::dvec3 centre;
    glm::dvec3 tangent;
    glm::dvec3 normal;
    glm::dvec3 binormal;  ///< tangent x normal: (tangent, normal, binormal) is right-handed
};

/// Rotation-minimising frames by projection transport, then the closing
/// twist (the angle between the transported and the first normal) undone
/// gradually, so frame N equals frame 0 again.
std::vector<Frame> transportFrames(const TorusKnotSpec& k) {
    const int n = k.lengthSegments;
    std::vector<Frame> frames(static_cast<std::size_t>(n));
    glm::dvec3 normal;
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * std::numbers::pi * i / n;
        Frame& f = frames[static_cast<std::size_t>(i)];
        f.centre = knotPoint(k, t);
        f.tangent = knotTangent(k, t);
        normal = i == 0 ? glm::normalize(glm::cross(f.tangent, glm::dvec3(0, 1, 0)))
                        : glm::normalize(normal - glm::dot(normal, f.tangent) * f.tangent);
        f.normal = normal;
    }
    const Frame& first = frames.front();
    const glm::dvec3 closing = glm::normalize(normal - glm::dot(normal, first.tangent) * first.tangent);
    const double twist = std::atan2(glm::dot(glm::cross(first.normal, closing), first.tangent), glm::dot(first.normal, closing));
    for (int i = 0; i < n; ++i) {
        Frame& f = frames[static_cast<std::size_t>(i)];
        f.normal = glm::normalize(rotateAbout(f.normal, f.tangent, -twist * i / n));
        f.binormal = glm::cross(f.tangent, f.normal);
    }
    return frames;
}

/// Ring of tubeSegments + 1 vertices (the last repeats the first position).
std::uint32_t addRing(MeshBuilder& builder, const TorusKnotSpec& k, const Frame& frame, double u) {
    const std::uint32_t first = builder.vertexCount();
    for (int j = 0; j < k.tubeSegments; ++j) {
        const double psi = 2.0 * std::numbers::pi * j / k.tubeSegments;
        const glm::dvec3 outward = std::cos(psi) * frame.normal + std::sin(psi) * frame.binormal;
        builder.addVertex(frame.centre + k.tubeRadius * outward, outward, {u, static_cast<double>(j) / k.tubeSegments});
    }
    builder.duplicateVertex(first, {u, 1.0});
    return first;
}

/// A copy of ring `source` (positions bit-identical) with texture coordinate u: the u seam.
std::uint32_t copyRing(MeshBuilder& builder, std::uint32_t source, int ringSize, double u) {
    const std::uint32_t first = builder.vertexCount();
    for (int j = 0; j < ringSize; ++j) {
        builder.duplicateVertex(source + static_cast<std::uint32_t>(j), {u, static_cast<double>(j) / (ringSize - 1)});
    }
    return first;
}

}  // namespace

Mesh makeTorusKnot(const TorusKnotSpec& k) {
    MeshBuilder builder;
    const std::vector<Frame> frames = transportFrames(k);
    const int ringSize = k.tubeSegments + 1;
    std::vector<std::uint32_t> rings;
    for (int i = 0; i < k.lengthSegments; ++i) {
        rings.push_back(addRing(builder, k, frames[static_cast<std::size_t>(i)], k.uvRepeatsAlong * i / k.lengthSegments));
    }
    rings.push_back(copyRing(builder, rings.front(), ringSize, k.uvRepeatsAlong));
    for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
        for (int j = 0; j < k.tubeSegments; ++j) {
            const auto s = static_cast<std::uint32_t>(j);
            builder.addQuad(rings[i] + s, rings[i] + s + 1, rings[i + 1] + s + 1, rings[i + 1] + s);
        }
    }
    return builder.take();
}

}  // namespace freecut::assetgen
