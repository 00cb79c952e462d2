// Replacement global allocation functions that keep a count of live and peak
// heap bytes (see memory_meter.h). The size of a freed block comes from
// malloc_usable_size, so no header is added to any allocation.

#include "memory_meter.h"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::size_t> live{0};
std::atomic<std::size_t> peak{0};

void* counted(void* block) {
    if (block == nullptr) return nullptr;
    const std::size_t now =
        live.fetch_add(malloc_usable_size(block), std::memory_order_relaxed) + malloc_usable_size(block);
    std::size_t seen = peak.load(std::memory_order_relaxed);
    while (now > seen && !peak.compare_exchange_weak(seen, now, std::memory_order_relaxed)) {
    }
    return block;
}

void* allocate(std::size_t size, std::size_t alignment) {
    if (size == 0) size = 1;
    void* block = alignment > alignof(std::max_align_t)
                      ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                      : std::malloc(size);
    return counted(block);
}

void* allocateOrThrow(std::size_t size, std::size_t alignment) {
    void* block = allocate(size, alignment);
    if (block == nullptr) throw std::bad_alloc();
    return block;
}

void release(void* block) noexcept {
    if (block == nullptr) return;
    live.fetch_sub(malloc_usable_size(block), std::memory_order_relaxed);
    std::free(block);
}

}  // namespace

namespace freecut::bench {

std::size_t liveHeapBytes() {
    return live.load(std::memory_order_relaxed);
}
std::size_t peakHeapBytes() {
    return peak.load(std::memory_order_relaxed);
}
void resetPeakHeapBytes() {
    peak.store(live.load(std::memory_order_relaxed), std::memory_order_relaxed);
}

std::size_t meshBytes(const Mesh& mesh) {
    return mesh.positions.size() * sizeof(glm::dvec3) + mesh.normals.size() * sizeof(glm::vec3) +
           mesh.uvs.size() * sizeof(glm::vec2) + mesh.tangents.size() * sizeof(glm::vec4) +
           mesh.colors.size() * sizeof(glm::vec4) + mesh.indices.size() * sizeof(std::uint32_t) +
           mesh.materials.size() * sizeof(MaterialSlot);
}

std::size_t peakCutBytes(const Mesh& mesh, const PreparedMesh& prepared, const Stroke& stroke,
                         const CutOptions& options) {
    const std::size_t before = liveHeapBytes();
    resetPeakHeapBytes();
    {
        const CutResult result = cutMesh(mesh, prepared, stroke, options);
        (void)result;
    }
    return peakHeapBytes() - before;
}

}  // namespace freecut::bench

void* operator new(std::size_t size) {
    return allocateOrThrow(size, 0);
}
void* operator new[](std::size_t size) {
    return allocateOrThrow(size, 0);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
    return allocateOrThrow(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
    return allocateOrThrow(size, static_cast<std::size_t>(alignment));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    return allocate(size, 0);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    return allocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    return allocate(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    return allocate(size, static_cast<std::size_t>(alignment));
}

void operator delete(void* block) noexcept {
    release(block);
}
void operator delete[](void* block) noexcept {
    release(block);
}
void operator delete(void* block, std::size_t) noexcept {
    release(block);
}
void operator delete[](void* block, std::size_t) noexcept {
    release(block);
}
void operator delete(void* block, std::align_val_t) noexcept {
    release(block);
}
void operator delete[](void* block, std::align_val_t) noexcept {
    release(block);
}
void operator delete(void* block, std::size_t, std::align_val_t) noexcept {
    release(block);
}
void operator delete[](void* block, std::size_t, std::align_val_t) noexcept {
    release(block);
}
void operator delete(void* block, const std::nothrow_t&) noexcept {
    release(block);
}
void operator delete[](void* block, const std::nothrow_t&) noexcept {
    release(block);
}
void operator delete(void* block, std::align_val_t, const std::nothrow_t&) noexcept {
    release(block);
}
void operator delete[](void* block, std::align_val_t, const std::nothrow_t&) noexcept {
    release(block);
}
