#include "texture_cache.h"

namespace freecut::engine::gl {
namespace {

bool wellFormed(const TextureImage& image) {
    return image.width > 0 && image.height > 0 &&
           image.rgba.size() == static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
}

// TextureImage rows run top to bottom and glTF's v runs down, so uploading
// row 0 first (GL's bottom row) makes texture(uv) match the glTF convention.
GLuint uploadTexture(const TextureImage& image) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return texture;
}

}  // namespace

TextureCache::~TextureCache() {
    for (auto& [key, entry] : entries_) glDeleteTextures(1, &entry.texture);
}

GLuint TextureCache::textureFor(const std::shared_ptr<const TextureImage>& image) {
    if (!image || !wellFormed(*image)) return 0;
    auto found = entries_.find(image.get());
    if (found != entries_.end()) {
        if (found->second.image.lock() == image) return found->second.texture;
        glDeleteTextures(1, &found->second.texture);  // a new image at a freed image's address
        entries_.erase(found);
    }
    const GLuint texture = uploadTexture(*image);
    entries_.emplace(image.get(), Entry{image, texture});
    return texture;
}

void TextureCache::dropExpired() {
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (it->second.image.expired()) {
            glDeleteTextures(1, &it->second.texture);
            it = entries_.erase(it);
        } else {
            ++it;
        }
    }
}

}  // namespace freecut::engine::gl
