#pragma once
// Private to freecut_io: what every mesh reader shares: error reporting
// (readers throw ParseError internally; the API boundary turns it into a
// LoadResult), the final checks, fan triangulation and attribute conventions.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <new>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "freecut/io/mesh_io.h"
#include "text_scan.h"

namespace freecut::io::detail {

/// Thrown inside freecut_io only, caught by guardedLoad; `message` is complete.
struct ParseError {
    std::string message;
};

[[noreturn]] void failFile(const std::string& name, std::string_view reason);
[[noreturn]] void failLine(const std::string& name, std::size_t line, std::string_view reason);
[[noreturn]] void failByte(const std::string& name, std::size_t offset, std::string_view reason);

/// The line being parsed in a text file, with the number helpers that report
/// malformed tokens at that line.
struct LineContext {
    const std::string& name;
    std::size_t line = 0;

    [[noreturn]] void fail(std::string_view reason) const { failLine(name, line, reason); }
    /// A finite coordinate; malformed or NaN/inf tokens fail, naming `what`.
    [[nodiscard]] double coordinate(std::string_view token, std::string_view what) const;
    /// Same, taking the next token of the line; a missing token fails.
    [[nodiscard]] double nextCoordinate(Tokens& tokens, std::string_view what) const;
    /// A decimal integer; malformed tokens fail, naming `what`.
    [[nodiscard]] std::int64_t integer(std::string_view token, std::string_view what) const;
    [[nodiscard]] std::int64_t nextInteger(Tokens& tokens, std::string_view what) const;
};

/// Shortest decimal text of a number (integers without a fraction), for messages.
[[nodiscard]] std::string numberText(double value);

/// Appends the fan triangulation (0, i, i+1) of one polygon. Precondition: at least 3 corners.
void appendFan(std::vector<std::uint32_t>& indices, std::span<const std::uint32_t> polygon);

/// Files store texture v up, the Mesh down: the flip is its own inverse.
[[nodiscard]] constexpr double flipTextureV(double v) { return 1.0 - v; }
/// Texture coordinates as files store them (v up) to the Mesh convention (v down).
[[nodiscard]] glm::vec2 meshUvFromFile(double u, double v);

/// A colour channel as files store it (sRGB-encoded, 0..1) to linear.
[[nodiscard]] float linearFromSrgb(double encoded);
/// RGBA as stored (sRGB colour, linear alpha, 0..1) to the Mesh's linear RGBA.
[[nodiscard]] glm::vec4 linearColorFromFile(double r, double g, double b, double a);

/// How many items to reserve for a declared count, so that a header claiming
/// billions of items cannot make us allocate before the data proves them.
[[nodiscard]] std::size_t plausibleReserve(std::uint64_t declared, std::size_t bytesLeft,
                                           std::size_t minBytesPerItem);

/// The final gate of every reader: at least one triangle, vertex count within
/// 32-bit indices, checkMeshData clean. Fails with a ParseError otherwise.
void checkLoadedMesh(const Mesh& mesh, const std::string& name);

/// Runs `parse` (returning a Mesh, throwing ParseError on bad input), checks
/// the result, and turns every exception into an error message.
template <class Parse>
[[nodiscard]] LoadResult guardedLoad(const std::string& name, Parse&& parse) {
    LoadResult result;
    try {
        result.mesh = parse();
        checkLoadedMesh(result.mesh, name);
        result.ok = true;
    } catch (const ParseError& error) {
        result.error = error.message;
    } catch (const std::bad_alloc&) {
        result.error = name + ": out of memory while loading";
    } catch (const std::exception& error) {
        result.error = name + ": " + error.what();
    }
    if (!result.ok) {
        result.mesh = Mesh{};
    }
    return result;
}

/// Reads a whole file; false with a message naming the file on failure.
[[nodiscard]] bool readWholeFile(const std::string& path, std::vector<unsigned char>& bytes, std::string& error);
/// Writes a whole file (replacing it); false with a message naming the file on failure.
[[nodiscard]] bool writeWholeFile(const std::string& path, std::string_view bytes, std::string& error);

/// The shared part of the writers: refuses meshes failing checkMeshData,
/// formats with `format(mesh)` (which may throw ParseError to refuse), writes
/// the file. Returns false and fills *error (when not null) on any failure.
template <class Format>
bool writeFormattedMesh(const std::string& path, const Mesh& mesh, std::string* error, Format&& format) {
    std::string message;
    bool ok = false;
    try {
        if (const MeshDataError problem = checkMeshData(mesh); problem != MeshDataError::None) {
            failFile(path, std::string("not written: invalid mesh data: ") + toString(problem));
        }
        ok = writeWholeFile(path, format(mesh), message);
    } catch (const ParseError& refusal) {
        message = refusal.message;
    } catch (const std::bad_alloc&) {
        message = path + ": not written: out of memory";
    }
    if (!ok && error != nullptr) {
        *error = message;
    }
    return ok;
}

/// View bytes as text (the text formats parse the same buffer).
[[nodiscard]] inline std::string_view asText(std::span<const unsigned char> bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace freecut::io::detail
