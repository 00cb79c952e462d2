#include "freecut/engine/render/image_file.h"

#include <algorithm>
#include <fstream>

#include "freecut/gltf/gltf.h"

namespace freecut::engine {

ImageWriteResult writePng(const std::string& path, const TextureImage& image) {
    ImageWriteResult result;
    const std::size_t expected =
        static_cast<std::size_t>(std::max(image.width, 0)) * static_cast<std::size_t>(std::max(image.height, 0)) * 4;
    if (expected == 0 || image.rgba.size() != expected) {
        result.error = path + ": image is empty or its pixel count does not match its size";
        return result;
    }
    const std::vector<unsigned char> png = gltf::encodePng(image.width, image.height, 4, image.rgba);
    if (png.empty()) {
        result.error = path + ": PNG encoding failed";
        return result;
    }
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    if (!out) {
        result.error = path + ": cannot write the file";
        return result;
    }
    result.ok = true;
    return result;
}

}  // namespace freecut::engine
