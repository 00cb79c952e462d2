// OFF (Object File Format) reading, with the ST/C/N header prefixes.
// Records are line based: the header keyword, the counts line (which may be
// the keyword's line), one line per vertex and one per face.

#include <cstdint>
#include <string>
#include <vector>

#include "freecut/io/mesh_io.h"
#include "io_support.h"

namespace freecut::io {
namespace {

using detail::LineContext;
using detail::Tokens;

/// Integer colour components in COFF are 0..255; real ones are 0..1.
constexpr double kIntegerColorScale = 255.0;
/// Shortest possible vertex or face line ("0 0 0\n") for plausibility checks of the header counts.
constexpr std::size_t kMinRecordBytes = 6;

/// Per-vertex fields announced by the header keyword, in file order after x y z.
struct OffLayout {
    bool texcoords = false;  // "ST"
    bool colors = false;     // "C"
    bool normals = false;    // "N"
};

OffLayout parseKeyword(std::string_view keyword, const LineContext& at) {
    OffLayout layout;
    std::string_view rest = keyword;
    const auto takePrefix = [&](std::string_view prefix) {
        if (rest.substr(0, prefix.size()) == prefix) {
            rest.remove_prefix(prefix.size());
            return true;
        }
        return false;
    };
    layout.texcoords = takePrefix("ST");
    layout.colors = takePrefix("C");
    layout.normals = takePrefix("N");
    if (rest.starts_with('4') || rest.starts_with('n')) {
        at.fail("OFF variant " + detail::quoted(keyword) + " (not 3D) is not supported");
    }
    if (rest != "OFF") {
        at.fail("not an OFF file: header " + detail::quoted(keyword) + " (expected OFF, COFF, NOFF, STOFF ...)");
    }
    return layout;
}

/// Reads the next line with content (comments and blank lines skipped); false at the end.
bool nextContentLine(detail::LineReader& lines, LineContext& at, Tokens& tokens) {
    std::string_view line;
    while (lines.next(line)) {
        at.line = lines.lineNumber();
        tokens = Tokens(detail::stripComment(line));
        if (!tokens.atEnd()) {
            return true;
        }
    }
    return false;
}

struct OffCounts {
    std::int64_t vertices = 0;
    std::int64_t faces = 0;
};

OffCounts parseCounts(Tokens& tokens, const LineContext& at) {
    OffCounts counts;
    counts.vertices = at.nextInteger(tokens, "vertex count");
    counts.faces = at.nextInteger(tokens, "face count");
    // The edge count that usually follows is informative only.
    if (counts.vertices < 0 || counts.faces < 0) {
        at.fail("negative vertex or face count");
    }
    return counts;
}

double colorComponent(std::string_view token, const LineContext& at) {
    const double value = at.coordinate(token, "colour component");
    return detail::looksLikeInteger(token) ? value / kIntegerColorScale : value;
}

void parseVertex(Tokens& tokens, const LineContext& at, const OffLayout& layout, Mesh& mesh) {
    glm::dvec3 position;
    position.x = at.nextCoordinate(tokens, "vertex x");
    position.y = at.nextCoordinate(tokens, "vertex y");
    position.z = at.nextCoordinate(tokens, "vertex z");
    mesh.positions.push_back(position);
    if (layout.normals) {
        const double x = at.nextCoordinate(tokens, "normal x");
        const double y = at.nextCoordinate(tokens, "normal y");
        const double z = at.nextCoordinate(tokens, "normal z");
        mesh.normals.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    }
    if (layout.colors) {
        // RGB or RGBA: whatever is left once the texture coordinates are set aside.
        constexpr std::size_t kRgbaComponents = 4;
        constexpr std::size_t kTexcoordValues = 2;
        const std::size_t available = tokens.countRemaining() - (layout.texcoords ? kTexcoordValues : 0);
        std::string_view r, g, b, a;
        if (!tokens.next(r) || !tokens.next(g) || !tokens.next(b)) {
            at.fail("missing vertex colour (COFF needs r g b [a])");
        }
        const double alpha = available >= kRgbaComponents && tokens.next(a) ? colorComponent(a, at) : 1.0;
        mesh.colors.push_back(detail::linearColorFromFile(colorComponent(r, at), colorComponent(g, at),
                                                          colorComponent(b, at), alpha));
    }
    if (layout.texcoords) {
        const double u = at.nextCoordinate(tokens, "texture u");
        const double v = at.nextCoordinate(tokens, "texture v");
        mesh.uvs.push_back(detail::meshUvFromFile(u, v));
    }
}

void parseFace(Tokens& tokens, const LineContext& at, std::size_t vertexCount, std::vector<std::uint32_t>& polygon,
               Mesh& mesh) {
    constexpr std::int64_t kMinPolygonCorners = 3;
    const std::int64_t cornerCount = at.nextInteger(tokens, "face corner count");
    if (cornerCount < kMinPolygonCorners) {
        at.fail("face with " + std::to_string(cornerCount) + " corners (at least 3 needed)");
    }
    polygon.clear();
    for (std::int64_t corner = 0; corner < cornerCount; ++corner) {
        std::string_view token;
        if (!tokens.next(token)) {
            at.fail("face lists " + std::to_string(cornerCount) + " corners but only " + std::to_string(corner) +
                    " indices follow");
        }
        const std::int64_t index = at.integer(token, "vertex index");
        if (index < 0 || static_cast<std::uint64_t>(index) >= vertexCount) {
            at.fail("vertex index " + std::to_string(index) + " out of range (" + std::to_string(vertexCount) +
                    " vertices)");
        }
        polygon.push_back(static_cast<std::uint32_t>(index));
    }
    detail::appendFan(mesh.indices, polygon);  // trailing tokens are a face colour: ignored
}

Mesh parseOff(std::string_view text, const std::string& name) {
    if (text.empty()) {
        detail::failFile(name, "empty file");
    }
    detail::LineReader lines(text);
    LineContext at{name};
    Tokens tokens{std::string_view{}};
    if (!nextContentLine(lines, at, tokens)) {
        detail::failFile(name, "no content (only comments or blank lines)");
    }
    std::string_view keyword;
    (void)tokens.next(keyword);
    const OffLayout layout = parseKeyword(keyword, at);
    Tokens peek = tokens;
    if (std::string_view next; peek.next(next) && next == "BINARY") {
        at.fail("binary OFF is not supported");
    }
    if (tokens.atEnd() && !nextContentLine(lines, at, tokens)) {
        detail::failFile(name, "truncated: missing the vertex/face counts line after the header");
    }
    const OffCounts counts = parseCounts(tokens, at);
    const std::size_t bytesLeft = text.size() - lines.offset();

    Mesh mesh;
    mesh.positions.reserve(detail::plausibleReserve(static_cast<std::uint64_t>(counts.vertices), bytesLeft,
                                                    kMinRecordBytes));
    for (std::int64_t vertex = 0; vertex < counts.vertices; ++vertex) {
        if (!nextContentLine(lines, at, tokens)) {
            detail::failLine(name, lines.lineNumber(),
                             "truncated: header declares " + std::to_string(counts.vertices) + " vertices, file has " +
                                 std::to_string(vertex));
        }
        parseVertex(tokens, at, layout, mesh);
    }
    std::vector<std::uint32_t> polygon;
    mesh.indices.reserve(3 * detail::plausibleReserve(static_cast<std::uint64_t>(counts.faces), bytesLeft,
                                                      kMinRecordBytes));
    for (std::int64_t face = 0; face < counts.faces; ++face) {
        if (!nextContentLine(lines, at, tokens)) {
            detail::failLine(name, lines.lineNumber(),
                             "truncated: header declares " + std::to_string(counts.faces) + " faces, file has " +
                                 std::to_string(face));
        }
        parseFace(tokens, at, mesh.positions.size(), polygon, mesh);
    }
    return mesh;
}

}  // namespace

LoadResult readOff(std::string_view text, const std::string& name) {
    return detail::guardedLoad(name, [&] { return parseOff(text, name); });
}

}  // namespace freecut::io
