// writeGlb / encodeGlb: ExportNodes -> tinygltf::Model -> .glb bytes.
//
// Layout (valid glTF 2.0 as the Khronos validator checks it): one buffer (the
// GLB BIN chunk); one bufferView per accessor, so no byteStride is needed;
// every view starts on a 4-byte boundary and carries its target; POSITION has
// min/max; normals and tangents are unit length. Each node's mesh has up to
// two primitives, one per MaterialSlot, each with only the vertices its
// triangles use.
//
// Primitive encoding goes through encodePrimitive(): plain accessors, or
// KHR_draco_mesh_compression (draco_encode.h) where the accessors keep their
// count, type and POSITION bounds but have no bufferView. All primitives of a
// node share one position quantization grid, so the node stays watertight.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>

#include <glm/geometric.hpp>

#include "draco_encode.h"
#include "format_error.h"
#include "freecut/gltf/gltf.h"
#include "material_slots.h"
#include "primitive_geometry.h"
#include "tinygltf_config.h"

namespace freecut::gltf {

namespace {

using detail::fail;
using detail::PositionGrid;
using detail::PrimitiveGeometry;

constexpr const char* kGenerator = "freecut";
constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";
constexpr std::size_t kViewAlignment = 4;  // glTF: accessor offsets must be multiples of the component size
/// Below this length a normal or tangent is treated as missing and rebuilt.
constexpr double kMinDirectionLength = 1e-12;

/// Decimal-shortest double of a float (0.8f is written 0.8, not 0.800000011920929).
double tidy(float value) {
    std::array<char, 32> text{};
    const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
    double result = value;
    std::from_chars(text.data(), end, result);
    return result;
}

// ---------------------------------------------------------------- buffer

/// Appends data to the model's single buffer and creates views and accessors on it.
class BufferBuilder {
public:
    explicit BufferBuilder(tinygltf::Model& model) : model_(model) {}

    /// A new bufferView over a copy of `bytes`, aligned to kViewAlignment; target 0 means none.
    int addView(const void* bytes, std::size_t size, int target) {
        std::vector<unsigned char>& data = buffer().data;
        data.resize((data.size() + kViewAlignment - 1) / kViewAlignment * kViewAlignment, 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data.size();
        view.byteLength = size;
        view.target = target;
        const auto* first = static_cast<const unsigned char*>(bytes);
        data.insert(data.end(), first, first + size);
        model_.bufferViews.push_back(view);
        return static_cast<int>(model_.bufferViews.size() - 1);
    }

    /// A float VECn accessor over `values` (n = `width`), with min/max when asked.
    int addFloatAccessor(const std::vector<float>& values, int width, bool withBounds) {
        tinygltf::Accessor accessor;
        accessor.bufferView = addView(values.data(), values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        accessor.count = values.size() / static_cast<std::size_t>(width);
        accessor.type = width == 2 ? TINYGLTF_TYPE_VEC2 : width == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
        if (withBounds) setBounds(accessor, values, width);
        return pushAccessor(std::move(accessor));
    }

    /// An accessor whose data lives in a Draco stream: count and type only, no bufferView.
    int addDracoAccessor(int componentType, int type, std::size_t count) {
        tinygltf::Accessor accessor;
        accessor.componentType = componentType;
        accessor.count = count;
        accessor.type = type;
        return pushAccessor(std::move(accessor));
    }

    /// Bounds given explicitly (Draco: those of the dequantized positions).
    void setAccessorBounds(int accessor, const std::array<double, 3>& min, const std::array<double, 3>& max) {
        tinygltf::Accessor& target = model_.accessors[static_cast<std::size_t>(accessor)];
        target.minValues.assign(min.begin(), min.end());
        target.maxValues.assign(max.begin(), max.end());
    }

    int addIndexAccessor(const std::vector<std::uint32_t>& indices) {
        tinygltf::Accessor accessor;
        accessor.bufferView = addView(indices.data(), indices.size() * sizeof(std::uint32_t),
                                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        accessor.count = indices.size();
        accessor.type = TINYGLTF_TYPE_SCALAR;
        return pushAccessor(std::move(accessor));
    }

private:
    tinygltf::Buffer& buffer() {
        if (model_.buffers.empty()) model_.buffers.emplace_back();  // created on first use: no empty buffer
        return model_.buffers.front();
    }

    int pushAccessor(tinygltf::Accessor accessor) {
        model_.accessors.push_back(std::move(accessor));
        return static_cast<int>(model_.accessors.size() - 1);
    }

    /// Exact per-component extremes of the stored floats (the validator compares them).
    static void setBounds(tinygltf::Accessor& accessor, const std::vector<float>& values, int width) {
        const auto w = static_cast<std::size_t>(width);
        accessor.minValues.assign(w, std::numeric_limits<double>::infinity());
        accessor.maxValues.assign(w, -std::numeric_limits<double>::infinity());
        for (std::size_t i = 0; i < values.size(); ++i) {
            accessor.minValues[i % w] = std::min(accessor.minValues[i % w], static_cast<double>(values[i]));
            accessor.maxValues[i % w] = std::max(accessor.maxValues[i % w], static_cast<double>(values[i]));
        }
    }

    tinygltf::Model& model_;
};

// ---------------------------------------------------------------- geometry

template <typename Vec>
void appendComponents(std::vector<float>& out, const Vec& v) {
    for (int c = 0; c < Vec::length(); ++c) out.push_back(static_cast<float>(v[c]));
}

/// Triangles of `slot` with their vertices renumbered in first-use order.
/// With `normalsForAll`, a mesh without normals gets zero normals here, which
/// makeDirectionsValid replaces by area-weighted face normals.
PrimitiveGeometry extractSlot(const Mesh& mesh, MaterialSlot slot, bool normalsForAll) {
    PrimitiveGeometry geometry;
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> remap(mesh.vertexCount(), kUnused);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        if (mesh.material(t) != slot) continue;
        for (std::size_t corner = 0; corner < 3; ++corner) {
            const std::uint32_t vertex = mesh.indices[3 * t + corner];
            if (remap[vertex] == kUnused) {
                remap[vertex] = static_cast<std::uint32_t>(geometry.vertexCount());
                appendComponents(geometry.positions, mesh.positions[vertex]);
                if (mesh.hasNormals()) {
                    appendComponents(geometry.normals, mesh.normals[vertex]);
                } else if (normalsForAll) {
                    appendComponents(geometry.normals, glm::vec3(0.0f));
                }
                if (mesh.hasUVs()) appendComponents(geometry.uvs, mesh.uvs[vertex]);
                if (mesh.hasTangents()) appendComponents(geometry.tangents, mesh.tangents[vertex]);
                if (mesh.hasColors()) appendComponents(geometry.colors, mesh.colors[vertex]);
            }
            geometry.indices.push_back(remap[vertex]);
        }
    }
    return geometry;
}

glm::dvec3 vec3At(const std::vector<float>& values, std::size_t i) {
    return {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
}

/// Area-weighted face normals per vertex: the fallback for missing or zero normals.
std::vector<glm::dvec3> faceNormalSums(const PrimitiveGeometry& g) {
    std::vector<glm::dvec3> sums(g.vertexCount(), glm::dvec3(0.0));
    for (std::size_t i = 0; i + 2 < g.indices.size(); i += 3) {
        const glm::dvec3 a = vec3At(g.positions, g.indices[i]);
        const glm::dvec3 n = glm::cross(vec3At(g.positions, g.indices[i + 1]) - a, vec3At(g.positions, g.indices[i + 2]) - a);
        for (std::size_t c = 0; c < 3; ++c) sums[g.indices[i + c]] += n;
    }
    return sums;
}

bool usableDirection(const glm::dvec3& v) {
    const double length = glm::length(v);
    return std::isfinite(length) && length > kMinDirectionLength;
}

/// Any unit vector perpendicular to `n`.
glm::dvec3 perpendicular(const glm::dvec3& n) {
    const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(n, axis));
}

/// glTF requires unit NORMAL and TANGENT.xyz and TANGENT.w = +-1; a Mesh may
/// hold zeros where appendMesh filled a missing attribute.
void makeDirectionsValid(PrimitiveGeometry& g) {
    std::vector<glm::dvec3> fallback;
    for (std::size_t v = 0; v < g.normals.size() / 3; ++v) {
        glm::dvec3 n = vec3At(g.normals, v);
        if (!usableDirection(n)) {
            if (fallback.empty()) fallback = faceNormalSums(g);
            n = usableDirection(fallback[v]) ? fallback[v] : glm::dvec3(0, 0, 1);
        }
        n = glm::normalize(n);
        for (int c = 0; c < 3; ++c) g.normals[3 * v + static_cast<std::size_t>(c)] = static_cast<float>(n[c]);
    }
    for (std::size_t v = 0; v < g.tangents.size() / 4; ++v) {
        glm::dvec3 t(g.tangents[4 * v], g.tangents[4 * v + 1], g.tangents[4 * v + 2]);
        if (!usableDirection(t)) t = perpendicular(g.normals.empty() ? glm::dvec3(0, 0, 1) : vec3At(g.normals, v));
        t = glm::normalize(t);
        for (int c = 0; c < 3; ++c) g.tangents[4 * v + static_cast<std::size_t>(c)] = static_cast<float>(t[c]);
        g.tangents[4 * v + 3] = g.tangents[4 * v + 3] < 0.0f ? -1.0f : 1.0f;
    }
    for (float& channel : g.colors) channel = std::isfinite(channel) ? std::clamp(channel, 0.0f, 1.0f) : 1.0f;
}

void requireFiniteFloats(const std::vector<float>& values, const std::string& what) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i])) fail(what + " is not finite in float precision (value " + std::to_string(i) + ")");
    }
}

// ---------------------------------------------------------------- primitives

/// Plain (uncompressed) accessors for every attribute present.
tinygltf::Primitive encodePlainPrimitive(BufferBuilder& buffers, const PrimitiveGeometry& g) {
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = buffers.addFloatAccessor(g.positions, 3, /*withBounds=*/true);
    if (!g.normals.empty()) primitive.attributes["NORMAL"] = buffers.addFloatAccessor(g.normals, 3, false);
    if (!g.uvs.empty()) primitive.attributes["TEXCOORD_0"] = buffers.addFloatAccessor(g.uvs, 2, false);
    if (!g.tangents.empty()) primitive.attributes["TANGENT"] = buffers.addFloatAccessor(g.tangents, 4, false);
    if (!g.colors.empty()) primitive.attributes["COLOR_0"] = buffers.addFloatAccessor(g.colors, 4, false);
    primitive.indices = buffers.addIndexAccessor(g.indices);
    return primitive;
}

detail::DracoSettings dracoSettings(const WriteOptions& options) {
    return {options.positionBits, options.normalBits, options.uvBits, options.compressionLevel};
}

/// KHR_draco_mesh_compression: one Draco stream in one bufferView; the
/// accessors describe what decoding yields.
tinygltf::Primitive encodeCompressedPrimitive(BufferBuilder& buffers, const PrimitiveGeometry& g, const PositionGrid& grid,
                                             const WriteOptions& options) {
    const detail::DracoPrimitive draco = detail::encodeDracoPrimitive(g, grid, dracoSettings(options));
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Value::Object dracoAttributes;
    auto declare = [&](const std::string& semantic, int dracoId, int type) {
        if (dracoId < 0) return;
        primitive.attributes[semantic] = buffers.addDracoAccessor(TINYGLTF_COMPONENT_TYPE_FLOAT, type, draco.vertexCount);
        dracoAttributes[semantic] = tinygltf::Value(dracoId);
    };
    declare("POSITION", draco.positionId, TINYGLTF_TYPE_VEC3);
    declare("NORMAL", draco.normalId, TINYGLTF_TYPE_VEC3);
    declare("TEXCOORD_0", draco.uvId, TINYGLTF_TYPE_VEC2);
    declare("TANGENT", draco.tangentId, TINYGLTF_TYPE_VEC4);
    declare("COLOR_0", draco.colorId, TINYGLTF_TYPE_VEC4);
    buffers.setAccessorBounds(primitive.attributes["POSITION"], draco.positionMin, draco.positionMax);
    primitive.indices = buffers.addDracoAccessor(TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, draco.indexCount);
    const int view = buffers.addView(draco.bytes.data(), draco.bytes.size(), 0);  // compressed data has no target
    primitive.extensions[kDracoExtension] = tinygltf::Value(tinygltf::Value::Object{
        {"bufferView", tinygltf::Value(view)}, {"attributes", tinygltf::Value(std::move(dracoAttributes))}});
    return primitive;
}

/// The encoder seam: `options.draco` chooses the Draco encoder; `grid` is the node's.
tinygltf::Primitive encodePrimitive(BufferBuilder& buffers, const PrimitiveGeometry& g, const PositionGrid& grid,
                                    const WriteOptions& options) {
    return options.draco ? encodeCompressedPrimitive(buffers, g, grid, options) : encodePlainPrimitive(buffers, g);
}

// ---------------------------------------------------------------- materials

/// Creates materials (and their textures) on first use, one per slot.
class MaterialTable {
public:
    MaterialTable(tinygltf::Model& model, BufferBuilder& buffers, const WriteOptions& options)
        : model_(model), buffers_(buffers), options_(options) {}

    int indexOf(MaterialSlot slot) {
        int& index = indices_[static_cast<std::size_t>(slot)];
        if (index < 0) {
            const bool interior = slot == MaterialSlot::Interior;
            index = addMaterial(interior ? options_.interior : options_.surface,
                                interior ? detail::kInteriorSlotTag : detail::kSurfaceSlotTag);
        }
        return index;
    }

private:
    int addMaterial(const MaterialDesc& desc, const char* slotTag) {
        tinygltf::Material material;
        material.name = desc.name;
        auto& pbr = material.pbrMetallicRoughness;
        pbr.baseColorFactor = {tidy(desc.baseColor.r), tidy(desc.baseColor.g), tidy(desc.baseColor.b),
                               tidy(desc.baseColor.a)};
        pbr.metallicFactor = tidy(desc.metallic);
        pbr.roughnessFactor = tidy(desc.roughness);
        if (!desc.textureImage.empty()) pbr.baseColorTexture.index = addTexture(desc);
        // std::string, not const char*: tinygltf::Value(const char*) would pick Value(bool).
        const tinygltf::Value tag{std::string(slotTag)};
        material.extras = tinygltf::Value(tinygltf::Value::Object{{detail::kSlotExtrasKey, tag}});
        model_.materials.push_back(std::move(material));
        return static_cast<int>(model_.materials.size() - 1);
    }

    int addTexture(const MaterialDesc& desc) {
        tinygltf::Image image;
        image.name = desc.name;
        image.mimeType = desc.textureMimeType;
        image.bufferView = buffers_.addView(desc.textureImage.data(), desc.textureImage.size(), 0);  // images have no target
        model_.images.push_back(std::move(image));
        tinygltf::Texture texture;
        texture.sampler = samplerIndex();
        texture.source = static_cast<int>(model_.images.size() - 1);
        model_.textures.push_back(texture);
        return static_cast<int>(model_.textures.size() - 1);
    }

    int samplerIndex() {
        if (model_.samplers.empty()) {
            tinygltf::Sampler sampler;
            sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
            sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
            model_.samplers.push_back(sampler);  // wrap modes default to REPEAT
        }
        return 0;
    }

    tinygltf::Model& model_;
    BufferBuilder& buffers_;
    const WriteOptions& options_;
    std::array<int, 2> indices_{-1, -1};
};

// ---------------------------------------------------------------- model

/// The node's mesh (index into model.meshes), or -1 when it has no triangles.
int addMesh(tinygltf::Model& model, BufferBuilder& buffers, MaterialTable& materials, const ExportNode& node,
            const WriteOptions& options, std::size_t& collapsedTriangles) {
    if (const MeshDataError error = checkMeshData(node.mesh); error != MeshDataError::None) {
        fail("node '" + node.name + "': " + toString(error));
    }
    constexpr std::array kSlots{MaterialSlot::Surface, MaterialSlot::Interior};
    std::vector<PrimitiveGeometry> geometries;
    for (const MaterialSlot slot : kSlots) {
        geometries.push_back(extractSlot(node.mesh, slot, options.computeMissingNormals));
        requireFiniteFloats(geometries.back().positions, "node '" + node.name + "' position");
        makeDirectionsValid(geometries.back());
    }
    // One grid for the whole node: shared rim vertices quantize identically.
    const PositionGrid grid = detail::enclosingGrid(geometries);
    if (options.draco) {
        for (PrimitiveGeometry& geometry : geometries) {
            collapsedTriangles += detail::snapToGrid(geometry, grid, options.positionBits);
        }
    }
    tinygltf::Mesh mesh;
    mesh.name = node.name;
    for (std::size_t s = 0; s < kSlots.size(); ++s) {
        if (geometries[s].indices.empty()) continue;
        tinygltf::Primitive primitive = encodePrimitive(buffers, geometries[s], grid, options);
        primitive.material = materials.indexOf(kSlots[s]);
        mesh.primitives.push_back(std::move(primitive));
    }
    if (mesh.primitives.empty()) return -1;
    model.meshes.push_back(std::move(mesh));
    return static_cast<int>(model.meshes.size() - 1);
}

tinygltf::Model buildModel(const std::vector<ExportNode>& nodes, const WriteOptions& options,
                           std::size_t& collapsedTriangles) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = kGenerator;
    BufferBuilder buffers(model);
    MaterialTable materials(model, buffers, options);
    tinygltf::Scene scene;
    for (const ExportNode& exportNode : nodes) {
        tinygltf::Node node;
        node.name = exportNode.name;
        node.mesh = addMesh(model, buffers, materials, exportNode, options, collapsedTriangles);
        if (exportNode.translation != glm::dvec3(0.0)) {
            node.translation = {exportNode.translation.x, exportNode.translation.y, exportNode.translation.z};
            if (!std::all_of(node.translation.begin(), node.translation.end(), [](double v) { return std::isfinite(v); })) {
                fail("node '" + exportNode.name + "': translation is not finite");
            }
        }
        model.nodes.push_back(std::move(node));
        scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    }
    model.scenes.push_back(std::move(scene));
    model.defaultScene = 0;
    if (options.draco && !model.meshes.empty()) {
        model.extensionsUsed.push_back(kDracoExtension);
        model.extensionsRequired.push_back(kDracoExtension);  // no uncompressed fallback is written
    }
    return model;
}

std::vector<unsigned char> serializeGlb(const tinygltf::Model& model) {
    std::ostringstream stream(std::ios::binary);
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/false, /*writeBinary=*/true) || !stream) {
        fail("tinygltf could not serialise the model");
    }
    const std::string bytes = stream.str();
    return {bytes.begin(), bytes.end()};
}

void writeFile(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    if (!file) fail("cannot create file");
    file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) fail("write error (disk full?)");
}

/// Runs `body`, turning every failure into `error` (prefixed by `context`).
template <typename Body>
bool guarded(const std::string& context, std::string& error, Body&& body) {
    try {
        body();
        return true;
    } catch (const detail::FormatError& e) {
        error = context + e.what();
    } catch (const std::bad_alloc&) {
        error = context + "out of memory";
    } catch (const std::exception& e) {
        error = context + e.what();
    } catch (...) {
        error = context + "unknown error";
    }
    return false;
}

}  // namespace

ExportNode recentered(ExportNode node) {
    const glm::dvec3 centroid = volumeProperties(node.mesh).centroid;
    for (glm::dvec3& p : node.mesh.positions) p -= centroid;
    node.translation += centroid;
    return node;
}

EncodeResult encodeGlb(const std::vector<ExportNode>& nodes, const WriteOptions& options) {
    EncodeResult result;
    result.ok = guarded("", result.error, [&] {
        result.bytes = serializeGlb(buildModel(nodes, options, result.collapsedTriangles));
    });
    if (!result.ok) {
        result.bytes.clear();
        result.collapsedTriangles = 0;
    }
    return result;
}

WriteResult writeGlb(const std::string& path, const std::vector<ExportNode>& nodes, const WriteOptions& options) {
    WriteResult result;
    EncodeResult encoded = encodeGlb(nodes, options);
    if (!encoded.ok) {
        result.error = path + ": " + encoded.error;
        return result;
    }
    result.ok = guarded(path + ": ", result.error, [&] { writeFile(path, encoded.bytes); });
    if (result.ok) {
        result.bytes = encoded.bytes.size();
        result.collapsedTriangles = encoded.collapsedTriangles;
    }
    return result;
}

}  // namespace freecut::gltf
