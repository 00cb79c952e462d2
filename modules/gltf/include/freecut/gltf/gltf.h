#pragma once
// glTF 2.0 (.gltf / .glb) reading and writing for freecut meshes, through
// tinygltf, with KHR_draco_mesh_compression decoding and encoding.
// No exceptions cross this boundary: results carry ok + a message.

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/gtc/quaternion.hpp>

#include "freecut/cut/mesh.h"
#include "freecut/cut/validate.h"

namespace freecut::gltf {

/// A glTF metallic-roughness material: what the writer emits for a slot and
/// what the reader returns of an input's materials.
struct MaterialDesc {
    std::string name;
    glm::vec4 baseColor{1.0f};  ///< baseColorFactor, linear RGBA
    float metallic = 0.0f;      ///< metallicFactor, 0..1
    float roughness = 0.8f;     ///< roughnessFactor, 0..1
    /// Optional base-colour texture: the encoded image file's bytes, embedded
    /// as they are (no re-encoding), of type textureMimeType.
    std::vector<unsigned char> textureImage;
    std::string textureMimeType = "image/png";  ///< "image/png" or "image/jpeg"
};

struct ReadResult {
    bool ok = false;
    Mesh mesh;            ///< every triangle primitive of the default scene, node transforms applied
    std::string error;    ///< when !ok: names the file and the reason
    std::vector<std::string> warnings;  ///< tinygltf's warnings and ours (skipped primitives, ...); also when ok
    /// The input's own materials, for re-export (the cutter keeps only the
    /// slot of each triangle): the material of the first triangle primitive
    /// of the Surface slot, and of the Interior slot, in scene order, with
    /// its base-colour texture when it has a PNG or JPEG one. Empty when no
    /// primitive of that slot names a material. A scene with several
    /// different surface materials says so in the warnings.
    std::optional<MaterialDesc> surfaceMaterial;
    std::optional<MaterialDesc> interiorMaterial;
};

/// Reads a .gltf or .glb file (Draco-compressed primitives included). Node
/// transforms (TRS or matrix, through the hierarchy) are applied to positions,
/// normals and tangents. Primitives in TRIANGLES, TRIANGLE_STRIP or
/// TRIANGLE_FAN mode are read; points and lines are ignored. A file with no
/// triangles is an error. A material named "interior" (or one that writeGlb
/// tagged as the interior slot, whatever its name) maps to MaterialSlot::Interior.
/// Vertices stay split per primitive and per corner as stored; a transform
/// with negative determinant flips the triangles' winding so they stay
/// counter-clockwise seen from outside.
[[nodiscard]] ReadResult readGltfFile(const std::string& path);
/// Same from memory; `name` is used in error messages; `baseDir` resolves external URIs.
[[nodiscard]] ReadResult readGltfMemory(const std::vector<unsigned char>& bytes, const std::string& name,
                                        const std::string& baseDir = "");

struct NodeMesh {
    std::string name;  ///< the node's name ("piece_0" in files from writeGlb); may be empty
    Mesh mesh;         ///< the node's triangle primitives, node transforms applied (scene space)
};

struct ReadNodesResult {
    bool ok = false;
    std::vector<NodeMesh> nodes;  ///< one per node instance that has triangles, in scene order
    std::string error;
    std::vector<std::string> warnings;
    std::optional<MaterialDesc> surfaceMaterial;   ///< as in ReadResult
    std::optional<MaterialDesc> interiorMaterial;  ///< as in ReadResult
};

/// readGltfFile without merging: one mesh per node, e.g. one per piece of a
/// writeGlb file, so that each piece can be checked (closed, volume) alone.
/// Same reading rules and errors as readGltfFile.
[[nodiscard]] ReadNodesResult readGltfNodes(const std::string& path);
/// Same from memory.
[[nodiscard]] ReadNodesResult readGltfNodesMemory(const std::vector<unsigned char>& bytes, const std::string& name,
                                                  const std::string& baseDir = "");

struct ExportNode {
    std::string name;             ///< node (and mesh) name, e.g. "piece_0"
    Mesh mesh;                    ///< in the node's local frame
    glm::dvec3 translation{0.0};  ///< node translation (pieces recentred on their centroid)
};

/// `node` with its mesh moved around its volume centroid and the node's
/// translation carrying it back there, as the engine spawns pieces (the scene
/// is unchanged).
[[nodiscard]] ExportNode recentered(ExportNode node);

struct WriteOptions {
    MaterialDesc surface{"surface", {0.8f, 0.8f, 0.8f, 1.0f}, 0.0f, 0.8f, {}};  ///< slot Surface
    MaterialDesc interior{"interior", {0.85f, 0.3f, 0.25f, 1.0f}, 0.0f, 0.9f, {}};  ///< slot Interior
    /// A mesh without normals gets area-weighted vertex normals (per vertex
    /// record, per primitive), so that every primitive has NORMAL.
    bool computeMissingNormals = true;
    bool draco = false;   ///< KHR_draco_mesh_compression (in extensionsRequired); false writes plain accessors
    // Draco settings (used when draco is true). Every primitive of one node
    // shares one position grid, the node's bounding cube, so pieces stay
    // watertight after decoding.
    int positionBits = 14;     ///< POSITION quantization, bits per axis over the node's largest extent (1..30)
    int normalBits = 10;       ///< NORMAL quantization, bits (octahedral, 1..30)
    int uvBits = 12;           ///< TEXCOORD_0 quantization, bits per axis over the UV range (1..30)
    int compressionLevel = 7;  ///< 0 (fastest encode) .. 10 (smallest file); Draco speed = 10 - level
};

struct WriteResult {
    bool ok = false;
    std::size_t bytes = 0;   ///< size of the written file
    std::string error;
    /// Draco only: triangles left out because two of their corners fell on
    /// one quantization grid point (dropping them keeps the piece closed).
    /// 0 when the pieces were cut with quantizationSnapTolerance.
    std::size_t collapsedTriangles = 0;
};

/// Writes one .glb: one node per ExportNode, each with a mesh of up to two
/// primitives ("surface", "interior") split by MaterialSlot. POSITION (float),
/// NORMAL, TEXCOORD_0, TANGENT, COLOR_0 when present; uint32 indices. With
/// options.draco each primitive is one KHR_draco_mesh_compression stream
/// (TANGENT and COLOR_0 lossless); its accessors carry the decoded counts and
/// the dequantized POSITION bounds.
[[nodiscard]] WriteResult writeGlb(const std::string& path, const std::vector<ExportNode>& nodes,
                                   const WriteOptions& options = {});

struct EncodeResult {
    bool ok = false;
    std::vector<unsigned char> bytes;  ///< the .glb file's content
    std::string error;
    std::size_t collapsedTriangles = 0;  ///< as in WriteResult
};

/// writeGlb without the file: the .glb bytes in memory (same content, byte for byte).
[[nodiscard]] EncodeResult encodeGlb(const std::vector<ExportNode>& nodes, const WriteOptions& options = {});

/// The CutOptions::snapTolerance (relative to the bounding-box diagonal, as
/// CutOptions takes it) for cutting a mesh with bounding box `meshBox` whose
/// pieces will be exported with Draco at `positionBits`: a new cut vertex
/// closer than one quantization cell's diagonal to a mesh vertex snaps onto
/// it, so no cut triangle collapses when quantized. (Each piece's grid spans
/// at most the mesh's largest extent, and two points farther apart than a
/// cell's diagonal never round to one grid point.) Never below the cutter's
/// default kSnapRelative; that default for an empty box or bits outside 1..30.
[[nodiscard]] double quantizationSnapTolerance(const BoundingBox& meshBox, int positionBits);

/// Encodes 8-bit pixels (rows top to bottom, `channels` 1..4 interleaved) as
/// PNG, e.g. for MaterialDesc::textureImage. Deterministic; empty on bad input.
[[nodiscard]] std::vector<unsigned char> encodePng(int width, int height, int channels,
                                                   const std::vector<unsigned char>& pixels);

}  // namespace freecut::gltf
