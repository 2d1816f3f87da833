#pragma once
#include "scene/camera.h"

namespace dovetail {

// Mouse interaction: dragging turns the eye around the centre, the wheel
// moves it closer or farther.
void orbitCamera(Camera& camera, double dxPixels, double dyPixels);
void zoomCamera(Camera& camera, double wheelSteps);

}  // namespace dovetail
