#pragma once
// Bounds-checked reading of glTF accessors: every component type, normalized
// integers converted as the spec says, byteStride, accessors without a
// bufferView (zeros) and sparse substitution. tinygltf parses the JSON but
// does not check that an accessor fits its bufferView or its buffer; this does.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tinygltf_config.h"

namespace freecut::gltf::detail {

/// An accessor's elements as doubles, `components` values per element.
struct AccessorData {
    std::size_t count = 0;
    int components = 0;
    std::vector<double> values;  ///< count * components, element-major
    [[nodiscard]] double at(std::size_t element, int component) const {
        return values[element * static_cast<std::size_t>(components) + static_cast<std::size_t>(component)];
    }
};

/// Element widths a reader accepts: SCALAR is 1, VECn is n (matrices are never accepted).
struct AccessorShape {
    int minComponents = 1;
    int maxComponents = 4;
};

/// Reads accessor `accessorIndex`. `what` names it in error messages
/// ("POSITION of mesh 0 primitive 1"). Throws FormatError on anything that
/// does not fit (bad index, bad type, out-of-bounds view or buffer).
[[nodiscard]] AccessorData readAccessor(const tinygltf::Model& model, int accessorIndex, AccessorShape shape,
                                        const std::string& what);

/// Reads an index accessor (SCALAR, unsigned byte/short/int, not normalized).
[[nodiscard]] std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int accessorIndex,
                                                           const std::string& what);

/// Element count of accessor `accessorIndex` (throws FormatError when out of range).
[[nodiscard]] std::size_t accessorCount(const tinygltf::Model& model, int accessorIndex, const std::string& what);

}  // namespace freecut::gltf::detail
