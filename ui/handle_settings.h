#pragma once
// What the user chose for the handles of the selected mesh: the frame of
// their axes, the pivot and snapping; and the frames that follow from it for
// the handles and for the pose the panel shows (GL-free; tests/ui/handle_settings_test.cpp).
#include <cstddef>
#include <string>

#include "scene/scene.h"
#include "ui/axis_frames.h"
#include "ui/handle_drag.h"

namespace dovetail {

struct HandleSettings {
    FrameChoice frame = FrameChoice::World;
    size_t volume = 0;         // whose patient frame, for FrameChoice::VolumePatient
    bool typedPivot = false;   // false: the mesh's centre
    glm::dvec3 pivot{0.0};     // world mm, when typedPivot
    Snapping snapping;
};

// The axes of the chosen frame (a volume's patient frame falls back to the
// world's when the scene has no such volume), with the pivot as origin.
AxisFrame handleFrame(const Scene& scene, const Mesh& mesh, const HandleSettings& settings);

// The frame the panel shows and takes the absolute pose in: the chosen one,
// except that for mesh-local axes it is the world (a mesh's pose in its own
// frame is always zero).
AxisFrame poseFrame(const Scene& scene, const HandleSettings& settings);
// Its name for the panel: "world", "patient (LPS) of 'head CT'".
std::string poseFrameName(const Scene& scene, const HandleSettings& settings);

}  // namespace dovetail
