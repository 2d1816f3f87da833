#pragma once
// Occlusion queries (GL_SAMPLES_PASSED) for the fragment counts of FrameStats:
// the samples that passed every test of the draws made between begin and end,
// the fragment shader's discards excluded.
#include <array>
#include <cstdint>

#include "render/gl_functions.h"

namespace dovetail {

class FragmentQueries {
public:
    // ProxyCovered, BoundCovered: the slices drawn and the bound's, without a shader (frame_slices.h).
    enum Kind { SlicesShaded, SlicesInAll, PolygonsShaded, PolygonsInAll, ProxyCovered, BoundCovered, kKinds };

    FragmentQueries();
    ~FragmentQueries();
    FragmentQueries(const FragmentQueries&) = delete;
    FragmentQueries& operator=(const FragmentQueries&) = delete;

    // One query at a time (GL allows one of its target active).
    void begin(Kind kind) const { gl::BeginQuery(GL_SAMPLES_PASSED, queries_[kind]); }
    void end() const { gl::EndQuery(GL_SAMPLES_PASSED); }
    // Waits for every query, each begun and ended once since the last read.
    std::array<uint64_t, kKinds> results() const;

private:
    GLuint queries_[kKinds] = {};
};

}  // namespace dovetail
