#include "planning/path_view.h"

#include <algorithm>

namespace dovetail {

glm::dvec3 pathDirection(const ScalpelPath& path) { return glm::normalize(path.target - path.entry); }

glm::dvec3 pathPoint(const ScalpelPath& path, double depth) { return path.entry + depth * pathDirection(path); }

SliceFrame pathSliceFrame(const ScalpelPath& path, const glm::dmat4& patientToWorld, double fieldMillimetres,
                          int width, int height) {
    const glm::dvec3 tip = pathPoint(path, path.depth);
    return sliceFrame(obliqueSliceAxes(pathDirection(path), patientToWorld), tip, tip, fieldMillimetres, width, height);
}

size_t tintStructure(Image& image, const Volume& structure, const SliceFrame& frame, double threshold,
                     const glm::vec3& colour, float strength) {
    // The structure's own samples through sliceImage: a window of no width at
    // the threshold makes white exactly where the sample is at or above it.
    SliceShading edge;
    edge.windowCenter = threshold;
    edge.windowWidth = 1e-9;
    const Image mask = sliceImage(structure, frame, edge);
    size_t tinted = 0;
    for (size_t i = 0; i < image.pixels.size() && i < mask.pixels.size(); ++i) {
        if (!(mask.pixels[i].a > 0.0f && mask.pixels[i].r >= 0.5f)) continue;
        glm::vec4& pixel = image.pixels[i];
        pixel = glm::vec4(glm::mix(glm::vec3(pixel), colour, strength), 1.0f);
        ++tinted;
    }
    return tinted;
}

Camera cameraAlongPath(const ScalpelPath& path, const Camera& current, const glm::dmat4& patientToWorld) {
    const glm::dvec3 along = pathDirection(path);
    const double length = glm::length(path.target - path.entry);
    const double distance = std::max(glm::length(current.eye - current.center), 2.0 * length);
    Camera camera = current;
    camera.center = path.target;
    camera.eye = path.target - distance * along;
    // The oblique slice's up is the image's -down: the same up here, so the
    // 3D view and the slice perpendicular to the path turn alike.
    camera.up = -obliqueSliceAxes(along, patientToWorld).down;
    return camera;
}

}  // namespace dovetail
