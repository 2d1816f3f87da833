#pragma once
// Mouse interaction with the camera, GL-free (tests/ui/camera_views_test.cpp).
#include "scene/camera.h"

namespace dovetail {

// Dragging turns the eye around the centre.
void orbitCamera(Camera& camera, double dxPixels, double dyPixels);
// The wheel moves the eye closer to the centre or farther (orthographic: the
// visible height shrinks or grows with it).
void zoomCamera(Camera& camera, double wheelSteps);
// Panning moves the eye and the centre together in the view plane so that a
// point at the centre's depth follows the cursor: dx, dy pixels of an image
// `imageHeight` pixels high (y down), at that depth's millimetres per pixel.
void panCamera(Camera& camera, int imageHeight, double dxPixels, double dyPixels);

}  // namespace dovetail
