#include "accessor_reader.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "format_error.h"

namespace freecut::gltf::detail {

namespace {

/// Bytes per component; 0 for a component type glTF does not define.
std::size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

/// Components per element for SCALAR and VECn; 0 for matrices and unknown types.
int vectorWidth(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        default: return 0;
    }
}

template <typename T>
T loadUnaligned(const unsigned char* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));  // glTF data is little-endian, like every target we build for
    return value;
}

/// One component as a double. Normalized integers map to [0,1] or [-1,1]
/// exactly as glTF 2.0 §3.11 specifies (signed: max(c / (2^(n-1)-1), -1)).
double decodeComponent(const unsigned char* bytes, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double c = loadUnaligned<std::int8_t>(bytes);
            return normalized ? std::max(c / 127.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double c = loadUnaligned<std::uint8_t>(bytes);
            return normalized ? c / 255.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double c = loadUnaligned<std::int16_t>(bytes);
            return normalized ? std::max(c / 32767.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double c = loadUnaligned<std::uint16_t>(bytes);
            return normalized ? c / 65535.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_INT: {
            const double c = loadUnaligned<std::int32_t>(bytes);
            return normalized ? std::max(c / 2147483647.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            const double c = loadUnaligned<std::uint32_t>(bytes);
            return normalized ? c / 4294967295.0 : c;
        }
        default: return loadUnaligned<float>(bytes);  // FLOAT; other types were rejected before
    }
}

/// The bytes of a bufferView, after checking that it lies inside its buffer.
struct ViewBytes {
    const unsigned char* data = nullptr;
    std::size_t size = 0;
    std::size_t stride = 0;  ///< 0: tightly packed
};

ViewBytes resolveView(const tinygltf::Model& model, int viewIndex, const std::string& what) {
    if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size()) {
        fail(what + ": bufferView " + std::to_string(viewIndex) + " does not exist");
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
        fail(what + ": bufferView " + std::to_string(viewIndex) + " refers to missing buffer " +
             std::to_string(view.buffer));
    }
    const std::vector<unsigned char>& buffer = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset) {
        fail(what + ": bufferView " + std::to_string(viewIndex) + " (offset " + std::to_string(view.byteOffset) +
             ", length " + std::to_string(view.byteLength) + ") exceeds buffer " + std::to_string(view.buffer) +
             " of " + std::to_string(buffer.size()) + " bytes (missing or truncated buffer?)");
    }
    return {buffer.data() + view.byteOffset, view.byteLength, view.byteStride};
}

/// True when `count` elements of `elementSize` bytes, `stride` apart from
/// `offset`, fit in `available` bytes (written to avoid overflow on hostile counts).
bool elementsFit(std::size_t offset, std::size_t count, std::size_t stride, std::size_t elementSize,
                 std::size_t available) {
    if (count == 0) return offset <= available;
    if (offset > available || elementSize > available - offset) return false;
    return count - 1 <= (available - offset - elementSize) / stride;
}

/// Decodes `count` elements of `width` components from `view` into `out` (element-major).
void decodeElements(const ViewBytes& view, std::size_t offset, std::size_t count, std::size_t stride, int width,
                    int componentType, bool normalized, double* out) {
    const std::size_t size = componentSize(componentType);
    for (std::size_t element = 0; element < count; ++element) {
        const unsigned char* source = view.data + offset + element * stride;
        for (int c = 0; c < width; ++c) {
            *out++ = decodeComponent(source + static_cast<std::size_t>(c) * size, componentType, normalized);
        }
    }
}

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int accessorIndex, const std::string& what) {
    if (accessorIndex < 0 || static_cast<std::size_t>(accessorIndex) >= model.accessors.size()) {
        fail(what + ": accessor " + std::to_string(accessorIndex) + " does not exist");
    }
    return model.accessors[static_cast<std::size_t>(accessorIndex)];
}

/// Reads the tightly packed sparse indices of `accessor` (already known to be sparse).
std::vector<std::uint32_t> readSparseIndices(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                                             const std::string& what) {
    const auto& sparse = accessor.sparse;
    const int type = sparse.indices.componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        fail(what + ": sparse indices have invalid component type " + std::to_string(type));
    }
    const ViewBytes view = resolveView(model, sparse.indices.bufferView, what + " (sparse indices)");
    const std::size_t size = componentSize(type);
    const auto count = static_cast<std::size_t>(sparse.count);
    if (sparse.indices.byteOffset < 0 ||
        !elementsFit(static_cast<std::size_t>(sparse.indices.byteOffset), count, size, size, view.size)) {
        fail(what + ": sparse indices exceed their bufferView");
    }
    std::vector<double> decoded(count);
    decodeElements(view, static_cast<std::size_t>(sparse.indices.byteOffset), count, size, 1, type, false,
                   decoded.data());
    std::vector<std::uint32_t> indices(count);
    std::transform(decoded.begin(), decoded.end(), indices.begin(),
                   [](double value) { return static_cast<std::uint32_t>(value); });
    return indices;
}

/// Overwrites the elements named by `accessor`'s sparse substitution.
void applySparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor, AccessorData& data,
                 const std::string& what) {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 0) fail(what + ": negative sparse count");
    const std::vector<std::uint32_t> indices = readSparseIndices(model, accessor, what);
    const ViewBytes view = resolveView(model, sparse.values.bufferView, what + " (sparse values)");
    const std::size_t elementSize = componentSize(accessor.componentType) * static_cast<std::size_t>(data.components);
    if (sparse.values.byteOffset < 0 || !elementsFit(static_cast<std::size_t>(sparse.values.byteOffset),
                                                     indices.size(), elementSize, elementSize, view.size)) {
        fail(what + ": sparse values exceed their bufferView");
    }
    std::vector<double> values(indices.size() * static_cast<std::size_t>(data.components));
    decodeElements(view, static_cast<std::size_t>(sparse.values.byteOffset), indices.size(), elementSize,
                   data.components, accessor.componentType, accessor.normalized, values.data());
    const auto width = static_cast<std::size_t>(data.components);
    for (std::size_t k = 0; k < indices.size(); ++k) {
        if (indices[k] >= data.count) {
            fail(what + ": sparse index " + std::to_string(indices[k]) + " out of range (count " +
                 std::to_string(data.count) + ")");
        }
        std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(k * width), width,
                    data.values.begin() + static_cast<std::ptrdiff_t>(indices[k] * width));
    }
}

/// Reads the dense part (bufferView, or zeros when there is none).
void readDense(const tinygltf::Model& model, const tinygltf::Accessor& accessor, AccessorData& data,
               const std::string& what) {
    if (accessor.bufferView < 0) return;  // spec: no bufferView means all zeros (before sparse)
    const ViewBytes view = resolveView(model, accessor.bufferView, what);
    const std::size_t elementSize = componentSize(accessor.componentType) * static_cast<std::size_t>(data.components);
    const std::size_t stride = view.stride != 0 ? view.stride : elementSize;
    if (stride < elementSize) {
        fail(what + ": byteStride " + std::to_string(stride) + " is smaller than the element (" +
             std::to_string(elementSize) + " bytes)");
    }
    if (!elementsFit(accessor.byteOffset, data.count, stride, elementSize, view.size)) {
        fail(what + ": " + std::to_string(data.count) + " elements from offset " + std::to_string(accessor.byteOffset) +
             " exceed bufferView " + std::to_string(accessor.bufferView) + " (" + std::to_string(view.size) +
             " bytes)");
    }
    decodeElements(view, accessor.byteOffset, data.count, stride, data.components, accessor.componentType,
                   accessor.normalized, data.values.data());
}

}  // namespace

std::size_t accessorCount(const tinygltf::Model& model, int accessorIndex, const std::string& what) {
    return accessorAt(model, accessorIndex, what).count;
}

AccessorData readAccessor(const tinygltf::Model& model, int accessorIndex, AccessorShape shape,
                          const std::string& what) {
    const tinygltf::Accessor& accessor = accessorAt(model, accessorIndex, what);
    const int width = vectorWidth(accessor.type);
    if (width < shape.minComponents || width > shape.maxComponents) {
        fail(what + ": accessor " + std::to_string(accessorIndex) + " has an unsupported type for this attribute");
    }
    if (componentSize(accessor.componentType) == 0) {
        fail(what + ": accessor " + std::to_string(accessorIndex) + " has invalid component type " +
             std::to_string(accessor.componentType));
    }
    // Even a bufferView-less accessor allocates count elements: refuse counts
    // that no real file could back, rather than exhausting memory.
    constexpr std::size_t kMaxElements = std::size_t{1} << 31;
    if (accessor.count > kMaxElements) {
        fail(what + ": accessor " + std::to_string(accessorIndex) + " has an implausible count " +
             std::to_string(accessor.count));
    }
    AccessorData data;
    data.count = accessor.count;
    data.components = width;
    data.values.assign(accessor.count * static_cast<std::size_t>(width), 0.0);
    readDense(model, accessor, data, what);
    if (accessor.sparse.isSparse) applySparse(model, accessor, data, what);
    return data;
}

std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int accessorIndex, const std::string& what) {
    const tinygltf::Accessor& accessor = accessorAt(model, accessorIndex, what);
    const int type = accessor.componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        fail(what + ": index accessor " + std::to_string(accessorIndex) + " must be unsigned byte, short or int");
    }
    if (accessor.normalized) fail(what + ": index accessor " + std::to_string(accessorIndex) + " is normalized");
    const AccessorData data = readAccessor(model, accessorIndex, {1, 1}, what);
    std::vector<std::uint32_t> indices(data.count);
    std::transform(data.values.begin(), data.values.end(), indices.begin(),
                   [](double value) { return static_cast<std::uint32_t>(value); });
    return indices;
}

}  // namespace freecut::gltf::detail
