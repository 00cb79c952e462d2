// PLY reading: ascii, binary_little_endian and binary_big_endian.
//
// The header is parsed into element/property descriptions; the body is then
// read through a "source" (ascii tokens or binary values) that both expose
// read(type), so that the vertex, face and skip logic exists once.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "freecut/io/mesh_io.h"
#include "io_support.h"

namespace freecut::io {
namespace {

using detail::LineContext;
using detail::Tokens;

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyTypeName {
    std::string_view name;
    PlyType type;
};

// The PLY 1.0 names and their sized aliases.
constexpr std::array<PlyTypeName, 16> kPlyTypeNames{{
    {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
    {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
    {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
    {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
    {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
    {"float64", PlyType::Float64},
}};

std::size_t typeSize(PlyType type) {
    switch (type) {
        case PlyType::Int8:
        case PlyType::UInt8: return 1;
        case PlyType::Int16:
        case PlyType::UInt16: return 2;
        case PlyType::Int32:
        case PlyType::UInt32:
        case PlyType::Float32: return 4;
        case PlyType::Float64: return 8;
    }
    return 0;
}

bool isIntegerType(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

/// Full scale of an integer type, used to normalise integer colour channels to 0..1.
double integerFullScale(PlyType type) {
    switch (type) {
        case PlyType::Int8: return std::numeric_limits<std::int8_t>::max();
        case PlyType::UInt8: return std::numeric_limits<std::uint8_t>::max();
        case PlyType::Int16: return std::numeric_limits<std::int16_t>::max();
        case PlyType::UInt16: return std::numeric_limits<std::uint16_t>::max();
        case PlyType::Int32: return std::numeric_limits<std::int32_t>::max();
        case PlyType::UInt32: return std::numeric_limits<std::uint32_t>::max();
        case PlyType::Float32:
        case PlyType::Float64: return 1.0;
    }
    return 1.0;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;  ///< scalar type, or item type of a list
    bool isList = false;
    PlyType countType = PlyType::UInt8;
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<PlyProperty> properties;

    /// Bytes of one record in a binary body, counting each list as empty.
    [[nodiscard]] std::size_t minBinaryRecordSize() const {
        std::size_t size = 0;
        for (const PlyProperty& property : properties) {
            size += typeSize(property.isList ? property.countType : property.type);
        }
        return size;
    }
    [[nodiscard]] bool hasLists() const {
        return std::any_of(properties.begin(), properties.end(), [](const PlyProperty& p) { return p.isList; });
    }
};

enum class PlyFormat : std::uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::vector<PlyElement> elements;
    std::size_t bodyOffset = 0;
    std::size_t bodyFirstLine = 0;  ///< for ascii bodies
};

// ---------------------------------------------------------------------------
// Header

PlyType parseType(std::string_view token, const LineContext& at) {
    for (const PlyTypeName& entry : kPlyTypeNames) {
        if (entry.name == token) {
            return entry.type;
        }
    }
    at.fail("unknown property type " + detail::quoted(token));
}

PlyFormat parseFormat(Tokens& tokens, const LineContext& at) {
    std::string_view format;
    if (!tokens.next(format)) {
        at.fail("format line without a format");
    }
    if (format == "ascii") {
        return PlyFormat::Ascii;
    }
    if (format == "binary_little_endian") {
        return PlyFormat::BinaryLittleEndian;
    }
    if (format == "binary_big_endian") {
        return PlyFormat::BinaryBigEndian;
    }
    at.fail("unknown format " + detail::quoted(format));
}

PlyElement parseElement(Tokens& tokens, const LineContext& at) {
    PlyElement element;
    std::string_view name;
    if (!tokens.next(name)) {
        at.fail("element line without a name");
    }
    element.name = std::string(name);
    const std::int64_t count = at.nextInteger(tokens, "element count");
    if (count < 0) {
        at.fail("negative element count " + std::to_string(count));
    }
    element.count = static_cast<std::uint64_t>(count);
    return element;
}

PlyProperty parseProperty(Tokens& tokens, const LineContext& at) {
    PlyProperty property;
    std::string_view token;
    if (!tokens.next(token)) {
        at.fail("property line without a type");
    }
    if (token == "list") {
        property.isList = true;
        std::string_view countType, itemType;
        if (!tokens.next(countType) || !tokens.next(itemType)) {
            at.fail("list property needs a count type and an item type");
        }
        property.countType = parseType(countType, at);
        if (!isIntegerType(property.countType)) {
            at.fail("list count type " + detail::quoted(countType) + " is not an integer type");
        }
        property.type = parseType(itemType, at);
    } else {
        property.type = parseType(token, at);
    }
    if (!tokens.next(token)) {
        at.fail("property without a name");
    }
    property.name = std::string(token);
    return property;
}

PlyHeader parseHeader(std::string_view text, const std::string& name) {
    detail::LineReader lines(text);
    LineContext at{name};
    std::string_view line;
    const auto isMagicLine = [](std::string_view first) {
        Tokens tokens(first);
        std::string_view magic;
        return tokens.next(magic) && magic == "ply" && tokens.atEnd();
    };
    if (!lines.next(line) || !isMagicLine(line)) {
        detail::failLine(name, 1, "not a PLY file (first line must be 'ply')");
    }
    PlyHeader header;
    bool sawFormat = false;
    while (lines.next(line)) {
        at.line = lines.lineNumber();
        Tokens tokens(line);
        std::string_view keyword;
        if (!tokens.next(keyword) || keyword == "comment" || keyword == "obj_info") {
            continue;
        }
        if (keyword == "format") {
            header.format = parseFormat(tokens, at);
            sawFormat = true;
        } else if (keyword == "element") {
            header.elements.push_back(parseElement(tokens, at));
        } else if (keyword == "property") {
            if (header.elements.empty()) {
                at.fail("property before any element");
            }
            header.elements.back().properties.push_back(parseProperty(tokens, at));
        } else if (keyword == "end_header") {
            if (!sawFormat) {
                at.fail("header has no format line");
            }
            header.bodyOffset = lines.offset();
            header.bodyFirstLine = lines.lineNumber() + 1;
            return header;
        } else {
            at.fail("unknown header keyword " + detail::quoted(keyword));
        }
    }
    detail::failLine(name, lines.lineNumber(), "truncated header (no end_header)");
}

// ---------------------------------------------------------------------------
// Body sources. Both keep track of the record being read so that running out
// of data names it ("data ends in vertex 12 of 50002").

struct ReadProgress {
    std::string_view element;
    std::uint64_t index = 0;
    std::uint64_t count = 0;

    [[nodiscard]] std::string truncationReason() const {
        return "truncated: data ends at " + std::string(element) + " " + std::to_string(index) + " (0-based) of " +
               std::to_string(count) + " declared in the header";
    }
};

class AsciiSource {
public:
    AsciiSource(std::string_view body, std::size_t firstLine, const std::string& name)
        : tokens_(body, firstLine), name_(name) {}

    double read(PlyType type) {
        std::string_view token;
        if (!tokens_.next(token)) {
            fail(progress.truncationReason());
        }
        if (isIntegerType(type)) {
            std::int64_t value = 0;
            if (!detail::parseInteger(token, value)) {
                fail("malformed integer " + detail::quoted(token) + " in " + std::string(progress.element));
            }
            return static_cast<double>(value);
        }
        double value = 0.0;
        if (!detail::parseDouble(token, value)) {
            fail("malformed number " + detail::quoted(token) + " in " + std::string(progress.element));
        }
        return value;
    }

    /// Ascii records have no fixed size: skipping means reading.
    [[nodiscard]] bool canSkipBytes() const { return false; }
    void skipBytes(std::uint64_t /*bytes*/) {}
    [[nodiscard]] std::size_t bytesLeft() const { return 0; }

    [[noreturn]] void fail(std::string_view reason) const { detail::failLine(name_, tokens_.line(), reason); }
    [[noreturn]] void failTruncated() const { fail(progress.truncationReason()); }

    ReadProgress progress;

private:
    detail::TokenStream tokens_;
    const std::string& name_;
};

class BinarySource {
public:
    BinarySource(std::span<const unsigned char> bytes, std::size_t offset, bool bigEndian, const std::string& name)
        : bytes_(bytes), position_(offset), swap_(bigEndian != (std::endian::native == std::endian::big)),
          name_(name) {}

    double read(PlyType type) {
        const std::size_t size = typeSize(type);
        if (bytes_.size() - position_ < size) {
            failTruncated();
        }
        valueOffset_ = position_;
        const unsigned char* data = bytes_.data() + position_;
        position_ += size;
        switch (type) {
            case PlyType::Int8: return load<std::int8_t>(data);
            case PlyType::UInt8: return load<std::uint8_t>(data);
            case PlyType::Int16: return load<std::int16_t>(data);
            case PlyType::UInt16: return load<std::uint16_t>(data);
            case PlyType::Int32: return load<std::int32_t>(data);
            case PlyType::UInt32: return load<std::uint32_t>(data);
            case PlyType::Float32: return load<float>(data);
            case PlyType::Float64: return load<double>(data);
        }
        return 0.0;
    }

    [[nodiscard]] bool canSkipBytes() const { return true; }
    [[nodiscard]] std::size_t bytesLeft() const { return bytes_.size() - position_; }
    /// Precondition: bytes <= bytesLeft().
    void skipBytes(std::uint64_t bytes) { position_ += static_cast<std::size_t>(bytes); }

    /// Reports at the start of the value last read.
    [[noreturn]] void fail(std::string_view reason) const { detail::failByte(name_, valueOffset_, reason); }
    /// Reports at the end of the data, where the missing record would be.
    [[noreturn]] void failTruncated() const { detail::failByte(name_, bytes_.size(), progress.truncationReason()); }

    ReadProgress progress;

private:
    template <class T>
    [[nodiscard]] double load(const unsigned char* data) const {
        std::array<unsigned char, sizeof(T)> raw{};
        std::memcpy(raw.data(), data, sizeof(T));
        if (swap_) {
            std::reverse(raw.begin(), raw.end());
        }
        T value;
        std::memcpy(&value, raw.data(), sizeof(T));
        return static_cast<double>(value);
    }

    std::span<const unsigned char> bytes_;
    std::size_t position_;
    std::size_t valueOffset_ = 0;
    bool swap_;
    const std::string& name_;
};

// ---------------------------------------------------------------------------
// Elements

/// A non-negative integral value (a list length), or a failure naming `what`.
template <class Source>
std::uint64_t readCount(Source& source, PlyType type, std::string_view what) {
    const double value = source.read(type);
    constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53: larger doubles skip integers
    if (!(value >= 0.0) || value != std::floor(value) || value > kMaxExactInteger) {
        source.fail("invalid " + std::string(what) + " " + detail::numberText(value));
    }
    return static_cast<std::uint64_t>(value);
}

template <class Source>
void skipList(Source& source, const PlyProperty& property) {
    const std::uint64_t count = readCount(source, property.countType, "list length of " + property.name);
    for (std::uint64_t item = 0; item < count; ++item) {
        (void)source.read(property.type);
    }
}

template <class Source>
void skipElement(Source& source, const PlyElement& element) {
    source.progress = {element.name, 0, element.count};
    // Records without properties take no bytes or tokens: nothing to skip, and
    // looping over a declared count of 10^15 of them would hang (found by fuzz_ply).
    if (element.properties.empty()) return;
    if (source.canSkipBytes() && !element.hasLists()) {
        const std::size_t recordSize = element.minBinaryRecordSize();
        if (recordSize != 0 && element.count > source.bytesLeft() / recordSize) {
            source.progress.index = source.bytesLeft() / recordSize;
            source.failTruncated();
        }
        source.skipBytes(element.count * recordSize);
        return;
    }
    for (std::uint64_t record = 0; record < element.count; ++record) {
        source.progress.index = record;
        for (const PlyProperty& property : element.properties) {
            if (property.isList) {
                skipList(source, property);
            } else {
                (void)source.read(property.type);
            }
        }
    }
}

enum class VertexRole : std::uint8_t { Ignored, X, Y, Z, NX, NY, NZ, U, V, Red, Green, Blue, Alpha, Count };

VertexRole roleOf(std::string_view name) {
    struct RoleName {
        std::string_view name;
        VertexRole role;
    };
    static constexpr std::array<RoleName, 21> kRoleNames{{
        {"x", VertexRole::X},
        {"y", VertexRole::Y},
        {"z", VertexRole::Z},
        {"nx", VertexRole::NX},
        {"ny", VertexRole::NY},
        {"nz", VertexRole::NZ},
        {"u", VertexRole::U},
        {"v", VertexRole::V},
        {"s", VertexRole::U},
        {"t", VertexRole::V},
        {"texture_u", VertexRole::U},
        {"texture_v", VertexRole::V},
        {"texture_s", VertexRole::U},
        {"texture_t", VertexRole::V},
        {"red", VertexRole::Red},
        {"green", VertexRole::Green},
        {"blue", VertexRole::Blue},
        {"alpha", VertexRole::Alpha},
        {"diffuse_red", VertexRole::Red},
        {"diffuse_green", VertexRole::Green},
        {"diffuse_blue", VertexRole::Blue},
    }};
    for (const RoleName& entry : kRoleNames) {
        if (entry.name == name) {
            return entry.role;
        }
    }
    return VertexRole::Ignored;
}

constexpr std::size_t kRoleCount = static_cast<std::size_t>(VertexRole::Count);

struct VertexLayout {
    std::vector<VertexRole> roles;  ///< per property of the vertex element
    std::array<bool, kRoleCount> present{};

    [[nodiscard]] bool has(VertexRole role) const { return present[static_cast<std::size_t>(role)]; }
    [[nodiscard]] bool hasAll(std::initializer_list<VertexRole> wanted) const {
        return std::all_of(wanted.begin(), wanted.end(), [&](VertexRole role) { return has(role); });
    }
};

VertexLayout vertexLayout(const PlyElement& element, const std::string& name) {
    VertexLayout layout;
    for (const PlyProperty& property : element.properties) {
        const VertexRole role = property.isList ? VertexRole::Ignored : roleOf(property.name);
        layout.roles.push_back(role);
        layout.present[static_cast<std::size_t>(role)] = true;
    }
    if (!layout.hasAll({VertexRole::X, VertexRole::Y, VertexRole::Z})) {
        detail::failFile(name, "vertex element lacks an x, y or z property");
    }
    return layout;
}

template <class Source>
void readVertices(Source& source, const PlyElement& element, const std::string& name, Mesh& mesh) {
    const VertexLayout layout = vertexLayout(element, name);
    const bool normals = layout.hasAll({VertexRole::NX, VertexRole::NY, VertexRole::NZ});
    const bool uvs = layout.hasAll({VertexRole::U, VertexRole::V});
    const bool colors = layout.hasAll({VertexRole::Red, VertexRole::Green, VertexRole::Blue});

    std::array<double, kRoleCount> values{};
    source.progress = {"vertex", 0, element.count};
    for (std::uint64_t vertex = 0; vertex < element.count; ++vertex) {
        source.progress.index = vertex;
        values[static_cast<std::size_t>(VertexRole::Alpha)] = 1.0;
        for (std::size_t i = 0; i < element.properties.size(); ++i) {
            const PlyProperty& property = element.properties[i];
            if (property.isList) {
                skipList(source, property);
                continue;
            }
            const double value = source.read(property.type);
            if (layout.roles[i] == VertexRole::Ignored) {
                continue;
            }
            if (!std::isfinite(value)) {
                source.fail("non-finite " + property.name + " (NaN or infinity) in vertex " + std::to_string(vertex));
            }
            const bool isColor = layout.roles[i] >= VertexRole::Red && layout.roles[i] <= VertexRole::Alpha;
            values[static_cast<std::size_t>(layout.roles[i])] =
                isColor && isIntegerType(property.type) ? value / integerFullScale(property.type) : value;
        }
        const auto at = [&](VertexRole role) { return values[static_cast<std::size_t>(role)]; };
        mesh.positions.emplace_back(at(VertexRole::X), at(VertexRole::Y), at(VertexRole::Z));
        if (normals) {
            mesh.normals.emplace_back(static_cast<float>(at(VertexRole::NX)), static_cast<float>(at(VertexRole::NY)),
                                      static_cast<float>(at(VertexRole::NZ)));
        }
        if (uvs) {
            mesh.uvs.push_back(detail::meshUvFromFile(at(VertexRole::U), at(VertexRole::V)));
        }
        if (colors) {
            mesh.colors.push_back(detail::linearColorFromFile(at(VertexRole::Red), at(VertexRole::Green),
                                                              at(VertexRole::Blue), at(VertexRole::Alpha)));
        }
    }
}

std::size_t faceIndexProperty(const PlyElement& element, const std::string& name) {
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
        const PlyProperty& property = element.properties[i];
        if (property.isList && (property.name == "vertex_indices" || property.name == "vertex_index")) {
            return i;
        }
    }
    detail::failFile(name, "face element has no vertex_indices list");
}

template <class Source>
void readFaces(Source& source, const PlyElement& element, std::uint64_t vertexCount, const std::string& name,
               Mesh& mesh) {
    constexpr std::uint64_t kMinPolygonCorners = 3;
    const std::size_t indexProperty = faceIndexProperty(element, name);
    std::vector<std::uint32_t> polygon;
    source.progress = {"face", 0, element.count};
    for (std::uint64_t face = 0; face < element.count; ++face) {
        source.progress.index = face;
        for (std::size_t i = 0; i < element.properties.size(); ++i) {
            const PlyProperty& property = element.properties[i];
            if (i != indexProperty && property.isList) {
                skipList(source, property);
                continue;
            }
            if (i != indexProperty) {
                (void)source.read(property.type);
                continue;
            }
            const std::uint64_t corners = readCount(source, property.countType, "corner count of face");
            if (corners < kMinPolygonCorners) {
                source.fail("face " + std::to_string(face) + " has " + std::to_string(corners) +
                            " corners (at least 3 needed)");
            }
            polygon.clear();
            for (std::uint64_t corner = 0; corner < corners; ++corner) {
                const double index = source.read(property.type);
                if (!(index >= 0.0) || index != std::floor(index) || index >= static_cast<double>(vertexCount)) {
                    source.fail("vertex index " + detail::numberText(index) + " out of range in face " +
                                std::to_string(face) + " (" + std::to_string(vertexCount) + " vertices)");
                }
                polygon.push_back(static_cast<std::uint32_t>(index));
            }
            detail::appendFan(mesh.indices, polygon);
        }
    }
}

const PlyElement* findElement(const PlyHeader& header, std::string_view wanted) {
    for (const PlyElement& element : header.elements) {
        if (element.name == wanted) {
            return &element;
        }
    }
    return nullptr;
}

template <class Source>
Mesh readBody(Source& source, const PlyHeader& header, const std::string& name, std::size_t bytesLeft) {
    const PlyElement* vertices = findElement(header, "vertex");
    if (vertices == nullptr) {
        detail::failFile(name, "no vertex element");
    }
    if (vertices->count > std::numeric_limits<std::uint32_t>::max()) {
        detail::failFile(name, "too many vertices for 32-bit indices: " + std::to_string(vertices->count));
    }
    Mesh mesh;
    constexpr std::size_t kMinAsciiValueBytes = 2;  // one digit and a separator
    mesh.positions.reserve(
        detail::plausibleReserve(vertices->count, bytesLeft, vertices->properties.size() * kMinAsciiValueBytes));
    for (const PlyElement& element : header.elements) {
        if (&element == vertices) {
            readVertices(source, element, name, mesh);
        } else if (element.name == "face") {
            readFaces(source, element, vertices->count, name, mesh);
        } else {
            skipElement(source, element);
        }
    }
    return mesh;
}

Mesh parsePly(std::span<const unsigned char> bytes, const std::string& name) {
    if (bytes.empty()) {
        detail::failFile(name, "empty file");
    }
    const PlyHeader header = parseHeader(detail::asText(bytes), name);
    const std::size_t bytesLeft = bytes.size() - header.bodyOffset;
    if (header.format == PlyFormat::Ascii) {
        AsciiSource source(detail::asText(bytes).substr(header.bodyOffset), header.bodyFirstLine, name);
        return readBody(source, header, name, bytesLeft);
    }
    BinarySource source(bytes, header.bodyOffset, header.format == PlyFormat::BinaryBigEndian, name);
    return readBody(source, header, name, bytesLeft);
}

}  // namespace

LoadResult readPly(std::span<const unsigned char> bytes, const std::string& name) {
    return detail::guardedLoad(name, [&] { return parsePly(bytes, name); });
}

}  // namespace freecut::io
