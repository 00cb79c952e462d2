#pragma once
// Internal error signalling of freecut_gltf. A malformed file is detected deep
// inside accessor or node traversal; throwing FormatError there and catching
// it once at the public API (which returns ok=false + message, never throws)
// keeps every helper short. It never escapes the module.

#include <stdexcept>
#include <string>

namespace freecut::gltf::detail {

class FormatError : public std::runtime_error {
public:
    explicit FormatError(const std::string& reason) : std::runtime_error(reason) {}
};

[[noreturn]] inline void fail(const std::string& reason) { throw FormatError(reason); }

}  // namespace freecut::gltf::detail
