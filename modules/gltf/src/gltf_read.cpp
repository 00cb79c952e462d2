// readGltfFile / readGltfMemory: tinygltf parses (and decodes Draco), then the
// scene graph is walked and every triangle primitive is converted into one
// freecut::Mesh in scene space. Everything tinygltf leaves unchecked (accessor
// bounds, index ranges, node hierarchy shape) is checked here.

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <numeric>
#include <sstream>
#include <string_view>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "accessor_reader.h"
#include "draco_preflight.h"
#include "format_error.h"
#include "freecut/gltf/gltf.h"
#include "glb_container.h"
#include "material_read.h"
#include "material_slots.h"
#include "tinygltf_config.h"

namespace freecut::gltf {

namespace {

using detail::AccessorData;
using detail::fail;

constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";

// ---------------------------------------------------------------- loading

void appendLines(const std::string& text, std::vector<std::string>& lines) {
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);) {
        if (!line.empty()) lines.push_back(line);
    }
}

std::string firstLines(const std::string& text) {
    std::vector<std::string> lines;
    appendLines(text, lines);
    std::string joined;
    for (const std::string& line : lines) joined += (joined.empty() ? "" : "; ") + line;
    return joined.empty() ? "unknown parse error" : joined;
}

bool looksLikeJson(const std::vector<unsigned char>& bytes) {
    constexpr std::size_t kUtf8BomSize = 3;
    std::size_t start = 0;
    if (bytes.size() >= kUtf8BomSize && bytes[0] == 0xEF && bytes[1] == 0xBB && bytes[2] == 0xBF) start = kUtf8BomSize;
    const auto first = std::find_if(bytes.begin() + static_cast<std::ptrdiff_t>(start), bytes.end(),
                                    [](unsigned char c) { return !std::isspace(c); });
    return first != bytes.end() && *first == '{';
}

/// A GLB's chunks, with clear messages for the container problems tinygltf
/// only calls "Invalid glTF binary". A GLB whose chunks do not fit the
/// length its header declares fails too: tinygltf reads such a file up to
/// its real end, so the Draco preflight (which reads the chunks as split
/// here) must not be skipped for it (found by fuzz_gltf:
/// tests/data/malformed/glb-bin-chunk-past-declared-length.glb, a BIN chunk
/// past the declared length and a bufferView naming a buffer that does not
/// exist, read out of bounds in tinygltf's Draco decoding).
detail::GlbChunks glbChunks(const std::vector<unsigned char>& bytes) {
    constexpr std::size_t kMinimalGlb = 20;  // header + JSON chunk header
    if (bytes.size() < kMinimalGlb) fail("truncated GLB: only " + std::to_string(bytes.size()) + " bytes");
    std::uint32_t declared = 0;
    std::memcpy(&declared, bytes.data() + 8, sizeof declared);
    if (declared > bytes.size()) {
        fail("truncated GLB: the header declares " + std::to_string(declared) + " bytes but the file has " +
             std::to_string(bytes.size()));
    }
    const auto chunks = detail::splitGlb(bytes);
    if (!chunks) fail("malformed GLB: its JSON or BIN chunk runs past the length its header declares");
    return *chunks;
}

/// The JSON (and BIN chunk) the Draco preflight checks.
detail::PreflightInput preflightInput(const std::vector<unsigned char>& bytes, bool binary) {
    if (!binary) return {std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())};
    const detail::GlbChunks chunks = glbChunks(bytes);
    return {chunks.json, chunks.bin, chunks.binSize};
}

tinygltf::Model parseModel(const std::vector<unsigned char>& bytes, const std::string& baseDir,
                           std::vector<std::string>& warnings) {
    if (bytes.empty()) fail("empty file");
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("file too large for glTF (4 GiB or more)");
    const bool binary = detail::hasGlbMagic(bytes);
    if (!binary && !looksLikeJson(bytes)) {
        fail("not a glTF file: bad magic (expected a 'glTF' binary header or a JSON object)");
    }
    if (std::string problem = detail::checkDracoPrimitives(preflightInput(bytes, binary)); !problem.empty()) {
        fail(problem);
    }

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(detail::keepEncodedImage, nullptr);
    tinygltf::Model model;
    std::string error;
    std::string warning;
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(), size, baseDir)
                           : loader.LoadASCIIFromString(&model, &error, &warning,
                                                        reinterpret_cast<const char*>(bytes.data()), size, baseDir);
    appendLines(warning, warnings);
    if (!ok) fail("glTF parse error: " + firstLines(error));
    appendLines(error, warnings);  // non-fatal complaints
    return model;
}

void checkRequiredExtensions(const tinygltf::Model& model) {
    // Extensions that only concern materials, textures or lights cannot make
    // the geometry wrong; anything else we do not implement could.
    constexpr std::array<std::string_view, 4> kHarmlessPrefixes{"KHR_materials_", "KHR_texture_", "EXT_texture_",
                                                                "KHR_lights_"};
    for (const std::string& extension : model.extensionsRequired) {
        if (extension == kDracoExtension || extension == "KHR_mesh_quantization") continue;
        const bool harmless = std::any_of(kHarmlessPrefixes.begin(), kHarmlessPrefixes.end(),
                                          [&](std::string_view prefix) { return extension.starts_with(prefix); });
        if (!harmless) fail("requires unsupported extension " + extension);
    }
}

// ---------------------------------------------------------------- scene graph

void requireFinite(const std::vector<double>& values, const std::string& what) {
    if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
        fail(what + " is not finite");
    }
}

glm::dmat4 localTransform(const tinygltf::Node& node, const std::string& what) {
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) fail(what + ": matrix must have 16 numbers");
        requireFinite(node.matrix, what + " matrix");
        return glm::make_mat4(node.matrix.data());  // both column-major
    }
    glm::dmat4 transform(1.0);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3) fail(what + ": translation must have 3 numbers");
        requireFinite(node.translation, what + " translation");
        transform = glm::translate(transform, glm::make_vec3(node.translation.data()));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4) fail(what + ": rotation must have 4 numbers");
        requireFinite(node.rotation, what + " rotation");
        const glm::dquat rotation(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        if (glm::length(rotation) == 0.0) fail(what + ": rotation is a zero quaternion");
        transform *= glm::mat4_cast(glm::normalize(rotation));  // tolerate slightly non-unit files
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3) fail(what + ": scale must have 3 numbers");
        requireFinite(node.scale, what + " scale");
        transform = glm::scale(transform, glm::make_vec3(node.scale.data()));
    }
    return transform;
}

/// A mesh placed in the scene by one node.
struct MeshInstance {
    int mesh = -1;
    int node = -1;
    glm::dmat4 world{1.0};
};

void requireNodeIndex(const tinygltf::Model& model, int index, const std::string& where) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.nodes.size()) {
        fail(where + " refers to missing node " + std::to_string(index));
    }
}

/// Roots to draw: the default scene; else every scene's roots; else (no
/// scenes at all) every node that is nobody's child.
std::vector<int> sceneRoots(const tinygltf::Model& model, std::vector<std::string>& warnings) {
    std::vector<int> roots;
    const bool defaultValid = model.defaultScene >= 0 && static_cast<std::size_t>(model.defaultScene) < model.scenes.size();
    if (model.defaultScene >= 0 && !defaultValid) warnings.push_back("default scene does not exist; using all scenes");
    if (defaultValid) {
        roots = model.scenes[static_cast<std::size_t>(model.defaultScene)].nodes;
    } else if (!model.scenes.empty()) {
        for (const tinygltf::Scene& scene : model.scenes) roots.insert(roots.end(), scene.nodes.begin(), scene.nodes.end());
    } else {
        std::vector<bool> isChild(model.nodes.size(), false);
        for (const tinygltf::Node& node : model.nodes) {
            for (int child : node.children) {
                if (child >= 0 && static_cast<std::size_t>(child) < isChild.size()) isChild[static_cast<std::size_t>(child)] = true;
            }
        }
        for (std::size_t i = 0; i < model.nodes.size(); ++i) {
            if (!isChild[i]) roots.push_back(static_cast<int>(i));
        }
    }
    for (int root : roots) requireNodeIndex(model, root, "scene");
    return roots;
}

/// Walks the hierarchy below `root` iteratively (a hostile file may nest
/// deeper than the call stack) and rejects cycles and shared children, which
/// the spec forbids and which would otherwise loop forever.
void collectInstances(const tinygltf::Model& model, int root, int generation, std::vector<int>& visitedIn,
                      std::vector<MeshInstance>& instances) {
    std::vector<std::pair<int, glm::dmat4>> pending{{root, glm::dmat4(1.0)}};
    while (!pending.empty()) {
        const auto [index, parentWorld] = pending.back();
        pending.pop_back();
        const std::string what = "node " + std::to_string(index);
        int& visited = visitedIn[static_cast<std::size_t>(index)];
        if (visited == generation) fail(what + " appears twice in the hierarchy (cycle or shared child)");
        visited = generation;
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
        const glm::dmat4 world = parentWorld * localTransform(node, what);
        if (node.mesh >= 0) {
            if (static_cast<std::size_t>(node.mesh) >= model.meshes.size()) fail(what + " refers to missing mesh");
            instances.push_back({node.mesh, index, world});
        }
        for (int child : node.children) {
            requireNodeIndex(model, child, what);
            pending.emplace_back(child, world);
        }
    }
}

std::vector<MeshInstance> meshInstances(const tinygltf::Model& model, std::vector<std::string>& warnings) {
    std::vector<MeshInstance> instances;
    std::vector<int> visitedIn(model.nodes.size(), -1);
    const std::vector<int> roots = sceneRoots(model, warnings);
    for (std::size_t r = 0; r < roots.size(); ++r) {
        collectInstances(model, roots[r], static_cast<int>(r), visitedIn, instances);
    }
    return instances;
}

// ---------------------------------------------------------------- primitives

int attributeAccessor(const tinygltf::Primitive& primitive, const std::string& semantic) {
    const auto it = primitive.attributes.find(semantic);
    return it == primitive.attributes.end() ? -1 : it->second;
}

/// Reads an optional attribute; empty when the primitive does not have it.
AccessorData readAttribute(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                           const std::string& semantic, detail::AccessorShape shape, std::size_t vertexCount,
                           const std::string& what) {
    const int accessor = attributeAccessor(primitive, semantic);
    if (accessor < 0) return {};
    const std::string name = semantic + " of " + what;
    AccessorData data = detail::readAccessor(model, accessor, shape, name);
    if (data.count != vertexCount) {
        fail(name + ": " + std::to_string(data.count) + " values for " + std::to_string(vertexCount) + " vertices");
    }
    requireFinite(data.values, name);
    return data;
}

/// Triangle list from the primitive's indices in TRIANGLES, TRIANGLE_STRIP or
/// TRIANGLE_FAN order (glTF 2.0 §3.7.2.1). Strip and fan triangles that repeat
/// a vertex are the usual stitching degenerates and are dropped.
std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& indices, int mode, const std::string& what) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (indices.size() % 3 != 0) fail(what + ": " + std::to_string(indices.size()) + " indices is not a multiple of 3");
        return indices;
    }
    std::vector<std::uint32_t> triangles;
    for (std::size_t i = 0; i + 2 < indices.size(); ++i) {
        std::array<std::uint32_t, 3> corners{};
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            // Every other strip triangle is listed clockwise: swap to keep the winding.
            corners = i % 2 == 0 ? std::array{indices[i], indices[i + 1], indices[i + 2]}
                                 : std::array{indices[i + 1], indices[i], indices[i + 2]};
        } else {
            corners = {indices[i + 1], indices[i + 2], indices[0]};
        }
        if (corners[0] == corners[1] || corners[1] == corners[2] || corners[0] == corners[2]) continue;
        triangles.insert(triangles.end(), corners.begin(), corners.end());
    }
    return triangles;
}

std::vector<std::uint32_t> primitiveIndices(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                            std::size_t vertexCount, const std::string& what) {
    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        indices = detail::readIndexAccessor(model, primitive.indices, "indices of " + what);
    } else {
        indices.resize(vertexCount);
        std::iota(indices.begin(), indices.end(), 0u);
    }
    for (std::size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertexCount) {
            fail(what + ": index " + std::to_string(indices[i]) + " (at " + std::to_string(i) +
                 ") out of range, the primitive has " + std::to_string(vertexCount) + " vertices");
        }
    }
    return triangleList(indices, primitive.mode, what);
}

/// tinygltf ignores a failed Draco decode, leaving the accessors without data.
void requireDracoDecoded(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& what) {
    const auto extension = primitive.extensions.find(kDracoExtension);
    if (extension == primitive.extensions.end()) return;
    const tinygltf::Value& attributes = extension->second.Get("attributes");
    for (const std::string& semantic : attributes.Keys()) {
        const int accessor = attributeAccessor(primitive, semantic);
        if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size() ||
            model.accessors[static_cast<std::size_t>(accessor)].bufferView < 0) {
            fail(what + ": Draco-compressed " + semantic + " could not be decoded");
        }
    }
}

template <typename Vec>
std::vector<Vec> toVectors(const AccessorData& data, float fillLast) {
    std::vector<Vec> out(data.count, Vec(fillLast));
    constexpr int kWidth = Vec::length();
    for (std::size_t i = 0; i < data.count; ++i) {
        for (int c = 0; c < std::min(kWidth, data.components); ++c) out[i][c] = static_cast<float>(data.at(i, c));
    }
    return out;
}

/// One primitive in its mesh's local frame.
Mesh readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& what) {
    requireDracoDecoded(model, primitive, what);
    const int positionAccessor = attributeAccessor(primitive, "POSITION");
    if (positionAccessor < 0) fail(what + ": no POSITION attribute");
    const std::size_t vertexCount = detail::accessorCount(model, positionAccessor, "POSITION of " + what);
    const AccessorData positions = readAttribute(model, primitive, "POSITION", {3, 3}, vertexCount, what);

    Mesh mesh;
    mesh.positions.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        mesh.positions[i] = {positions.at(i, 0), positions.at(i, 1), positions.at(i, 2)};
    }
    mesh.normals = toVectors<glm::vec3>(readAttribute(model, primitive, "NORMAL", {3, 3}, vertexCount, what), 0.0f);
    mesh.uvs = toVectors<glm::vec2>(readAttribute(model, primitive, "TEXCOORD_0", {2, 2}, vertexCount, what), 0.0f);
    mesh.tangents = toVectors<glm::vec4>(readAttribute(model, primitive, "TANGENT", {4, 4}, vertexCount, what), 1.0f);
    // COLOR_0 may be RGB: alpha defaults to opaque.
    mesh.colors = toVectors<glm::vec4>(readAttribute(model, primitive, "COLOR_0", {3, 4}, vertexCount, what), 1.0f);
    mesh.indices = primitiveIndices(model, primitive, vertexCount, what);
    if (detail::isInteriorMaterial(model, primitive.material)) {
        mesh.materials.assign(mesh.triangleCount(), MaterialSlot::Interior);
    }
    return mesh;
}

// ---------------------------------------------------------------- transforms

/// A node's world transform, prepared for positions, normals and tangents.
struct PreparedTransform {
    glm::dmat4 matrix{1.0};
    glm::dmat3 linear{1.0};
    glm::dmat3 normalMatrix{1.0};  ///< inverse transpose of `linear`, up to a positive factor
    bool mirrors = false;          ///< negative determinant: winding and tangent handedness flip
    bool identity = true;
};

PreparedTransform prepareTransform(const glm::dmat4& matrix) {
    PreparedTransform t;
    t.matrix = matrix;
    t.identity = matrix == glm::dmat4(1.0);
    t.linear = glm::dmat3(matrix);
    const double determinant = glm::determinant(t.linear);
    t.mirrors = determinant < 0.0;
    // The cofactor matrix is det * inverse-transpose and exists even for a
    // singular (zero-scale) transform; the sign keeps normals pointing out.
    const glm::dmat3 cofactor(glm::cross(t.linear[1], t.linear[2]), glm::cross(t.linear[2], t.linear[0]),
                              glm::cross(t.linear[0], t.linear[1]));
    t.normalMatrix = t.mirrors ? -cofactor : cofactor;
    return t;
}

glm::vec3 normalizedOrZero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0.0 ? glm::vec3(v / length) : glm::vec3(0.0f);
}

void applyTransform(Mesh& mesh, const PreparedTransform& t, const std::string& what) {
    if (!t.identity) {
        for (glm::dvec3& p : mesh.positions) p = glm::dvec3(t.matrix * glm::dvec4(p, 1.0));
        for (glm::vec3& n : mesh.normals) n = normalizedOrZero(t.normalMatrix * glm::dvec3(n));
        for (glm::vec4& tangent : mesh.tangents) {
            const glm::vec3 direction = normalizedOrZero(t.linear * glm::dvec3(tangent));
            tangent = glm::vec4(direction, t.mirrors ? -tangent.w : tangent.w);
        }
        if (t.mirrors) {
            for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
        }
    }
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3& p = mesh.positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            fail(what + ": non-finite position at vertex " + std::to_string(i));
        }
    }
}

// ---------------------------------------------------------------- assembly

bool isTriangleMode(int mode) {
    return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

/// Every triangle primitive one node instance draws, in scene space.
Mesh readInstance(const tinygltf::Model& model, const MeshInstance& instance, std::size_t& ignoredPrimitives,
                  std::vector<detail::PrimitiveMaterial>& materials) {
    Mesh combined;
    const PreparedTransform transform = prepareTransform(instance.world);
    const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(instance.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = mesh.primitives[p];
        if (!isTriangleMode(primitive.mode)) {
            ++ignoredPrimitives;
            continue;
        }
        const std::string what = "mesh " + std::to_string(instance.mesh) + " primitive " + std::to_string(p) +
                                 " (node " + std::to_string(instance.node) + ")";
        Mesh part = readPrimitive(model, primitive, what);
        applyTransform(part, transform, what);
        materials.push_back({primitive.material, detail::isInteriorMaterial(model, primitive.material)});
        appendMesh(combined, part);
    }
    return combined;
}

/// What a scene holds: one NodeMesh per node instance with triangles, in
/// scene traversal order, and the materials of its slots.
struct SceneContent {
    std::vector<NodeMesh> nodes;
    detail::SceneMaterials materials;
};

SceneContent assembleNodes(const tinygltf::Model& model, std::vector<std::string>& warnings) {
    SceneContent content;
    std::size_t ignoredPrimitives = 0;
    std::vector<detail::PrimitiveMaterial> used;
    for (const MeshInstance& instance : meshInstances(model, warnings)) {
        Mesh mesh = readInstance(model, instance, ignoredPrimitives, used);
        if (!mesh.empty()) {
            content.nodes.push_back({model.nodes[static_cast<std::size_t>(instance.node)].name, std::move(mesh)});
        }
    }
    if (ignoredPrimitives > 0) {
        warnings.push_back(std::to_string(ignoredPrimitives) + " point or line primitive(s) ignored");
    }
    if (content.nodes.empty()) fail("no triangles: the scene has no triangle primitive with faces");
    content.materials = detail::sceneMaterials(model, used, warnings);
    return content;
}

std::vector<unsigned char> readWholeFile(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) fail("cannot open file");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (file.bad()) fail("read error");
    return bytes;
}

/// Runs `read(result)` and turns every failure into `result.error` prefixed by
/// `name`; a failed result keeps only its error and warnings.
template <typename Result, typename Read>
Result guardedRead(const std::string& name, Read&& read) {
    Result result;
    try {
        read(result);
        result.ok = true;
    } catch (const detail::FormatError& error) {
        result.error = name + ": " + error.what();
    } catch (const std::bad_alloc&) {
        result.error = name + ": out of memory while reading (corrupt counts?)";
    } catch (const std::exception& error) {
        result.error = name + ": " + error.what();
    } catch (...) {
        result.error = name + ": unknown error while reading";
    }
    if (result.ok) return result;
    Result failed;
    failed.error = std::move(result.error);
    failed.warnings = std::move(result.warnings);
    return failed;
}

/// `assemble(model, warnings)` over the parsed file in `bytes`.
template <typename Result, typename Assemble>
Result readMemory(const std::vector<unsigned char>& bytes, const std::string& name, const std::string& baseDir,
                  Assemble&& assemble) {
    return guardedRead<Result>(name, [&](Result& result) {
        const tinygltf::Model model = parseModel(bytes, baseDir, result.warnings);
        checkRequiredExtensions(model);
        assemble(model, result);
    });
}

/// The file's bytes and the folder its external URIs resolve from; an error result when unreadable.
template <typename Result, typename Assemble>
Result readFile(const std::string& path, Assemble&& assemble) {
    std::vector<unsigned char> bytes;
    Result opened = guardedRead<Result>(path, [&](Result&) { bytes = readWholeFile(path); });
    if (!opened.ok) return opened;
    std::string baseDir;
    try {
        baseDir = std::filesystem::path(path).parent_path().string();
    } catch (...) {  // path conversion can throw on odd encodings; then URIs resolve from the working directory
    }
    return readMemory<Result>(bytes, path, baseDir, assemble);
}

void assembleSceneInto(const tinygltf::Model& model, ReadResult& result) {
    SceneContent content = assembleNodes(model, result.warnings);
    for (const NodeMesh& node : content.nodes) appendMesh(result.mesh, node.mesh);
    result.surfaceMaterial = std::move(content.materials.surface);
    result.interiorMaterial = std::move(content.materials.interior);
}

void assembleNodesInto(const tinygltf::Model& model, ReadNodesResult& result) {
    SceneContent content = assembleNodes(model, result.warnings);
    result.nodes = std::move(content.nodes);
    result.surfaceMaterial = std::move(content.materials.surface);
    result.interiorMaterial = std::move(content.materials.interior);
}

}  // namespace

ReadResult readGltfMemory(const std::vector<unsigned char>& bytes, const std::string& name, const std::string& baseDir) {
    return readMemory<ReadResult>(bytes, name, baseDir, assembleSceneInto);
}

ReadResult readGltfFile(const std::string& path) { return readFile<ReadResult>(path, assembleSceneInto); }

ReadNodesResult readGltfNodesMemory(const std::vector<unsigned char>& bytes, const std::string& name,
                                    const std::string& baseDir) {
    return readMemory<ReadNodesResult>(bytes, name, baseDir, assembleNodesInto);
}

ReadNodesResult readGltfNodes(const std::string& path) { return readFile<ReadNodesResult>(path, assembleNodesInto); }

}  // namespace freecut::gltf
