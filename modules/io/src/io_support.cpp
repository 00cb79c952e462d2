#include "io_support.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

namespace freecut::io::detail {

void failFile(const std::string& name, std::string_view reason) {
    throw ParseError{name + ": " + std::string(reason)};
}

void failLine(const std::string& name, std::size_t line, std::string_view reason) {
    throw ParseError{name + ": line " + std::to_string(line) + ": " + std::string(reason)};
}

void failByte(const std::string& name, std::size_t offset, std::string_view reason) {
    throw ParseError{name + ": byte " + std::to_string(offset) + ": " + std::string(reason)};
}

double LineContext::coordinate(std::string_view token, std::string_view what) const {
    double value = 0.0;
    if (!parseDouble(token, value)) {
        fail("malformed number " + quoted(token) + " for " + std::string(what));
    }
    if (!std::isfinite(value)) {
        fail("non-finite " + std::string(what) + " " + quoted(token) + " (NaN or infinity)");
    }
    return value;
}

double LineContext::nextCoordinate(Tokens& tokens, std::string_view what) const {
    std::string_view token;
    if (!tokens.next(token)) {
        fail("missing " + std::string(what));
    }
    return coordinate(token, what);
}

std::int64_t LineContext::integer(std::string_view token, std::string_view what) const {
    std::int64_t value = 0;
    if (!parseInteger(token, value)) {
        fail("malformed integer " + quoted(token) + " for " + std::string(what));
    }
    return value;
}

std::int64_t LineContext::nextInteger(Tokens& tokens, std::string_view what) const {
    std::string_view token;
    if (!tokens.next(token)) {
        fail("missing " + std::string(what));
    }
    return integer(token, what);
}

std::string numberText(double value) {
    constexpr std::size_t kShortestDoubleChars = 32;
    std::array<char, kShortestDoubleChars> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

void appendFan(std::vector<std::uint32_t>& indices, std::span<const std::uint32_t> polygon) {
    for (std::size_t corner = 1; corner + 1 < polygon.size(); ++corner) {
        indices.push_back(polygon[0]);
        indices.push_back(polygon[corner]);
        indices.push_back(polygon[corner + 1]);
    }
}

glm::vec2 meshUvFromFile(double u, double v) {
    return {static_cast<float>(u), static_cast<float>(flipTextureV(v))};
}

float linearFromSrgb(double encoded) {
    // The sRGB transfer function (IEC 61966-2-1): a linear toe, then a 2.4 power curve.
    constexpr double kToeLimit = 0.04045;
    constexpr double kToeSlope = 12.92;
    constexpr double kCurveOffset = 0.055;
    constexpr double kCurveExponent = 2.4;
    const double clamped = std::clamp(encoded, 0.0, 1.0);
    const double linear = clamped <= kToeLimit
                              ? clamped / kToeSlope
                              : std::pow((clamped + kCurveOffset) / (1.0 + kCurveOffset), kCurveExponent);
    return static_cast<float>(linear);
}

glm::vec4 linearColorFromFile(double r, double g, double b, double a) {
    return {linearFromSrgb(r), linearFromSrgb(g), linearFromSrgb(b), static_cast<float>(std::clamp(a, 0.0, 1.0))};
}

std::size_t plausibleReserve(std::uint64_t declared, std::size_t bytesLeft, std::size_t minBytesPerItem) {
    const std::uint64_t possible = bytesLeft / std::max<std::size_t>(minBytesPerItem, 1);
    return static_cast<std::size_t>(std::min(declared, possible));
}

void checkLoadedMesh(const Mesh& mesh, const std::string& name) {
    if (mesh.indices.empty()) {
        failFile(name, "no triangles");
    }
    if (mesh.positions.size() > std::numeric_limits<std::uint32_t>::max()) {
        failFile(name, "too many vertices for 32-bit indices");
    }
    if (const MeshDataError problem = checkMeshData(mesh); problem != MeshDataError::None) {
        failFile(name, std::string("invalid mesh data: ") + toString(problem));
    }
}

namespace {

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

std::string systemReason() { return std::strerror(errno); }

}  // namespace

bool readWholeFile(const std::string& path, std::vector<unsigned char>& bytes, std::string& error) {
    const FileHandle file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        error = path + ": cannot open: " + systemReason();
        return false;
    }
    bytes.clear();
    constexpr std::size_t kReadChunk = std::size_t{1} << 20;
    std::size_t filled = 0;
    for (;;) {
        bytes.resize(filled + kReadChunk);
        const std::size_t got = std::fread(bytes.data() + filled, 1, kReadChunk, file.get());
        filled += got;
        if (got < kReadChunk) {
            break;
        }
    }
    bytes.resize(filled);
    if (std::ferror(file.get()) != 0) {
        error = path + ": read error: " + systemReason();
        return false;
    }
    return true;
}

bool writeWholeFile(const std::string& path, std::string_view bytes, std::string& error) {
    FileHandle file(std::fopen(path.c_str(), "wb"));
    if (!file) {
        error = path + ": cannot create: " + systemReason();
        return false;
    }
    const std::size_t written = std::fwrite(bytes.data(), 1, bytes.size(), file.get());
    const bool closed = std::fclose(file.release()) == 0;
    if (written != bytes.size() || !closed) {
        error = path + ": write error: " + systemReason();
        return false;
    }
    return true;
}

}  // namespace freecut::io::detail
