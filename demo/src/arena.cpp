#include "arena.h"

#include <stb_image.h>

#include <filesystem>
#include <glm/gtc/quaternion.hpp>

#include "freecut/engine/scene.h"
#include "freecut/gltf/gltf.h"

namespace freecut::demo {
namespace {

using engine::MaterialLook;
using engine::SpawnDesc;

struct ArenaObject {
    const char* file;
    glm::vec3 position;  ///< where the mesh's own origin goes, metres
    float scale;         ///< uniform
    float yawDeg;        ///< turn about +y
    glm::vec4 surface;   ///< used when the file has no material colour
    glm::vec4 interior;  ///< the look of its caps
};

// Spread along the table so that a stroke across the middle of the default view crosses most of them.
const ArenaObject kObjects[] = {
    {"crate.glb", {-1.2f, 1.03f, 0.0f}, 0.45f, 20.0f, {0.75f, 0.55f, 0.3f, 1.0f}, {0.93f, 0.78f, 0.52f, 1.0f}},
    {"fruit.glb", {-0.7f, 0.99f, 0.15f}, 1.5f, 0.0f, {0.9f, 0.35f, 0.1f, 1.0f}, {1.0f, 0.75f, 0.2f, 1.0f}},
    {"knot.glb", {-0.1f, 0.97f, 0.0f}, 0.8f, 0.0f, {0.25f, 0.45f, 0.9f, 1.0f}, {0.9f, 0.9f, 0.35f, 1.0f}},
    {"plank.glb", {0.35f, 0.84f, 0.45f}, 0.5f, 25.0f, {0.6f, 0.4f, 0.22f, 1.0f}, {0.9f, 0.72f, 0.45f, 1.0f}},
    {"rock.glb", {0.7f, 1.1f, -0.1f}, 0.7f, 40.0f, {0.45f, 0.45f, 0.47f, 1.0f}, {0.7f, 0.68f, 0.62f, 1.0f}},
    {"capsule.glb", {1.25f, 1.25f, 0.0f}, 0.7f, 0.0f, {0.2f, 0.75f, 0.45f, 1.0f}, {0.95f, 0.95f, 0.9f, 1.0f}},
};

// Scene props: boxes drawn with a plain colour.
Mesh box(const glm::dvec3& min, const glm::dvec3& max) {
    Mesh mesh;
    const glm::dvec3 c[8] = {{min.x, min.y, min.z}, {max.x, min.y, min.z}, {max.x, max.y, min.z},
                             {min.x, max.y, min.z}, {min.x, min.y, max.z}, {max.x, min.y, max.z},
                             {max.x, max.y, max.z}, {min.x, max.y, max.z}};
    mesh.positions.assign(std::begin(c), std::end(c));
    mesh.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                    3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
    return mesh;
}

MaterialLook plainLook(const glm::vec4& colour, float shininess = 16.0f) {
    MaterialLook look;
    look.baseColor = colour;
    look.shininess = shininess;
    return look;
}

void spawnProps(engine::Registry& registry, ArenaResult& result) {
    SpawnDesc ground;
    ground.renderer.surface = plainLook({0.32f, 0.36f, 0.3f, 1.0f}, 4.0f);
    ground.withBody = false;
    ground.sliceableByStroke = false;
    const auto groundSpawn = engine::spawnSliceable(registry, box({-12.0, -0.1, -12.0}, {12.0, 0.0, 12.0}), ground);
    if (groundSpawn.entity == engine::kNullEntity) result.warnings.push_back("ground: " + groundSpawn.message);

    SpawnDesc table;
    table.renderer.surface = plainLook({0.42f, 0.28f, 0.18f, 1.0f}, 24.0f);
    table.dynamic = false;
    table.sliceableByStroke = false;
    const auto tableSpawn = engine::spawnSliceable(registry, box({-1.7, 0.0, -0.8}, {1.7, kTableTop, 0.8}), table);
    if (tableSpawn.entity == engine::kNullEntity) result.warnings.push_back("table: " + tableSpawn.message);
}

MaterialLook surfaceLook(const gltf::ReadResult& read, const glm::vec4& fallback) {
    MaterialLook look = plainLook(fallback, 32.0f);
    if (!read.surfaceMaterial) return look;
    look.texture = decodeTexture(read.surfaceMaterial->textureImage);
    if (look.texture) look.baseColor = read.surfaceMaterial->baseColor;
    return look;
}

}  // namespace

std::shared_ptr<const engine::TextureImage> decodeTexture(const std::vector<unsigned char>& bytes) {
    if (bytes.empty()) return nullptr;
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels =
        stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 4);
    if (!pixels) return nullptr;
    auto image = std::make_shared<engine::TextureImage>();
    image->width = width;
    image->height = height;
    image->rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    stbi_image_free(pixels);
    return image;
}

ArenaResult spawnArena(engine::Registry& registry, const ArenaOptions& options) {
    ArenaResult result;
    spawnProps(registry, result);
    for (const ArenaObject& object : kObjects) {
        const std::string path = (std::filesystem::path(options.assetsDir) / object.file).string();
        gltf::ReadResult read = gltf::readGltfFile(path);
        if (!read.ok) {
            result.warnings.push_back(read.error);
            continue;
        }
        SpawnDesc desc;
        desc.transform.position = object.position;
        desc.transform.scale = glm::vec3(object.scale);
        desc.transform.rotation = glm::angleAxis(glm::radians(object.yawDeg), glm::vec3(0.0f, 1.0f, 0.0f));
        desc.renderer.surface = surfaceLook(read, object.surface);
        desc.renderer.interior = plainLook(object.interior, 12.0f);
        desc.sliceable.interior = desc.renderer.interior;
        desc.sliceable.density = options.density;
        desc.sliceable.cut = options.cut;
        const engine::SpawnResult spawned = engine::spawnSliceable(registry, std::move(read.mesh), desc);
        if (spawned.entity == engine::kNullEntity) {
            result.warnings.push_back(path + ": " + spawned.message);
            continue;
        }
        ++result.objects;
    }
    return result;
}

}  // namespace freecut::demo
