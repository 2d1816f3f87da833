#include "render/fragment_lists.h"

#include <stdexcept>
#include <string>

#include "shaders/fragment_resolve.frag.h"
#include "shaders/fragment_resolve.vert.h"

namespace dovetail {
namespace {

// The resolve's layers before any growth, and the most it may grow to (each
// layer costs the resolve 24 bytes of registers a pixel).
constexpr int kDefaultLayers = 32;
constexpr int kMostLayers = 256;
// The node buffer: a header of 8 counters (polygon.frag), then 32-byte nodes.
constexpr size_t kListHeaderBytes = 32, kListNodeBytes = 32;

ShaderProgram resolveProgramFor(int layers) {
    return ShaderProgram(k_fragment_resolve_vert, k_fragment_resolve_frag,
                         "#define MAX_LAYERS " + std::to_string(layers) + "\n");
}

}  // namespace

FragmentLists::FragmentLists() = default;

FragmentLists::~FragmentLists() {
    if (heads_) gl::DeleteTextures(1, &heads_);
    if (nodes_) gl::DeleteBuffers(1, &nodes_);
}

void FragmentLists::resetLayers() {
    resolve_ = resolveProgramFor(kDefaultLayers);
    layers_ = kDefaultLayers;
}

// One head per pixel, `fragmentBudget` nodes per pixel for one slab (32 bytes
// each), or more where a frame overflowed them (they stay grown while the
// size and the budget asked stay). Reallocated only when the size or the
// budget changes; the heads start empty each drawing.
void FragmentLists::prepare(const RenderSettings& settings) {
    if (settings.msaa > 1) throw std::runtime_error("the per-pixel order needs msaa 1 (its lists are per pixel)");
    if (width_ != settings.width || height_ != settings.height || budgetAsked_ != settings.fragmentBudget) {
        budget_ = budgetAsked_ = settings.fragmentBudget;
    }
    size_t capacity = static_cast<size_t>(settings.width) * settings.height * budget_;
    if (!heads_) {
        gl::GenTextures(1, &heads_);
        gl::GenBuffers(1, &nodes_);
    }
    if (width_ != settings.width || height_ != settings.height) {
        gl::BindTexture(GL_TEXTURE_2D, heads_);
        gl::TexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, settings.width, settings.height, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
        width_ = settings.width;
        height_ = settings.height;
    }
    if (capacity_ != capacity) {
        gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, nodes_);
        gl::BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(kListHeaderBytes + kListNodeBytes * capacity),
                       nullptr, GL_DYNAMIC_DRAW);
        capacity_ = capacity;
    }
    const uint32_t empty = 0xFFFFFFFFu;
    gl::ClearTexImage(heads_, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
    uint32_t header[kListHeaderBytes / 4] = {};
    header[kListCapacity] = static_cast<uint32_t>(capacity);
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, nodes_);
    gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(header), header);
    gl::BindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, nodes_);
    gl::BindImageTexture(0, heads_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
}

void FragmentLists::beginSlab() const {
    const uint32_t zero = 0;
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, nodes_);
    gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), &zero);
    gl::ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
}

void FragmentLists::resolveSlab() const {
    gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl::MemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    resolve_.use();
    gl::Disable(GL_DEPTH_TEST);
    gl::DrawArrays(GL_TRIANGLES, 0, 3);
    gl::Enable(GL_DEPTH_TEST);
    gl::MemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
}

void FragmentLists::readCounters() {
    gl::MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, nodes_);
    gl::GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(header_), header_);
}

// A slab that dropped k fragments needed its capacity plus k nodes, and k is
// at most the frame's total, so capacity + total holds every slab; twice the
// layers where a pixel had more.
bool FragmentLists::grow(const RenderSettings& settings) {
    const size_t pixels = static_cast<size_t>(settings.width) * settings.height;
    const size_t needed = capacity_ + header_[kDroppedNodes];
    const size_t budget = (needed + pixels - 1) / pixels;
    GLint largestBlock = 0;
    gl::GetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &largestBlock);
    if (kListHeaderBytes + kListNodeBytes * pixels * budget > static_cast<size_t>(largestBlock)) return false;
    const int layers = header_[kOverflowedPixels] ? 2 * layers_ : layers_;
    if (layers > kMostLayers) return false;
    budget_ = static_cast<int>(budget);
    if (layers != layers_) {
        resolve_ = resolveProgramFor(layers);
        layers_ = layers;
    }
    return true;
}

}  // namespace dovetail
