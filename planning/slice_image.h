#pragma once
// Slices through volumes for the planning views: the three patient planes and
// oblique ones (the view perpendicular to a scalpel's path), resampled on the
// CPU, with the mapping between image pixels and world points that the
// cursor and the meshes' outlines use.
//
// Display convention (radiological, as DICOM viewers show them; LPS patient
// axes, docs/medical-data.md):
//   axial:    viewed from the feet: patient left on the image right, anterior up;
//   coronal:  viewed from the front: patient left on the image right, superior up;
//   sagittal: viewed from the patient's left: anterior on the image left, superior up.
#include <glm/glm.hpp>

#include "geometry/mesh_cross_section.h"
#include "scene/image.h"
#include "scene/volume.h"

namespace dovetail {

enum class SliceOrientation { Axial, Coronal, Sagittal };

const char* sliceOrientationName(SliceOrientation orientation);

// The image's axes in world space: unit, orthogonal; `right` runs along the
// columns, `down` along the rows; the normal right x down points into the
// screen (the viewer looks along it: superior for the axial view).
struct SliceAxes {
    glm::dvec3 right{1, 0, 0}, down{0, 1, 0};
    glm::dvec3 normal() const { return glm::cross(right, down); }
};

// A patient plane of a volume whose patient (LPS) frame is placed in the world
// by `patientToWorld` (Volume::transform: readers put the voxels in LPS, the
// scene places them).
SliceAxes patientSliceAxes(SliceOrientation orientation, const glm::dmat4& patientToWorld);

// The plane perpendicular to `normal` (a world direction): superior up as far
// as the plane allows (the patient's +z projected on it), else anterior up
// when the normal runs head to foot.
SliceAxes obliqueSliceAxes(const glm::dvec3& normal, const glm::dmat4& patientToWorld);

// A slice's place: the plane through `through`, the image centred on `centre`
// (a world point on the plane), `millimetresPerPixel` square pixels. Pixel
// coordinates count from the image's top-left corner: pixel (i, j) covers
// [i, i + 1) x [j, j + 1), its centre at (i + 0.5, j + 0.5), as ImGui counts.
struct SliceFrame {
    SliceAxes axes;
    glm::dvec3 centre{0.0};
    int width = 1, height = 1;
    double millimetresPerPixel = 1.0;

    glm::dvec3 world(const glm::dvec2& pixel) const;
    // The point's foot on the plane, in pixels; `depth` (optional) its signed
    // distance from the plane along the normal.
    glm::dvec2 pixel(const glm::dvec3& world, double* depth = nullptr) const;
    CutPlane plane() const { return CutPlane{centre, axes.normal()}; }
};

// The frame through `through` centred on the foot of `viewCentre`, wide enough
// that a field of `fieldMillimetres` fits the image's smaller side.
SliceFrame sliceFrame(const SliceAxes& axes, const glm::dvec3& through, const glm::dvec3& viewCentre,
                      double fieldMillimetres, int width, int height);

// The field that shows every voxel of the volume in any plane: its diagonal.
double volumeDiagonal(const Volume& volume);
// The field that shows the volume's box in planes of these axes: its widest
// extent along the image's right or down.
double volumeField(const Volume& volume, const SliceAxes& axes);
glm::dvec3 volumeCentre(const Volume& volume);

// How sampled scalars become display values.
struct SliceShading {
    enum class Mode { Window, TransferFunction } mode = Mode::Window;
    double windowCenter = 0.0, windowWidth = 1.0;  // grey = (v - (centre - width / 2)) / width, clamped
};

// The file's window, else the scalar range (a constant volume: mid-grey).
SliceShading defaultWindow(const Volume& volume);

// Trilinear samples of `volume` at every pixel centre (Volume::sampleIndex);
// display values (not linear light) in rgb, alpha 1 inside the volume and 0
// outside. The transfer function shows each scalar's colour over black as a
// layer of its unit distance does: rgb times opacity.
Image sliceImage(const Volume& volume, const SliceFrame& frame, const SliceShading& shading);

}  // namespace dovetail
