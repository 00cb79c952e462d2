#pragma once
// Small helpers shared by the io and tools test files.

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <string_view>

namespace freecut::test {

/// A string's bytes, as the binary readers take them.
inline std::span<const unsigned char> bytesOf(const std::string& text) {
    return {reinterpret_cast<const unsigned char*>(text.data()), text.size()};
}

/// A whole file as bytes (empty when unreadable).
inline std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

/// A file name as a GoogleTest parameter name ("bunny-8k.ply" -> "bunny_8k_ply").
inline std::string testNameFromFile(std::string_view file) {
    std::string name(file);
    for (char& c : name) {
        if (std::isalnum(static_cast<unsigned char>(c)) == 0) {
            c = '_';
        }
    }
    return name;
}

}  // namespace freecut::test
