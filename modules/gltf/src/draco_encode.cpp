// encodeDracoPrimitive: PrimitiveGeometry -> draco::Mesh -> ExpertEncoder
// bytes, then decoded once to learn what a glTF decoder will see (vertex
// count, dequantized position bounds for the POSITION accessor's min/max).

#include "draco_encode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <glm/geometric.hpp>

#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/mesh/mesh.h>

#include "format_error.h"
#include "freecut/cut/tolerances.h"
#include "freecut/gltf/gltf.h"

namespace freecut::gltf::detail {

namespace {

constexpr int kMaxCompressionLevel = 10;  // Draco speeds run 0 (best compression) .. 10 (fastest)
constexpr int kSpatialDimensions = 3;
constexpr int kMaxQuantizationBits = 30;  // Draco's quantizers accept 1..30 bits per component
/// A grid must have some extent even for a flat or single-point node.
constexpr float kMinGridRange = 1e-6f;

/// Adds `values` (width floats per vertex) as one attribute; returns its index in `mesh`.
int addAttribute(draco::Mesh& mesh, draco::GeometryAttribute::Type type, const std::vector<float>& values, int width) {
    draco::GeometryAttribute attribute;
    const auto stride = static_cast<int64_t>(sizeof(float)) * width;
    attribute.Init(type, nullptr, static_cast<int8_t>(width), draco::DT_FLOAT32, false, stride, 0);
    const std::size_t count = values.size() / static_cast<std::size_t>(width);
    const int id = mesh.AddAttribute(attribute, /*identity_mapping=*/true, static_cast<std::uint32_t>(count));
    for (std::size_t v = 0; v < count; ++v) {
        mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(v)),
                                              values.data() + v * static_cast<std::size_t>(width));
    }
    return id;
}

/// Attribute indices in the draco::Mesh, -1 when absent.
struct AttributeIndices {
    int position = -1;
    int normal = -1;
    int uv = -1;
    int tangent = -1;
    int color = -1;
};

/// Heap-allocated: draco::Mesh can be neither copied nor moved.
std::unique_ptr<draco::Mesh> buildDracoMesh(const PrimitiveGeometry& g, AttributeIndices& ids) {
    auto target = std::make_unique<draco::Mesh>();
    draco::Mesh& mesh = *target;
    mesh.set_num_points(static_cast<std::uint32_t>(g.vertexCount()));
    ids.position = addAttribute(mesh, draco::GeometryAttribute::POSITION, g.positions, 3);
    if (!g.normals.empty()) ids.normal = addAttribute(mesh, draco::GeometryAttribute::NORMAL, g.normals, 3);
    if (!g.uvs.empty()) ids.uv = addAttribute(mesh, draco::GeometryAttribute::TEX_COORD, g.uvs, 2);
    // KHR_draco_mesh_compression stores TANGENT as a generic attribute.
    if (!g.tangents.empty()) ids.tangent = addAttribute(mesh, draco::GeometryAttribute::GENERIC, g.tangents, 4);
    if (!g.colors.empty()) ids.color = addAttribute(mesh, draco::GeometryAttribute::COLOR, g.colors, 4);
    for (std::size_t i = 0; i + 2 < g.indices.size(); i += 3) {
        mesh.AddFace({draco::PointIndex(g.indices[i]), draco::PointIndex(g.indices[i + 1]),
                      draco::PointIndex(g.indices[i + 2])});
    }
    return target;
}

void checkSettings(const DracoSettings& s) {
    auto checkBits = [](int bits, const char* what) {
        if (bits < 1 || bits > kMaxQuantizationBits) {
            fail(std::string("Draco ") + what + " bits must be 1.." + std::to_string(kMaxQuantizationBits) + ", not " +
                 std::to_string(bits));
        }
    };
    checkBits(s.positionBits, "position");
    checkBits(s.normalBits, "normal");
    checkBits(s.uvBits, "uv");
    if (s.compressionLevel < 0 || s.compressionLevel > kMaxCompressionLevel) {
        fail("Draco compression level must be 0..10, not " + std::to_string(s.compressionLevel));
    }
}

std::vector<char> encode(const draco::Mesh& mesh, const AttributeIndices& ids, const PositionGrid& grid,
                         const DracoSettings& settings) {
    draco::ExpertEncoder encoder(mesh);
    encoder.SetAttributeExplicitQuantization(ids.position, settings.positionBits, kSpatialDimensions,
                                             grid.origin.data(), grid.range);
    if (ids.normal >= 0) encoder.SetAttributeQuantization(ids.normal, settings.normalBits);
    if (ids.uv >= 0) encoder.SetAttributeQuantization(ids.uv, settings.uvBits);
    // Tangents and colours stay lossless: they are rare here and small.
    const int speed = kMaxCompressionLevel - settings.compressionLevel;
    encoder.SetSpeedOptions(speed, speed);
    draco::EncoderBuffer buffer;
    const draco::Status status = encoder.EncodeToBuffer(&buffer);
    if (!status.ok()) fail(std::string("Draco encoding failed: ") + status.error_msg());
    return {buffer.data(), buffer.data() + buffer.size()};
}

/// Decodes `result.bytes` and fills in counts and position bounds.
void describeDecoded(DracoPrimitive& result, std::size_t expectedTriangles) {
    draco::DecoderBuffer buffer;
    buffer.Init(result.bytes.data(), result.bytes.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) fail(std::string("Draco could not decode its own stream: ") + decoded.status().error_msg());
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (mesh->num_faces() != expectedTriangles) {
        fail("Draco changed the triangle count (" + std::to_string(expectedTriangles) + " -> " +
             std::to_string(mesh->num_faces()) + ")");
    }
    result.vertexCount = mesh->num_points();
    result.indexCount = static_cast<std::size_t>(mesh->num_faces()) * 3;
    const draco::PointAttribute* positions = mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(result.positionId));
    if (positions == nullptr) fail("Draco stream lost its POSITION attribute");
    result.positionMin.fill(std::numeric_limits<double>::infinity());
    result.positionMax.fill(-std::numeric_limits<double>::infinity());
    for (draco::PointIndex p(0); p < mesh->num_points(); ++p) {
        std::array<float, 3> value{};
        positions->ConvertValue<float>(positions->mapped_index(p), kSpatialDimensions, value.data());
        for (std::size_t c = 0; c < 3; ++c) {
            result.positionMin[c] = std::min(result.positionMin[c], static_cast<double>(value[c]));
            result.positionMax[c] = std::max(result.positionMax[c], static_cast<double>(value[c]));
        }
    }
}

int uniqueId(const draco::Mesh& mesh, int index) {
    return index < 0 ? -1 : static_cast<int>(mesh.attribute(index)->unique_id());
}

using GridCell = std::array<std::int64_t, 3>;

/// Each vertex's grid cell; its position moved onto the cell's point.
std::vector<GridCell> snapPositions(PrimitiveGeometry& g, const PositionGrid& grid, int positionBits) {
    const double steps = static_cast<double>((std::uint32_t{1} << positionBits) - 1);
    const double step = grid.range / steps;
    std::vector<GridCell> cells(g.vertexCount());
    for (std::size_t v = 0; v < g.vertexCount(); ++v) {
        for (std::size_t c = 0; c < 3; ++c) {
            const double offset = static_cast<double>(g.positions[3 * v + c]) - grid.origin[c];
            cells[v][c] = std::llround(std::clamp(offset / step, 0.0, steps));
            g.positions[3 * v + c] = static_cast<float>(grid.origin[c] + static_cast<double>(cells[v][c]) * step);
        }
    }
    return cells;
}

/// Removes the triangles with two corners in one cell; returns how many.
std::size_t dropCollapsedTriangles(std::vector<std::uint32_t>& indices, const std::vector<GridCell>& cells) {
    std::vector<std::uint32_t> kept;
    kept.reserve(indices.size());
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        const GridCell& a = cells[indices[i]];
        const GridCell& b = cells[indices[i + 1]];
        const GridCell& c = cells[indices[i + 2]];
        if (a == b || b == c || a == c) continue;
        kept.insert(kept.end(), {indices[i], indices[i + 1], indices[i + 2]});
    }
    const std::size_t dropped = (indices.size() - kept.size()) / 3;
    indices = std::move(kept);
    return dropped;
}

}  // namespace

std::size_t snapToGrid(PrimitiveGeometry& g, const PositionGrid& grid, int positionBits) {
    if (positionBits < 1 || positionBits > kMaxQuantizationBits) return 0;  // encodeDracoPrimitive reports it
    return dropCollapsedTriangles(g.indices, snapPositions(g, grid, positionBits));
}

}  // namespace freecut::gltf::detail

namespace freecut::gltf {

double quantizationSnapTolerance(const BoundingBox& meshBox, int positionBits) {
    // Grid origin and range are floats: a cell may come out a few ulps wider.
    constexpr double kCellRoundingMargin = 1.01;
    const glm::dvec3 size = meshBox.max - meshBox.min;
    const double diagonal = glm::length(size);
    if (!meshBox.valid || !(diagonal > 0.0) || !std::isfinite(diagonal) || positionBits < 1 || positionBits > detail::kMaxQuantizationBits) {
        return kSnapRelative;
    }
    const double extent = std::max({size.x, size.y, size.z, static_cast<double>(detail::kMinGridRange)});
    const double cell = extent / static_cast<double>((std::uint32_t{1} << positionBits) - 1);
    return std::max(kSnapRelative, kCellRoundingMargin * std::sqrt(3.0) * cell / diagonal);
}

}  // namespace freecut::gltf

namespace freecut::gltf::detail {

PositionGrid enclosingGrid(const std::vector<PrimitiveGeometry>& primitives) {
    std::array<float, 3> low;
    std::array<float, 3> high;
    low.fill(std::numeric_limits<float>::infinity());
    high.fill(-std::numeric_limits<float>::infinity());
    for (const PrimitiveGeometry& g : primitives) {
        for (std::size_t i = 0; i < g.positions.size(); ++i) {
            low[i % 3] = std::min(low[i % 3], g.positions[i]);
            high[i % 3] = std::max(high[i % 3], g.positions[i]);
        }
    }
    PositionGrid grid;
    if (!(low[0] <= high[0])) return grid;  // no positions
    grid.origin = low;
    double extent = 0.0;
    for (std::size_t c = 0; c < 3; ++c) extent = std::max(extent, static_cast<double>(high[c]) - low[c]);
    // Rounded up: origin + range must not fall below the largest coordinate in float.
    grid.range = std::max(kMinGridRange, std::nextafter(static_cast<float>(extent), std::numeric_limits<float>::max()));
    return grid;
}

DracoPrimitive encodeDracoPrimitive(const PrimitiveGeometry& geometry, const PositionGrid& grid,
                                    const DracoSettings& settings) {
    checkSettings(settings);
    AttributeIndices indices;
    const std::unique_ptr<draco::Mesh> built = buildDracoMesh(geometry, indices);
    const draco::Mesh& mesh = *built;
    DracoPrimitive result;
    result.bytes = encode(mesh, indices, grid, settings);
    result.positionId = uniqueId(mesh, indices.position);
    result.normalId = uniqueId(mesh, indices.normal);
    result.uvId = uniqueId(mesh, indices.uv);
    result.tangentId = uniqueId(mesh, indices.tangent);
    result.colorId = uniqueId(mesh, indices.color);
    describeDecoded(result, geometry.indices.size() / 3);
    return result;
}

}  // namespace freecut::gltf::detail
