#pragma once
// Mesh files: OBJ, PLY, OFF and STL are parsed here; .gltf/.glb go through
// freecut_gltf. Every reader returns a LoadResult and never throws: bad input
// is reported, never half-loaded. Error messages have the form
//   "<name>: line <n>: <reason>"    (text formats)
//   "<name>: byte <offset>: <reason>"  (binary formats)
//   "<name>: <reason>"              (whole-file problems: empty, no triangles)
//
// What the readers produce (see mesh.h for the model):
// - polygons are fan-triangulated (0, i, i+1), keeping their winding;
// - texture coordinates are flipped from the files' v-up convention to the
//   Mesh's glTF convention (v down): v_mesh = 1 - v_file;
// - vertex colours are converted from sRGB (how files store them) to linear;
// - an attribute is kept only when every vertex has it (OBJ: every face corner);
// - unreferenced vertices are kept as stored (the validators report them);
// - a successful result always has at least one triangle and passes
//   freecut::checkMeshData.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "freecut/cut/mesh.h"
#include "freecut/gltf/gltf.h"

namespace freecut::io {

struct LoadResult {
    bool ok = false;
    Mesh mesh;          ///< empty unless ok
    std::string error;  ///< when !ok: names the file, the place (line or byte) when known, and the reason
    /// glTF input only: its materials of the Surface and Interior slots (see
    /// gltf::ReadResult), so that pieces are exported with the input's look.
    std::optional<gltf::MaterialDesc> surfaceMaterial;
    std::optional<gltf::MaterialDesc> interiorMaterial;
};

/// Reads a mesh file, choosing the format by extension (case-insensitive):
/// .obj .ply .off .stl .gltf .glb. The path is used as the name in messages.
/// Unknown extension, unreadable or empty file: !ok with the reason.
[[nodiscard]] LoadResult readMeshFile(const std::string& path);

/// Wavefront OBJ from memory. Reads v (x y z, optionally followed by r g b),
/// vt, vn and f with the corner forms v, v/vt, v//vn, v/vt/vn and negative
/// (relative) indices. o/g/s/usemtl/mtllib/l/p, comments and unknown
/// statements are ignored. Without vt/vn there is one Mesh vertex per `v`;
/// with them, corners that pair a `v` with different vt/vn become separate
/// Mesh vertices at the same position. `name` is only used in messages.
/// Empty text or no faces: !ok ("no triangles").
[[nodiscard]] LoadResult readObj(std::string_view text, const std::string& name);

/// PLY (ascii, binary_little_endian, binary_big_endian) from memory. Element
/// "vertex" needs x, y, z; nx/ny/nz, u/v (or s/t, texture_u/texture_v) and
/// red/green/blue/alpha are read when present, other properties and elements
/// are skipped. Element "face" needs a list property vertex_indices (or
/// vertex_index) of any integer type. Empty input or no faces: !ok.
[[nodiscard]] LoadResult readPly(std::span<const unsigned char> bytes, const std::string& name);

/// OFF from memory, with the NOFF, COFF, STOFF prefixes (and combinations in
/// the order ST, C, N). Counts may share the "OFF" line. '#' starts a comment.
/// Each vertex and each face is one line; tokens after a face's indices (a
/// face colour) are ignored. Binary OFF and 4OFF/nOFF are rejected.
/// Empty text or no faces: !ok.
[[nodiscard]] LoadResult readOff(std::string_view text, const std::string& name);

/// STL from memory, binary or ASCII. Binary is recognised by its size
/// (84 + 50 * count bytes); ASCII by a leading "solid" and text-only content.
/// Facet corners are welded by bit-identical position (+0 and -0 are one
/// point), so a closed STL loads as a closed indexed mesh. Facet normals and
/// attribute bytes are dropped. Empty input or no facets: !ok.
[[nodiscard]] LoadResult readStl(std::span<const unsigned char> bytes, const std::string& name);

/// Writes `mesh` as OBJ: v (shortest round-trip decimal), vt (flipped back to
/// v up) and vn when present, faces with 1-based indices. Materials and colours
/// are not written. Precondition: checkMeshData(mesh) == None (otherwise
/// false). Returns false and fills *error (when not null) if the file cannot
/// be written. An empty mesh writes a file with no faces.
bool writeObj(const std::string& path, const Mesh& mesh, std::string* error);

/// Writes `mesh` as binary STL (float positions, facet normals from the
/// triangle's corners, zero for degenerate triangles). Same preconditions and
/// error reporting as writeObj. An empty mesh writes a valid 0-facet file.
bool writeStl(const std::string& path, const Mesh& mesh, std::string* error);

}  // namespace freecut::io
