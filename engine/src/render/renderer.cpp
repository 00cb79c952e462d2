#include "freecut/engine/render/renderer.h"

#include <algorithm>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <unordered_map>
#include <vector>

#include "debug_pass.h"
#include "gl_api.h"
#include "shader_program.h"
#include "shaders.h"
#include "shadow_pass.h"
#include "texture_cache.h"

namespace freecut::engine {
namespace {

// Opacity at or below this draws nothing (a fully faded piece); between it
// and 1 the mesh is blended.
constexpr float kInvisibleOpacity = 1.0f / 512.0f;

// Filled triangles are pushed back in depth by this much (glPolygonOffset
// factor and units) so debug lines lying exactly on a surface (cut
// polylines) pass the depth test instead of z-fighting with it.
constexpr float kSurfacePolygonOffset = 1.0f;

struct GpuMesh {
    GLuint vao = 0;
    GLuint vbo = 0;
    GLuint ebo = 0;
    IndexRange surface;
    IndexRange interior;
};

// Texture units: material textures on 0, the shadow map on 1.
constexpr GLint kShadowTextureUnit = 1;

struct QueuedDraw {
    std::uint32_t handle = 0;
    glm::mat4 world{1.0f};
    MeshRenderer looks;
    float eyeDepth = 0.0f;  ///< distance along the view direction, for far-to-near order
};

void fillBuffers(GpuMesh& gpu, const GpuMeshData& data) {
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(GpuVertex)),
                 data.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                 data.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    gpu.surface = data.surface;
    gpu.interior = data.interior;
}

void describeVertexLayout() {
    constexpr auto stride = static_cast<GLsizei>(sizeof(GpuVertex));
    const auto attribute = [](GLuint location, GLint components, std::size_t offset) {
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
    };
    attribute(0, 3, offsetof(GpuVertex, position));
    attribute(1, 3, offsetof(GpuVertex, normal));
    attribute(2, 2, offsetof(GpuVertex, uv));
    attribute(3, 4, offsetof(GpuVertex, color));
}

GpuMesh createGpuMesh(const GpuMeshData& data) {
    GpuMesh gpu;
    glGenVertexArrays(1, &gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glGenBuffers(1, &gpu.ebo);
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    describeVertexLayout();
    glBindVertexArray(0);
    fillBuffers(gpu, data);
    return gpu;
}

void destroyGpuMesh(GpuMesh& gpu) {
    glDeleteBuffers(1, &gpu.ebo);
    glDeleteBuffers(1, &gpu.vbo);
    glDeleteVertexArrays(1, &gpu.vao);
}

bool hasCoreContext() {
    GLint major = 0;
    GLint minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    return major > 3 || (major == 3 && minor >= 3);
}

}  // namespace

const char* toString(RendererStatus status) {
    switch (status) {
        case RendererStatus::Ok:
            return "ok";
        case RendererStatus::NoContext:
            return "no current OpenGL 3.3 context";
        case RendererStatus::ShaderFailed:
            return "shader compilation failed";
    }
    return "unknown";
}

struct Renderer::Impl {
    GLuint meshProgram = 0;
    gl::DebugPass debugPass;
    gl::ShadowPass shadowPass;
    gl::TextureCache textures;
    std::unordered_map<std::uint32_t, GpuMesh> meshes;
    std::uint32_t nextHandle = 1;
    RendererStats stats;

    FrameSetup frame;
    glm::mat4 viewProjection{1.0f};
    std::vector<QueuedDraw> opaque;
    std::vector<QueuedDraw> translucent;
    std::vector<DebugDraw> debugDraws;
    std::uint32_t frameDrawCalls = 0;
    std::uint64_t frameTriangles = 0;

    ~Impl() {
        for (auto& [handle, gpu] : meshes) destroyGpuMesh(gpu);
        glDeleteProgram(meshProgram);
    }

    void setFrameUniforms() {
        const GLuint p = meshProgram;
        glUseProgram(p);
        glUniformMatrix4fv(gl::uniform(p, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
        const glm::vec3 eye(glm::inverse(frame.view)[3]);
        glUniform3fv(gl::uniform(p, "uEye"), 1, glm::value_ptr(eye));
        const glm::vec3 toLight = -glm::normalize(frame.light.direction);
        glUniform3fv(gl::uniform(p, "uToLight"), 1, glm::value_ptr(toLight));
        glUniform3fv(gl::uniform(p, "uLightColor"), 1, glm::value_ptr(frame.light.color));
        glUniform3fv(gl::uniform(p, "uAmbient"), 1, glm::value_ptr(frame.light.ambient));
        glUniform1f(gl::uniform(p, "uSpecular"), frame.light.specular);
        glUniform1i(gl::uniform(p, "uTexture"), 0);
    }

    void drawSlot(const IndexRange& range, const MaterialLook& look) {
        if (range.count == 0) return;
        const GLuint p = meshProgram;
        glUniform4fv(gl::uniform(p, "uBaseColor"), 1, glm::value_ptr(look.baseColor));
        glUniform1f(gl::uniform(p, "uShininess"), std::max(look.shininess, 1.0f));
        const GLuint texture = textures.textureFor(look.texture);
        glUniform1i(gl::uniform(p, "uHasTexture"), texture != 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(range.count), GL_UNSIGNED_INT,
                       reinterpret_cast<void*>(static_cast<std::size_t>(range.first) * sizeof(std::uint32_t)));
        ++frameDrawCalls;
        frameTriangles += range.count / 3;
    }

    // Depth of every queued opaque mesh from the light; returns whether a shadow map was made.
    bool renderShadowMap(const glm::mat4& lightViewProjection) {
        if (!frame.shadow.enabled || frame.shadow.mapSize <= 0 || opaque.empty()) return false;
        shadowPass.begin(frame.shadow, lightViewProjection);
        for (const QueuedDraw& draw : opaque) {
            const GpuMesh& gpu = meshes.at(draw.handle);
            shadowPass.setModel(draw.world);
            glBindVertexArray(gpu.vao);
            glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(gpu.surface.count + gpu.interior.count), GL_UNSIGNED_INT,
                           nullptr);
            ++frameDrawCalls;
        }
        glBindVertexArray(0);
        shadowPass.end();
        glViewport(0, 0, frame.viewport.x, frame.viewport.y);
        glPolygonOffset(kSurfacePolygonOffset, kSurfacePolygonOffset);
        return true;
    }

    void setShadowUniforms(bool shadows, const glm::mat4& lightViewProjection) {
        const GLuint p = meshProgram;
        glUseProgram(p);
        glUniform1i(gl::uniform(p, "uShadows"), shadows);
        glUniformMatrix4fv(gl::uniform(p, "uLightViewProjection"), 1, GL_FALSE, glm::value_ptr(lightViewProjection));
        glUniform1f(gl::uniform(p, "uShadowTexel"), 1.0f / static_cast<float>(std::max(frame.shadow.mapSize, 1)));
        glUniform1i(gl::uniform(p, "uShadowMap"), kShadowTextureUnit);
        glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
        glBindTexture(GL_TEXTURE_2D, shadows ? shadowPass.depthTexture() : 0);
        glActiveTexture(GL_TEXTURE0);
    }

    void drawNow(const GpuMesh& gpu, const glm::mat4& world, const MeshRenderer& looks) {
        const GLuint p = meshProgram;
        glUseProgram(p);
        glUniformMatrix4fv(gl::uniform(p, "uModel"), 1, GL_FALSE, glm::value_ptr(world));
        const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(world));
        glUniformMatrix3fv(gl::uniform(p, "uNormalMatrix"), 1, GL_FALSE, glm::value_ptr(normalMatrix));
        glUniform1f(gl::uniform(p, "uOpacity"), std::min(looks.opacity, 1.0f));
        glBindVertexArray(gpu.vao);
        drawSlot(gpu.surface, looks.surface);
        drawSlot(gpu.interior, looks.interior);
        glBindVertexArray(0);
    }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Renderer::CreateResult Renderer::create() {
    CreateResult result;
    if (!hasCoreContext()) {
        result.status = RendererStatus::NoContext;
        result.message = "Renderer::create needs a current OpenGL 3.3 core context (open a Window first)";
        return result;
    }
    auto impl = std::make_unique<Impl>();
    gl::ProgramResult mesh = gl::buildProgram(gl::kMeshVertexShader, gl::kMeshFragmentShader);
    std::string passError;
    if (!mesh.program || !impl->debugPass.init(passError) || !impl->shadowPass.init(passError)) {
        result.status = RendererStatus::ShaderFailed;
        result.message = mesh.program ? passError : "mesh program: " + mesh.log;
        glDeleteProgram(mesh.program);
        return result;
    }
    impl->meshProgram = mesh.program;
    result.status = RendererStatus::Ok;
    result.renderer.reset(new Renderer(std::move(impl)));
    return result;
}

std::uint32_t Renderer::uploadMesh(const Mesh& mesh, const GpuMeshOptions& options) {
    const GpuMeshData data = buildGpuMeshData(mesh, options);
    if (data.indices.empty()) return 0;
    const std::uint32_t handle = impl_->nextHandle++;
    impl_->meshes.emplace(handle, createGpuMesh(data));
    ++impl_->stats.uploads;
    impl_->stats.liveMeshes = impl_->meshes.size();
    return handle;
}

bool Renderer::updateMesh(std::uint32_t handle, const Mesh& mesh, const GpuMeshOptions& options) {
    auto found = impl_->meshes.find(handle);
    if (found == impl_->meshes.end()) return false;
    const GpuMeshData data = buildGpuMeshData(mesh, options);
    if (data.indices.empty()) return false;
    fillBuffers(found->second, data);
    ++impl_->stats.updates;
    return true;
}

void Renderer::releaseMesh(std::uint32_t handle) {
    auto found = impl_->meshes.find(handle);
    if (found == impl_->meshes.end()) return;
    destroyGpuMesh(found->second);
    impl_->meshes.erase(found);
    ++impl_->stats.releases;
    impl_->stats.liveMeshes = impl_->meshes.size();
}

bool Renderer::hasMesh(std::uint32_t handle) const {
    return impl_->meshes.count(handle) != 0;
}

void Renderer::beginFrame(const FrameSetup& frame) {
    Impl& r = *impl_;
    r.frame = frame;
    r.viewProjection = frame.projection * frame.view;
    r.opaque.clear();
    r.translucent.clear();
    r.debugDraws.clear();
    r.frameDrawCalls = 0;
    r.frameTriangles = 0;
    glViewport(0, 0, frame.viewport.x, frame.viewport.y);
    glClearColor(frame.clearColor.r, frame.clearColor.g, frame.clearColor.b, frame.clearColor.a);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kSurfacePolygonOffset, kSurfacePolygonOffset);
    r.setFrameUniforms();
}

void Renderer::drawMesh(std::uint32_t handle, const glm::mat4& world, const MeshRenderer& looks) {
    Impl& r = *impl_;
    auto found = r.meshes.find(handle);
    if (found == r.meshes.end() || !looks.visible || looks.opacity <= kInvisibleOpacity) return;
    const glm::vec4 eyePosition = r.frame.view * world[3];
    (looks.opacity < 1.0f ? r.translucent : r.opaque).push_back({handle, world, looks, -eyePosition.z});
}

void Renderer::drawDebug(const DebugDraw& debug) {
    if (!debug.empty()) impl_->debugDraws.push_back(debug);
}

void Renderer::endFrame() {
    Impl& r = *impl_;
    const auto released = [&](const QueuedDraw& draw) { return r.meshes.count(draw.handle) == 0; };
    std::erase_if(r.opaque, released);  // released since drawMesh
    std::erase_if(r.translucent, released);
    const glm::mat4 lightViewProjection = gl::ShadowPass::lightViewProjection(r.frame.light, r.frame.shadow);
    r.setShadowUniforms(r.renderShadowMap(lightViewProjection), lightViewProjection);
    for (const QueuedDraw& draw : r.opaque) r.drawNow(r.meshes.at(draw.handle), draw.world, draw.looks);
    std::sort(r.translucent.begin(), r.translucent.end(),
              [](const QueuedDraw& a, const QueuedDraw& b) { return a.eyeDepth > b.eyeDepth; });
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (const QueuedDraw& draw : r.translucent) r.drawNow(r.meshes.at(draw.handle), draw.world, draw.looks);
    glDisable(GL_POLYGON_OFFSET_FILL);
    for (const DebugDraw& debug : r.debugDraws) {
        r.frameDrawCalls += r.debugPass.draw(debug, r.viewProjection, r.frame.viewport);
    }
    glDisable(GL_BLEND);
    glUseProgram(0);
    r.opaque.clear();
    r.translucent.clear();
    r.debugDraws.clear();
    r.textures.dropExpired();
    r.stats.drawCalls = r.frameDrawCalls;
    r.stats.triangles = r.frameTriangles;
    r.stats.liveTextures = r.textures.size();
}

const RendererStats& Renderer::stats() const {
    return impl_->stats;
}

}  // namespace freecut::engine
