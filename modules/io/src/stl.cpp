// STL reading (binary and ASCII) and binary writing.
//
// STL stores every facet with its own three corners. The readers collect
// this triangle soup, then weld corners with bit-identical positions
// (freecut::weldByPosition) into an indexed mesh.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "freecut/io/mesh_io.h"
#include "io_support.h"

namespace freecut::io {
namespace {

using detail::LineContext;
using detail::Tokens;

constexpr std::size_t kBinaryHeaderBytes = 80;
constexpr std::size_t kBinaryPreambleBytes = kBinaryHeaderBytes + 4;  ///< header + uint32 facet count
constexpr std::size_t kBinaryFacetBytes = 50;                        ///< normal, 3 corners (float32 xyz), uint16
constexpr std::size_t kBinaryCornerOffset = 12;                      ///< corners follow the facet normal
/// How much of the file start is checked for non-text bytes when telling ASCII from binary.
constexpr std::size_t kTextSniffBytes = 1024;
/// Shortest ASCII facet ("facet normal 0 0 0 outer loop vertex 0 0 0 ... endloop endfacet") for reserving.
constexpr std::size_t kMinAsciiFacetBytes = 80;

/// Welds a triangle soup (3 corners per triangle) into an indexed mesh.
Mesh weldSoup(const std::vector<glm::dvec3>& corners) {
    const Welding welding = weldByPosition(corners);
    Mesh mesh;
    mesh.positions.resize(welding.weldedCount);
    for (std::size_t corner = 0; corner < corners.size(); ++corner) {
        mesh.positions[welding.canonical[corner]] = corners[corner];  // bit-identical, so any representative will do
    }
    mesh.indices = welding.canonical;
    return mesh;
}

std::uint32_t loadLittleEndianU32(const unsigned char* data) {
    return std::uint32_t{data[0]} | std::uint32_t{data[1]} << 8 | std::uint32_t{data[2]} << 16 |
           std::uint32_t{data[3]} << 24;
}

float loadLittleEndianFloat(const unsigned char* data) {
    return std::bit_cast<float>(loadLittleEndianU32(data));
}

bool isBinarySize(std::span<const unsigned char> bytes) {
    if (bytes.size() < kBinaryPreambleBytes) {
        return false;
    }
    const std::uint64_t facets = loadLittleEndianU32(bytes.data() + kBinaryHeaderBytes);
    return kBinaryPreambleBytes + facets * kBinaryFacetBytes == bytes.size();
}

/// "solid" first, and only text in the first kilobyte: binary headers may
/// start with "solid" too, but their facet count and floats bring control bytes.
bool looksLikeAscii(std::span<const unsigned char> bytes) {
    const std::string_view text = detail::asText(bytes);
    const std::size_t start = text.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos || text.substr(start, 5) != "solid") {
        return false;
    }
    const std::size_t sniffed = std::min(bytes.size(), kTextSniffBytes);
    return std::none_of(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(sniffed), [](unsigned char c) {
        constexpr unsigned char kFirstPrintable = 0x20;
        return c < kFirstPrintable && c != '\t' && c != '\n' && c != '\r';
    });
}

Mesh parseBinary(std::span<const unsigned char> bytes, const std::string& name) {
    if (bytes.size() < kBinaryPreambleBytes) {
        detail::failByte(name, bytes.size(),
                         "truncated: " + std::to_string(bytes.size()) +
                             " bytes is shorter than a binary STL header (84 bytes) and not ASCII STL");
    }
    const std::uint64_t facets = loadLittleEndianU32(bytes.data() + kBinaryHeaderBytes);
    const std::uint64_t expected = kBinaryPreambleBytes + facets * kBinaryFacetBytes;
    if (expected != bytes.size()) {
        const std::size_t offset = std::min<std::uint64_t>(expected, bytes.size());
        detail::failByte(name, offset,
                         (expected > bytes.size() ? "truncated: header declares " : "wrong size: header declares ") +
                             std::to_string(facets) + " facets (" + std::to_string(expected) +
                             " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
    }
    std::vector<glm::dvec3> corners;
    corners.reserve(static_cast<std::size_t>(facets) * 3);
    for (std::size_t facet = 0; facet < facets; ++facet) {
        const std::size_t facetOffset = kBinaryPreambleBytes + facet * kBinaryFacetBytes;
        for (std::size_t corner = 0; corner < 3; ++corner) {
            const unsigned char* xyz = bytes.data() + facetOffset + kBinaryCornerOffset + corner * 12;
            const glm::dvec3 position(loadLittleEndianFloat(xyz), loadLittleEndianFloat(xyz + 4),
                                      loadLittleEndianFloat(xyz + 8));
            if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z)) {
                detail::failByte(name, facetOffset,
                                 "non-finite coordinate (NaN or infinity) in facet " + std::to_string(facet));
            }
            corners.push_back(position);
        }
    }
    return weldSoup(corners);
}

/// The ASCII grammar as a small state machine over lines:
/// solid / facet normal / outer loop / vertex* / endloop / endfacet / endsolid.
class AsciiStlParser {
public:
    AsciiStlParser(std::string_view text, const std::string& name) : text_(text), at_{name} {}

    Mesh parse() {
        corners_.reserve(detail::plausibleReserve(std::numeric_limits<std::uint64_t>::max(), text_.size(),
                                                  kMinAsciiFacetBytes) * 3);
        detail::LineReader lines(text_);
        std::string_view line;
        while (lines.next(line)) {
            at_.line = lines.lineNumber();
            Tokens tokens(line);
            std::string_view keyword;
            if (tokens.next(keyword)) {
                statement(keyword, tokens);
            }
        }
        if (state_ != State::OutsideSolid && state_ != State::InSolid) {
            at_.fail("truncated: file ends inside a facet");
        }
        return weldSoup(corners_);
    }

private:
    enum class State : std::uint8_t { OutsideSolid, InSolid, InFacet, InLoop, LoopDone };

    void expect(State wanted, std::string_view keyword) const {
        if (state_ != wanted) {
            at_.fail("unexpected " + detail::quoted(keyword));
        }
    }

    void statement(std::string_view keyword, Tokens& tokens) {
        if (keyword == "solid") {
            expect(State::OutsideSolid, keyword);
            state_ = State::InSolid;  // the rest of the line is the solid's name
        } else if (keyword == "facet") {
            expect(State::InSolid, keyword);
            state_ = State::InFacet;  // the facet normal is recomputed from the corners when needed
        } else if (keyword == "outer") {
            expect(State::InFacet, keyword);
            state_ = State::InLoop;
            polygon_.clear();
        } else if (keyword == "vertex") {
            expect(State::InLoop, keyword);
            glm::dvec3 position;
            position.x = at_.nextCoordinate(tokens, "vertex x");
            position.y = at_.nextCoordinate(tokens, "vertex y");
            position.z = at_.nextCoordinate(tokens, "vertex z");
            polygon_.push_back(position);
        } else if (keyword == "endloop") {
            expect(State::InLoop, keyword);
            endLoop();
            state_ = State::LoopDone;
        } else if (keyword == "endfacet") {
            expect(State::LoopDone, keyword);
            state_ = State::InSolid;
        } else if (keyword == "endsolid") {
            expect(State::InSolid, keyword);
            state_ = State::OutsideSolid;
        } else {
            at_.fail("unexpected " + detail::quoted(keyword));
        }
    }

    /// A loop is a triangle; more corners are accepted and fan-triangulated.
    void endLoop() {
        constexpr std::size_t kMinPolygonCorners = 3;
        if (polygon_.size() < kMinPolygonCorners) {
            at_.fail("facet with " + std::to_string(polygon_.size()) + " vertices (at least 3 needed)");
        }
        for (std::size_t corner = 1; corner + 1 < polygon_.size(); ++corner) {
            corners_.push_back(polygon_[0]);
            corners_.push_back(polygon_[corner]);
            corners_.push_back(polygon_[corner + 1]);
        }
    }

    std::string_view text_;
    LineContext at_;
    State state_ = State::OutsideSolid;
    std::vector<glm::dvec3> polygon_;
    std::vector<glm::dvec3> corners_;
};

Mesh parseStl(std::span<const unsigned char> bytes, const std::string& name) {
    if (bytes.empty()) {
        detail::failFile(name, "empty file");
    }
    if (!isBinarySize(bytes) && looksLikeAscii(bytes)) {
        return AsciiStlParser(detail::asText(bytes), name).parse();
    }
    return parseBinary(bytes, name);
}

void appendLittleEndianU32(std::string& out, std::uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8) {
        out += static_cast<char>((value >> shift) & 0xFFu);
    }
}

void appendFloat(std::string& out, float value) { appendLittleEndianU32(out, std::bit_cast<std::uint32_t>(value)); }

void appendVector(std::string& out, const glm::vec3& v) {
    appendFloat(out, v.x);
    appendFloat(out, v.y);
    appendFloat(out, v.z);
}

std::string formatBinaryStl(const Mesh& mesh) {
    std::string out(kBinaryHeaderBytes, ' ');
    constexpr std::string_view kHeaderText = "binary STL written by freecut";
    out.replace(0, kHeaderText.size(), kHeaderText);
    appendLittleEndianU32(out, static_cast<std::uint32_t>(mesh.triangleCount()));
    out.reserve(kBinaryPreambleBytes + mesh.triangleCount() * kBinaryFacetBytes);
    for (std::size_t triangle = 0; triangle < mesh.triangleCount(); ++triangle) {
        std::array<glm::vec3, 3> corners;
        for (std::size_t i = 0; i < 3; ++i) {
            corners[i] = glm::vec3(mesh.positions[mesh.indices[3 * triangle + i]]);
        }
        const glm::vec3 cross = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
        const float length = glm::length(cross);
        appendVector(out, length > 0.0f ? cross / length : glm::vec3(0.0f));
        for (const glm::vec3& corner : corners) {
            appendVector(out, corner);
        }
        out += std::string(2, '\0');  // attribute byte count: unused
    }
    return out;
}

}  // namespace

LoadResult readStl(std::span<const unsigned char> bytes, const std::string& name) {
    return detail::guardedLoad(name, [&] { return parseStl(bytes, name); });
}

bool writeStl(const std::string& path, const Mesh& mesh, std::string* error) {
    return detail::writeFormattedMesh(path, mesh, error, [&](const Mesh& checked) {
        if (checked.triangleCount() > std::numeric_limits<std::uint32_t>::max()) {
            detail::failFile(path, "not written: too many triangles for binary STL");
        }
        return formatBinaryStl(checked);
    });
}

}  // namespace freecut::io
