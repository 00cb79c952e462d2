#pragma once
// GL textures for the TextureImages materials point to, one per image,
// created on first use and freed once the image itself is gone.

#include <memory>
#include <unordered_map>

#include "freecut/engine/components.h"
#include "gl_api.h"

namespace freecut::engine::gl {

class TextureCache {
public:
    TextureCache() = default;
    ~TextureCache();
    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;

    /// The texture for `image`, uploaded on first use (sRGB, mipmapped,
    /// repeat). 0 for null or malformed images (size not width*height*4).
    [[nodiscard]] GLuint textureFor(const std::shared_ptr<const TextureImage>& image);
    /// Frees the textures whose images no longer exist.
    void dropExpired();
    [[nodiscard]] std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        std::weak_ptr<const TextureImage> image;  ///< detects both expiry and address reuse
        GLuint texture = 0;
    };
    std::unordered_map<const TextureImage*, Entry> entries_;
};

}  // namespace freecut::engine::gl
