#pragma once
// Cut pieces for the Draco export tests (test_draco_export.cpp and the
// third-party validation in test_gltf_validator.cpp): real cutMesh output,
// caps included, as writeGlb nodes.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "primitives.h"
#include "test_support.h"

namespace freecut::test {

/// A vertical sweep of `curve` straight down (-z) through the mesh.
inline Stroke downwardStroke(std::vector<glm::dvec3> curve, StrokeMode mode) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    stroke.world.curve = std::move(curve);
    stroke.world.direction = {0.0, 0.0, -1.0};
    stroke.world.mode = mode;
    return stroke;
}

/// The pieces of `mesh` cut by `stroke` as export nodes piece_0, piece_1, ...
/// Empty when the stroke did not cut (the caller asserts).
inline std::vector<gltf::ExportNode> cutIntoNodes(const Mesh& mesh, const Stroke& stroke,
                                                  const CutOptions& options = {}) {
    const CutResult cut = cutMesh(mesh, stroke, options);
    std::vector<gltf::ExportNode> nodes;
    if (cut.status != CutStatus::Cut) return nodes;
    for (const Piece& piece : cut.pieces) nodes.push_back({"piece_" + std::to_string(nodes.size()), piece.mesh, {}});
    return nodes;
}

/// An icosphere (5120 triangles) cut in two by a curved stroke: a curved cap.
inline std::vector<gltf::ExportNode> cutIcosphereNodes() {
    constexpr int kIcosphereLevel = 4;
    const Mesh sphere = makeIcosphere(1.0, kIcosphereLevel);
    const std::vector<glm::dvec3> arc{{-2.0, -0.4, 3.0}, {-0.5, 0.1, 3.0}, {0.5, 0.3, 3.0}, {2.0, -0.2, 3.0}};
    return cutIntoNodes(sphere, downwardStroke(arc, StrokeMode::Freeform));
}

/// How the asset tests cut: as the cutter defaults, or snapping at the
/// resolution of a Draco export with this many position bits.
struct AssetCut {
    std::optional<int> snapForPositionBits;
};

/// An asset (e.g. knot.glb, over 10k triangles) cut by a straight stroke through its middle.
inline std::vector<gltf::ExportNode> cutAssetNodes(const std::string& asset, std::size_t& inputTriangles,
                                                   AssetCut how = {}) {
    const gltf::ReadResult knot = gltf::readGltfFile(assetPath(asset).string());
    if (!knot.ok) return {};
    inputTriangles = knot.mesh.triangleCount();
    const BoundingBox box = boundingBox(knot.mesh);
    const glm::dvec3 centre = 0.5 * (box.min + box.max);
    const double above = box.max.z + 1.0;
    const std::vector<glm::dvec3> line{{box.min.x - 1.0, centre.y + 0.01, above}, {box.max.x + 1.0, centre.y + 0.01, above}};
    CutOptions options;
    if (how.snapForPositionBits) options.snapTolerance = gltf::quantizationSnapTolerance(box, *how.snapForPositionBits);
    return cutIntoNodes(knot.mesh, downwardStroke(line, StrokeMode::Line), options);
}

/// A mesh (crate.glb) cut in two by a vertical plane just off its middle;
/// with `recenter`, each node's mesh is around its centroid and the node
/// carries the translation, as the engine spawns pieces.
inline std::vector<gltf::ExportNode> cutCrateNodes(const Mesh& crate, bool recenter = false) {
    const BoundingBox box = boundingBox(crate);
    const double above = box.max.z + 1.0;
    const std::vector<glm::dvec3> line{{box.min.x - 1.0, 0.013, above}, {box.max.x + 1.0, 0.021, above}};
    std::vector<gltf::ExportNode> nodes = cutIntoNodes(crate, downwardStroke(line, StrokeMode::Line));
    if (recenter) {
        for (gltf::ExportNode& node : nodes) node = gltf::recentered(std::move(node));
    }
    return nodes;
}

inline std::vector<gltf::ExportNode> cutKnotNodes(std::size_t& inputTriangles) {
    return cutAssetNodes("knot.glb", inputTriangles);
}

}  // namespace freecut::test
