// makeBox: six gridded faces with their own vertices (flat normals, sharp
// edges). Coordinates come from one integer grid per axis, so the copies of
// an edge vertex on two faces are bit-identical and weld.

#include <array>

#include "assetgen/mesh_builder.h"
#include "assetgen/shapes.h"

namespace freecut::assetgen {

namespace {

/// A face's outward axis and the in-face directions, with right x up = normal
/// so that quads listed (right, then up) are counter-clockwise from outside.
struct FaceFrame {
    int normalAxis;
    int normalSign;
    int rightAxis;
    int rightSign;
    int upAxis;
    int upSign;
};

constexpr std::array<FaceFrame, 6> kFaces{{
    {0, +1, 2, -1, 1, +1},  // +x: right = -z, up = +y
    {0, -1, 2, +1, 1, +1},  // -x: right = +z, up = +y
    {1, +1, 0, +1, 2, -1},  // +y: right = +x, up = -z
    {1, -1, 0, +1, 2, +1},  // -y: right = +x, up = +z
    {2, +1, 0, +1, 1, +1},  // +z: right = +x, up = +y
    {2, -1, 0, -1, 1, +1},  // -z: right = -x, up = +y
}};

/// Coordinate of grid line `k` of `cells` along an axis of length `size`.
/// k = cells gives exactly +size/2 (k/cells is exactly 1), k = 0 exactly -size/2.
double gridValue(double size, int cells, int k) {
    return -0.5 * size + size * (static_cast<double>(k) / cells);
}

/// Grid line index for step `i` along an in-face direction of sign `sign`.
int gridIndex(int i, int cells, int sign) { return sign > 0 ? i : cells - i; }

void addFace(MeshBuilder& builder, const BoxSpec& spec, int faceIndex) {
    const FaceFrame& f = kFaces[static_cast<std::size_t>(faceIndex)];
    const int rightCells = spec.cells[f.rightAxis];
    const int upCells = spec.cells[f.upAxis];
    glm::dvec3 normal(0.0);
    normal[f.normalAxis] = f.normalSign;
    const std::uint32_t first = builder.vertexCount();
    for (int j = 0; j <= upCells; ++j) {
        for (int i = 0; i <= rightCells; ++i) {
            glm::dvec3 p;
            p[f.normalAxis] = gridValue(spec.size[f.normalAxis], spec.cells[f.normalAxis],
                                        f.normalSign > 0 ? spec.cells[f.normalAxis] : 0);
            p[f.rightAxis] = gridValue(spec.size[f.rightAxis], rightCells, gridIndex(i, rightCells, f.rightSign));
            p[f.upAxis] = gridValue(spec.size[f.upAxis], upCells, gridIndex(j, upCells, f.upSign));
            const FacePoint where{faceIndex, static_cast<double>(i) / rightCells, static_cast<double>(j) / upCells,
                                  {spec.size[f.rightAxis], spec.size[f.upAxis]}};
            builder.addVertex(p, normal, spec.uv(where));
        }
    }
    const auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(j * (rightCells + 1) + i); };
    for (int j = 0; j < upCells; ++j) {
        for (int i = 0; i < rightCells; ++i) builder.addQuad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
}

}  // namespace

glm::dvec2 unitFaceUv(const FacePoint& point) { return {point.s, 1.0 - point.t}; }

Mesh makeBox(const BoxSpec& spec) {
    MeshBuilder builder;
    for (int face = 0; face < static_cast<int>(kFaces.size()); ++face) addFace(builder, spec, face);
    return builder.take();
}

}  // namespace freecut::assetgen
