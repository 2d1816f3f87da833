#include "planning/slice_image.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dovetail {
namespace {

glm::dvec3 worldDirection(const glm::dmat4& patientToWorld, const glm::dvec3& patient) {
    return glm::dmat3(patientToWorld) * patient;
}

// Unit, orthogonal axes from two directions (the scene's transform may scale).
SliceAxes orthonormal(const glm::dvec3& right, const glm::dvec3& down) {
    SliceAxes axes;
    axes.right = glm::normalize(right);
    axes.down = glm::normalize(down - glm::dot(down, axes.right) * axes.right);
    return axes;
}

}  // namespace

const char* sliceOrientationName(SliceOrientation orientation) {
    switch (orientation) {
        case SliceOrientation::Axial: return "axial";
        case SliceOrientation::Coronal: return "coronal";
        case SliceOrientation::Sagittal: return "sagittal";
    }
    return "?";
}

SliceAxes patientSliceAxes(SliceOrientation orientation, const glm::dmat4& patientToWorld) {
    // LPS: +x the patient's left, +y posterior, +z superior.
    const glm::dvec3 left(1, 0, 0), posterior(0, 1, 0), inferior(0, 0, -1);
    glm::dvec3 right = left, down = posterior;
    if (orientation == SliceOrientation::Coronal) down = inferior;
    if (orientation == SliceOrientation::Sagittal) right = posterior, down = inferior;
    return orthonormal(worldDirection(patientToWorld, right), worldDirection(patientToWorld, down));
}

SliceAxes obliqueSliceAxes(const glm::dvec3& normal, const glm::dmat4& patientToWorld) {
    const glm::dvec3 n = glm::normalize(normal);
    glm::dvec3 down = -glm::normalize(worldDirection(patientToWorld, {0, 0, 1}));
    // Within 30 degrees of head to foot the projection of superior is too
    // short to be steady: anterior (-y) up instead, as in the axial view.
    if (std::abs(glm::dot(down, n)) > std::cos(glm::radians(30.0)))
        down = glm::normalize(worldDirection(patientToWorld, {0, 1, 0}));
    down = glm::normalize(down - glm::dot(down, n) * n);
    return SliceAxes{glm::cross(down, n), down};  // right x down = n
}

glm::dvec3 SliceFrame::world(const glm::dvec2& pixel) const {
    const glm::dvec2 fromCentre = (pixel - 0.5 * glm::dvec2(width, height)) * millimetresPerPixel;
    return centre + fromCentre.x * axes.right + fromCentre.y * axes.down;
}

glm::dvec2 SliceFrame::pixel(const glm::dvec3& point, double* depth) const {
    const glm::dvec3 offset = point - centre;
    if (depth) *depth = glm::dot(offset, axes.normal());
    return 0.5 * glm::dvec2(width, height) +
           glm::dvec2(glm::dot(offset, axes.right), glm::dot(offset, axes.down)) / millimetresPerPixel;
}

SliceFrame sliceFrame(const SliceAxes& axes, const glm::dvec3& through, const glm::dvec3& viewCentre,
                      double fieldMillimetres, int width, int height) {
    SliceFrame frame;
    frame.axes = axes;
    frame.width = std::max(1, width);
    frame.height = std::max(1, height);
    const glm::dvec3 n = axes.normal();
    frame.centre = viewCentre + glm::dot(through - viewCentre, n) * n;
    frame.millimetresPerPixel = std::max(fieldMillimetres, 1e-6) / std::min(frame.width, frame.height);
    return frame;
}

double volumeDiagonal(const Volume& volume) {
    std::array<glm::dvec3, 8> corners = volume.worldCorners();
    return glm::length(corners[7] - corners[0]);
}

double volumeField(const Volume& volume, const SliceAxes& axes) {
    glm::dvec2 low(std::numeric_limits<double>::infinity()), high(-std::numeric_limits<double>::infinity());
    for (const glm::dvec3& corner : volume.worldCorners()) {
        glm::dvec2 along(glm::dot(corner, axes.right), glm::dot(corner, axes.down));
        low = glm::min(low, along);
        high = glm::max(high, along);
    }
    return std::max(high.x - low.x, high.y - low.y);
}

glm::dvec3 volumeCentre(const Volume& volume) {
    std::array<glm::dvec3, 8> corners = volume.worldCorners();
    return 0.5 * (corners[0] + corners[7]);
}

SliceShading defaultWindow(const Volume& volume) {
    SliceShading shading;
    if (volume.windowWidth > 0.0) {
        shading.windowCenter = volume.windowCenter;
        shading.windowWidth = volume.windowWidth;
    } else {
        glm::dvec2 range = volume.scalarRange();
        shading.windowCenter = 0.5 * (range.x + range.y);
        // A constant volume shows mid-grey (a width of 1 around its value).
        shading.windowWidth = range.y > range.x ? range.y - range.x : 1.0;
    }
    return shading;
}

Image sliceImage(const Volume& volume, const SliceFrame& frame, const SliceShading& shading) {
    Image image(frame.width, frame.height);
    if (volume.dims.x < 1 || volume.dims.y < 1 || volume.dims.z < 1) return image;
    const glm::dmat4 worldToIndex = glm::inverse(volume.indexToWorld());
    // Index coordinates are affine in the pixel: step them instead of
    // transforming each pixel's world point.
    const glm::dvec3 origin = glm::dvec3(worldToIndex * glm::dvec4(frame.world({0.5, 0.5}), 1.0));
    const glm::dvec3 stepRight = glm::dmat3(worldToIndex) * (frame.axes.right * frame.millimetresPerPixel);
    const glm::dvec3 stepDown = glm::dmat3(worldToIndex) * (frame.axes.down * frame.millimetresPerPixel);
    const double low = shading.windowCenter - 0.5 * shading.windowWidth;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            bool inside = false;
            const double value = volume.sampleIndex(origin + double(x) * stepRight + double(y) * stepDown, inside);
            if (!inside) continue;
            glm::dvec3 colour;
            if (shading.mode == SliceShading::Mode::TransferFunction) {
                glm::dvec4 rgba = volume.transfer.evaluate(value);
                colour = glm::dvec3(rgba) * rgba.a;
            } else {
                colour = glm::dvec3(std::clamp((value - low) / shading.windowWidth, 0.0, 1.0));
            }
            image.at(x, y) = glm::vec4(glm::vec3(colour), 1.0f);
        }
    return image;
}

}  // namespace dovetail
