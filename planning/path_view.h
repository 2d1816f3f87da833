#pragma once
// Seeing a scalpel's path: the slice through the blade's tip perpendicular to
// the path (planning/slice_image.h's oblique axes), the structure the profile
// measures shown in it, and the 3D camera looking along the path.
#include <glm/glm.hpp>

#include "planning/slice_image.h"
#include "scene/camera.h"
#include "scene/planning_setups.h"
#include "scene/volume.h"

namespace dovetail {

// The unit direction from the entry to the target.
glm::dvec3 pathDirection(const ScalpelPath& path);
// The blade's tip at `depth` mm along the path.
glm::dvec3 pathPoint(const ScalpelPath& path, double depth);

// The frame of the slice through the tip at the path's depth, perpendicular
// to the path, `fieldMillimetres` across the image's smaller side and
// centred on the tip. The image's up is the patient's superior as far as the
// plane allows (obliqueSliceAxes in the patient frame `patientToWorld`).
SliceFrame pathSliceFrame(const ScalpelPath& path, const glm::dmat4& patientToWorld, double fieldMillimetres,
                          int width, int height);

// Tints the pixels of `image` (a slice of `frame`) where `structure`'s
// trilinear sample is at or above `threshold`: rgb mixed toward `colour` by
// `strength`, alpha 1. Returns how many pixels it tinted.
size_t tintStructure(Image& image, const Volume& structure, const SliceFrame& frame, double threshold,
                     const glm::vec3& colour, float strength);

// A camera looking along the path: its eye on the line behind the entry as
// far from the target as `current`'s eye is from its centre (at least twice
// the path's length), its centre the target, its up the patient's superior
// made perpendicular (anterior when the path runs head to foot), its
// projection and field kept.
Camera cameraAlongPath(const ScalpelPath& path, const Camera& current, const glm::dmat4& patientToWorld);

}  // namespace dovetail
