#pragma once
// Writing an RGBA8 image (a screenshot, a TextureImage) as a PNG file.

#include <string>

#include "freecut/engine/components.h"

namespace freecut::engine {

struct ImageWriteResult {
    bool ok = false;
    std::string error;  ///< names the file and the reason when !ok
};

/// Writes `image` (row 0 = top) to `path` as an 8-bit RGBA PNG. A malformed
/// image (empty, or rgba not width*height*4 bytes) or an unwritable path
/// gives ok = false and writes nothing.
[[nodiscard]] ImageWriteResult writePng(const std::string& path, const TextureImage& image);

}  // namespace freecut::engine
