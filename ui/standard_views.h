#pragma once
// The camera's standard views, a view that frames the scene, and the data of
// an orientation marker, GL-free (tests/ui/camera_views_test.cpp).
//
// Views are taken in the first volume's patient frame (LPS, ui/axis_frames.h;
// the world's axes when there is no volume), as a camera placed on that side
// of the patient sees them, up being superior for the four side views and
// anterior for the two axial ones:
//   anterior:  camera in front (-y) looking +y; the patient's left on the image's right
//   posterior: camera behind (+y) looking -y;  the patient's left on the left
//   left:      camera at the patient's left (+x) looking -x; anterior on the left
//   right:     camera at the patient's right (-x) looking +x; anterior on the right
//   superior:  camera above the head (+z) looking -z, anterior up; the patient's left on the left
//   inferior:  camera below the feet (-z) looking +z, anterior up; the patient's left on the right
// The anterior and inferior views therefore show the patient as radiological
// convention displays coronal and axial images (patient's left on the viewer's
// right); the others are what a camera on that side sees, never mirrored.
#include <array>
#include <vector>

#include "scene/scene.h"
#include "ui/axis_frames.h"

namespace dovetail {

enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };

// The first volume's patient frame, or the world's.
AxisFrame scenePatientFrame(const Scene& scene);

// The corners of every volume's bounds and every mesh's box, in the world.
std::vector<glm::dvec3> sceneCorners(const Scene& scene);
// A sphere around them: centred on their axis-aligned box, through the farthest
// (tight for one volume however it is turned). False: an empty scene.
bool sceneSphere(const Scene& scene, glm::dvec3& centre, double& radius);

// Keeps the camera's direction, projection and field of view; moves it so the
// scene's sphere fills the image's shorter side but 5%.
void frameScene(Camera& camera, const Scene& scene, int width, int height);

// A standard view of the scene, framed as above, keeping the projection and field of view.
void setStandardView(Camera& camera, const Scene& scene, StandardView view, int width, int height);

// Reset: the anterior view, framed.
void resetCamera(Camera& camera, const Scene& scene, int width, int height);

// Where each of the patient's directions points on screen, for a marker drawn
// as letters: `screen` in image axes (x right, y down), of length the share of
// the direction across the screen (1: in the image plane, 0: along the line of
// sight); `towardViewer` in [-1, 1] (positive: out of the screen).
struct OrientationLetter {
    char letter;  // L, R, P, A, S, I: +x, -x, +y, -y, +z, -z of LPS
    glm::dvec2 screen;
    double towardViewer;
};
std::array<OrientationLetter, 6> orientationMarker(const Camera& camera, const AxisFrame& patient);

}  // namespace dovetail
