// Wavefront OBJ reading and writing.
//
// Reading happens in two passes: the first collects positions, texture
// coordinates, normals and face corners as written; the second decides which
// attributes every corner has and builds Mesh vertices, so that a file
// without vt/vn keeps exactly one vertex per `v`.

#include <array>
#include <charconv>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "freecut/io/mesh_io.h"
#include "io_support.h"

namespace freecut::io {
namespace {

using detail::LineContext;
using detail::Tokens;

constexpr std::int64_t kMissing = -1;  ///< corner without vt or vn

/// Number of values after `v` that mean "x y z r g b" (a common colour extension).
constexpr std::size_t kPositionWithColorValues = 6;

struct ObjCorner {
    std::int64_t position = kMissing;  ///< 0-based, resolved from relative indices
    std::int64_t texcoord = kMissing;
    std::int64_t normal = kMissing;
};

struct ObjPolygon {
    std::size_t firstCorner = 0;
    std::size_t cornerCount = 0;
    std::size_t line = 0;
};

struct ObjData {
    std::vector<glm::dvec3> positions;
    std::vector<glm::vec4> colors;  ///< per position, only while every `v` has one
    bool everyPositionHasColor = true;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec3> normals;
    std::vector<ObjCorner> corners;
    std::vector<ObjPolygon> polygons;
};

void parsePosition(Tokens& tokens, const LineContext& at, ObjData& data) {
    glm::dvec3 position;
    position.x = at.nextCoordinate(tokens, "vertex x");
    position.y = at.nextCoordinate(tokens, "vertex y");
    position.z = at.nextCoordinate(tokens, "vertex z");
    data.positions.push_back(position);
    if (tokens.countRemaining() + 3 == kPositionWithColorValues) {
        const double r = at.nextCoordinate(tokens, "vertex red");
        const double g = at.nextCoordinate(tokens, "vertex green");
        const double b = at.nextCoordinate(tokens, "vertex blue");
        if (data.everyPositionHasColor) {
            data.colors.push_back(detail::linearColorFromFile(r, g, b, 1.0));
        }
    } else {
        data.everyPositionHasColor = false;
        data.colors.clear();
    }
}

void parseTexcoord(Tokens& tokens, const LineContext& at, ObjData& data) {
    const double u = at.nextCoordinate(tokens, "texture u");
    std::string_view token;
    const double v = tokens.next(token) ? at.coordinate(token, "texture v") : 0.0;  // v is optional in OBJ
    data.texcoords.push_back(detail::meshUvFromFile(u, v));
}

void parseNormal(Tokens& tokens, const LineContext& at, ObjData& data) {
    const double x = at.nextCoordinate(tokens, "normal x");
    const double y = at.nextCoordinate(tokens, "normal y");
    const double z = at.nextCoordinate(tokens, "normal z");
    data.normals.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

/// Resolves one index field of a corner: 1-based, or negative = relative to
/// the `count` elements defined so far. An empty field means "absent".
std::int64_t resolveIndex(std::string_view field, std::size_t count, std::string_view kind, const LineContext& at) {
    if (field.empty()) {
        return kMissing;
    }
    const std::int64_t index = at.integer(field, std::string(kind) + " index");
    if (index == 0) {
        at.fail(std::string(kind) + " index 0 is invalid (OBJ indices start at 1)");
    }
    if (index > 0) {
        return index - 1;  // checked against the final count once the file is read (forward references)
    }
    const std::int64_t resolved = static_cast<std::int64_t>(count) + index;
    if (resolved < 0) {
        at.fail("relative " + std::string(kind) + " index " + std::to_string(index) + " out of range (" +
                std::to_string(count) + " defined so far)");
    }
    return resolved;
}

ObjCorner parseCorner(std::string_view token, const LineContext& at, const ObjData& data) {
    std::array<std::string_view, 3> fields{};
    std::size_t fieldCount = 0;
    std::string_view rest = token;
    for (;;) {
        const std::size_t slash = rest.find('/');
        if (fieldCount == fields.size()) {
            at.fail("face corner " + detail::quoted(token) + " has more than 3 fields");
        }
        fields[fieldCount++] = rest.substr(0, slash);
        if (slash == std::string_view::npos) {
            break;
        }
        rest.remove_prefix(slash + 1);
    }
    if (fields[0].empty()) {
        at.fail("face corner " + detail::quoted(token) + " has no vertex index");
    }
    ObjCorner corner;
    corner.position = resolveIndex(fields[0], data.positions.size(), "vertex", at);
    corner.texcoord = resolveIndex(fields[1], data.texcoords.size(), "texture", at);
    corner.normal = resolveIndex(fields[2], data.normals.size(), "normal", at);
    return corner;
}

void parseFace(Tokens& tokens, const LineContext& at, ObjData& data) {
    ObjPolygon polygon{data.corners.size(), 0, at.line};
    std::string_view token;
    while (tokens.next(token)) {
        data.corners.push_back(parseCorner(token, at, data));
        ++polygon.cornerCount;
    }
    constexpr std::size_t kMinPolygonCorners = 3;
    if (polygon.cornerCount < kMinPolygonCorners) {
        at.fail("face with " + std::to_string(polygon.cornerCount) + " corners (at least 3 needed)");
    }
    data.polygons.push_back(polygon);
}

ObjData parseStatements(std::string_view text, const std::string& name) {
    ObjData data;
    detail::LineReader lines(text);
    LineContext at{name};
    std::string_view line;
    while (lines.next(line)) {
        at.line = lines.lineNumber();
        Tokens tokens(detail::stripComment(line));
        std::string_view keyword;
        if (!tokens.next(keyword)) {
            continue;
        }
        if (keyword == "v") {
            parsePosition(tokens, at, data);
        } else if (keyword == "vt") {
            parseTexcoord(tokens, at, data);
        } else if (keyword == "vn") {
            parseNormal(tokens, at, data);
        } else if (keyword == "f") {
            parseFace(tokens, at, data);
        }
        // Everything else (o, g, s, usemtl, mtllib, l, p, curves) does not make triangles.
    }
    return data;
}

void checkCornerRanges(const ObjData& data, const std::string& name) {
    for (const ObjPolygon& polygon : data.polygons) {
        const LineContext at{name, polygon.line};
        for (std::size_t i = 0; i < polygon.cornerCount; ++i) {
            const ObjCorner& corner = data.corners[polygon.firstCorner + i];
            const auto check = [&](std::int64_t index, std::size_t count, const char* kind) {
                if (index != kMissing && static_cast<std::uint64_t>(index) >= count) {
                    at.fail(std::string(kind) + " index " + std::to_string(index + 1) + " out of range (" +
                            std::to_string(count) + " defined)");
                }
            };
            check(corner.position, data.positions.size(), "vertex");
            check(corner.texcoord, data.texcoords.size(), "texture");
            check(corner.normal, data.normals.size(), "normal");
        }
    }
}

/// Which corner attributes become Mesh attributes: only those every corner has.
struct CornerAttributes {
    bool texcoords = true;
    bool normals = true;
};

CornerAttributes sharedAttributes(const ObjData& data) {
    CornerAttributes shared;
    for (const ObjCorner& corner : data.corners) {
        shared.texcoords = shared.texcoords && corner.texcoord != kMissing;
        shared.normals = shared.normals && corner.normal != kMissing;
    }
    return shared;
}

struct CornerKey {
    std::int64_t position, texcoord, normal;
    bool operator==(const CornerKey&) const = default;
};

struct CornerKeyHash {
    std::size_t operator()(const CornerKey& key) const {
        // Mix the three indices; a 64-bit odd multiplier spreads them across the word.
        constexpr std::uint64_t kMultiplier = 0x9E3779B97F4A7C15ull;
        std::uint64_t hash = static_cast<std::uint64_t>(key.position);
        hash = hash * kMultiplier ^ static_cast<std::uint64_t>(key.texcoord);
        hash = hash * kMultiplier ^ static_cast<std::uint64_t>(key.normal);
        return static_cast<std::size_t>(hash * kMultiplier);
    }
};

/// Builds Mesh vertices: vertex i is `v` i, attributed by the first corner that
/// uses it; corners pairing it with other attributes get extra vertices.
Mesh buildMesh(const ObjData& data, const std::string& name) {
    checkCornerRanges(data, name);
    const CornerAttributes use = sharedAttributes(data);
    Mesh mesh;
    mesh.positions = data.positions;
    if (data.everyPositionHasColor && !data.positions.empty()) {
        mesh.colors = data.colors;
    }
    if (use.texcoords) {
        mesh.uvs.assign(mesh.positions.size(), glm::vec2(0.0f));
    }
    if (use.normals) {
        mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
    }

    std::vector<CornerKey> claimedBy(mesh.positions.size(), CornerKey{kMissing, kMissing, kMissing});
    std::unordered_map<CornerKey, std::uint32_t, CornerKeyHash> extraVertices;
    const auto vertexFor = [&](const ObjCorner& corner) -> std::uint32_t {
        const CornerKey key{corner.position, use.texcoords ? corner.texcoord : kMissing,
                            use.normals ? corner.normal : kMissing};
        const auto position = static_cast<std::size_t>(corner.position);
        if (claimedBy[position].position == kMissing) {
            claimedBy[position] = key;
        } else if (!(claimedBy[position] == key)) {
            const auto [found, inserted] =
                extraVertices.try_emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
            if (!inserted) {
                return found->second;
            }
            mesh.positions.push_back(mesh.positions[position]);
            if (mesh.hasColors()) {
                mesh.colors.push_back(mesh.colors[position]);
            }
            if (use.texcoords) {
                mesh.uvs.emplace_back();
            }
            if (use.normals) {
                mesh.normals.emplace_back();
            }
            const std::uint32_t vertex = found->second;
            if (use.texcoords) {
                mesh.uvs[vertex] = data.texcoords[static_cast<std::size_t>(corner.texcoord)];
            }
            if (use.normals) {
                mesh.normals[vertex] = data.normals[static_cast<std::size_t>(corner.normal)];
            }
            return vertex;
        }
        if (use.texcoords) {
            mesh.uvs[position] = data.texcoords[static_cast<std::size_t>(corner.texcoord)];
        }
        if (use.normals) {
            mesh.normals[position] = data.normals[static_cast<std::size_t>(corner.normal)];
        }
        return static_cast<std::uint32_t>(position);
    };

    mesh.indices.reserve(data.corners.size() * 3);  // exact for triangles, a lower bound for polygons
    std::vector<std::uint32_t> polygon;
    for (const ObjPolygon& face : data.polygons) {
        polygon.clear();
        for (std::size_t i = 0; i < face.cornerCount; ++i) {
            polygon.push_back(vertexFor(data.corners[face.firstCorner + i]));
        }
        detail::appendFan(mesh.indices, polygon);
    }
    return mesh;
}

void appendNumber(std::string& out, double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), result.ptr);
}

void appendIndex(std::string& out, std::uint64_t value) {
    std::array<char, 24> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), result.ptr);
}

void appendCorner(std::string& out, std::uint32_t vertex, const Mesh& mesh) {
    const std::uint64_t oneBased = std::uint64_t{vertex} + 1;
    out += ' ';
    appendIndex(out, oneBased);
    if (mesh.hasUVs() || mesh.hasNormals()) {
        out += '/';
        if (mesh.hasUVs()) {
            appendIndex(out, oneBased);
        }
        if (mesh.hasNormals()) {
            out += '/';
            appendIndex(out, oneBased);
        }
    }
}

std::string formatObj(const Mesh& mesh) {
    std::string out = "# written by freecut\n";
    for (const glm::dvec3& p : mesh.positions) {
        out += "v ";
        appendNumber(out, p.x);
        out += ' ';
        appendNumber(out, p.y);
        out += ' ';
        appendNumber(out, p.z);
        out += '\n';
    }
    for (const glm::vec2& uv : mesh.uvs) {
        out += "vt ";
        appendNumber(out, uv.x);
        out += ' ';
        appendNumber(out, detail::flipTextureV(uv.y));  // in double: exact, so reading it back is too
        out += '\n';
    }
    for (const glm::vec3& n : mesh.normals) {
        out += "vn ";
        appendNumber(out, n.x);
        out += ' ';
        appendNumber(out, n.y);
        out += ' ';
        appendNumber(out, n.z);
        out += '\n';
    }
    for (std::size_t corner = 0; corner + 2 < mesh.indices.size(); corner += 3) {
        out += 'f';
        for (std::size_t i = 0; i < 3; ++i) {
            appendCorner(out, mesh.indices[corner + i], mesh);
        }
        out += '\n';
    }
    return out;
}

}  // namespace

LoadResult readObj(std::string_view text, const std::string& name) {
    return detail::guardedLoad(name, [&] {
        if (text.empty()) {
            detail::failFile(name, "empty file");
        }
        return buildMesh(parseStatements(text, name), name);
    });
}

bool writeObj(const std::string& path, const Mesh& mesh, std::string* error) {
    return detail::writeFormattedMesh(path, mesh, error, formatObj);
}

}  // namespace freecut::io
