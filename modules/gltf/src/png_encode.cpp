// encodePng: stb_image_write (compiled in tinygltf_impl.cpp) into memory.

#include <limits>

#include "freecut/gltf/gltf.h"

#include <stb_image_write.h>

namespace freecut::gltf {

namespace {

constexpr int kMaxChannels = 4;

void appendToVector(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<unsigned char> encodePng(int width, int height, int channels, const std::vector<unsigned char>& pixels) {
    if (width <= 0 || height <= 0 || channels < 1 || channels > kMaxChannels) return {};
    // stb addresses rows with int strides: keep every size it computes in range.
    if (width > std::numeric_limits<int>::max() / channels) return {};
    const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                                 static_cast<std::size_t>(channels);
    if (pixels.size() != expected || expected > static_cast<std::size_t>(std::numeric_limits<int>::max())) return {};
    std::vector<unsigned char> png;
    try {
        const int ok = stbi_write_png_to_func(appendToVector, &png, width, height, channels, pixels.data(),
                                              width * channels);
        if (ok == 0) png.clear();
    } catch (...) {  // bad_alloc from the callback must not cross the module boundary
        png.clear();
    }
    return png;
}

}  // namespace freecut::gltf
