// The ray through a pixel and its inverse (scene/view_ray.h), checked against
// the GL renderer's own matrices (render/frame_view.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/constants.hpp>

#include "render/frame_view.h"
#include "scene/view_ray.h"

namespace dovetail {
namespace {

// Coordinates here are up to 1e3 mm and pass through some ten operations:
// double rounding leaves ~1e-12 mm; 1e-9 (mm or pixels) is far above it and far
// below any mistake of convention (a pixel, half a pixel, a sign).
constexpr double kTolerance = 1e-9;

Camera perspectiveCamera() {
    Camera camera;
    camera.eye = {310.0, -420.0, 250.0};
    camera.center = {20.0, 35.0, -10.0};
    camera.up = {0.1, 0.2, 1.0};  // not perpendicular to the view: eyeFrame makes it so
    camera.fovDegrees = 37.0;
    return camera;
}

Camera orthographicCamera() {
    Camera camera = perspectiveCamera();
    camera.projection = Projection::Orthographic;
    camera.orthoHeight = 240.0;
    return camera;
}

double distanceToRay(const Ray& ray, const glm::dvec3& point) {
    return glm::length(glm::cross(point - ray.origin, ray.direction));
}

TEST(ViewRay, ProjectThenRayPassesThroughThePoint) {
    const int width = 640, height = 360;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-150.0, 150.0);
    for (const Camera& camera : {perspectiveCamera(), orthographicCamera()}) {
        for (int i = 0; i < 200; ++i) {
            glm::dvec3 point = camera.center + glm::dvec3(coordinate(random), coordinate(random), coordinate(random));
            PixelPoint projected = projectToPixel(camera, width, height, point);
            ASSERT_GT(projected.depth, 0.0);
            Ray ray = pixelRay(camera, width, height, projected.pixel.x, projected.pixel.y);
            EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-15 * 10);
            EXPECT_LT(distanceToRay(ray, point), kTolerance);
            EXPECT_GT(glm::dot(point - ray.origin, ray.direction), 0.0);  // ahead, not behind
        }
    }
}

TEST(ViewRay, RayThenProjectLandsOnThePixel) {
    const int width = 300, height = 500;
    for (const Camera& camera : {perspectiveCamera(), orthographicCamera()}) {
        for (double x : {0.0, 0.5, 123.25, 299.5, 300.0})
            for (double y : {0.0, 0.5, 250.0, 411.75, 500.0}) {
                Ray ray = pixelRay(camera, width, height, x, y);
                for (double t : {50.0, 400.0, 2000.0}) {
                    PixelPoint back = projectToPixel(camera, width, height, ray.at(t));
                    EXPECT_NEAR(back.pixel.x, x, kTolerance);
                    EXPECT_NEAR(back.pixel.y, y, kTolerance);
                }
            }
    }
}

// The pixel a world point lands on through the GL renderer's matrices: NDC from
// projection * eyeFromWorld, GL's window y (bottom up) turned to the image's
// row (top down, render_target.cpp flips on readback).
glm::dvec2 glPixel(const FrameView& view, const glm::dvec3& point) {
    glm::dvec4 clip = view.projection * view.eyeFromWorld * glm::dvec4(point, 1.0);
    glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x + 1.0) * 0.5 * view.width, (1.0 - ndc.y) * 0.5 * view.height};
}

TEST(ViewRay, MatchesTheGLRendererProjection) {
    Scene scene;  // empty: near and far do not change x and y
    const int width = 512, height = 288;
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coordinate(-100.0, 100.0);
    for (const Camera& camera : {perspectiveCamera(), orthographicCamera()}) {
        scene.camera = camera;
        FrameView view = makeFrameView(scene, width, height);
        for (int i = 0; i < 100; ++i) {
            glm::dvec3 point = camera.center + glm::dvec3(coordinate(random), coordinate(random), coordinate(random));
            glm::dvec2 expected = glPixel(view, point);
            PixelPoint projected = projectToPixel(camera, width, height, point);
            EXPECT_NEAR(projected.pixel.x, expected.x, kTolerance);
            EXPECT_NEAR(projected.pixel.y, expected.y, kTolerance);
            EXPECT_NEAR(projected.depth, view.depth(point), kTolerance);
        }
    }
}

TEST(ViewRay, PixelCoordinatesStartTopLeft) {
    Camera camera = perspectiveCamera();
    const int width = 400, height = 200;
    EyeFrame frame = eyeFrame(camera);
    // The image's centre looks along the view direction.
    Ray centre = pixelRay(camera, width, height, 200.0, 100.0);
    EXPECT_LT(glm::length(centre.direction - frame.forward), kTolerance);
    // Pixel (0, 0)'s centre is up and to the left of it.
    Ray topLeft = pixelRay(camera, width, height, 0.5, 0.5);
    EXPECT_LT(glm::dot(topLeft.direction, frame.right), 0.0);
    EXPECT_GT(glm::dot(topLeft.direction, frame.up), 0.0);
    // The top edge's middle is half the vertical field of view above the centre.
    Ray top = pixelRay(camera, width, height, 200.0, 0.0);
    double angle = std::acos(glm::dot(top.direction, frame.forward));
    EXPECT_NEAR(angle, glm::radians(0.5 * camera.fovDegrees), kTolerance);
}

TEST(ViewRay, OrthographicRaysAreParallelFromTheEyePlane) {
    Camera camera = orthographicCamera();
    const int width = 320, height = 240;
    EyeFrame frame = eyeFrame(camera);
    Ray a = pixelRay(camera, width, height, 0.0, 0.0), b = pixelRay(camera, width, height, 320.0, 240.0);
    EXPECT_LT(glm::length(a.direction - frame.forward), kTolerance);
    EXPECT_LT(glm::length(b.direction - frame.forward), kTolerance);
    EXPECT_NEAR(frame.depth(a.origin), 0.0, kTolerance);
    // Corner to corner: the visible height, and width at the image's aspect.
    glm::dvec3 across = b.origin - a.origin;
    EXPECT_NEAR(glm::dot(across, frame.up), -camera.orthoHeight, kTolerance);
    EXPECT_NEAR(glm::dot(across, frame.right), camera.orthoHeight * width / height, kTolerance);
}

// One pixel at depth D spans 2 D tan(F / 2) / H mm (perspective), orthoHeight / H (orthographic).
TEST(ViewRay, MillimetresPerPixelIsOnePixelInTheImage) {
    const int width = 640, height = 480;
    for (const Camera& camera : {perspectiveCamera(), orthographicCamera()}) {
        EyeFrame frame = eyeFrame(camera);
        for (double depth : {80.0, 520.0}) {
            double mm = millimetresPerPixel(camera, height, depth);
            double expected = camera.projection == Projection::Perspective
                                  ? 2.0 * depth * std::tan(glm::radians(camera.fovDegrees) / 2.0) / height
                                  : camera.orthoHeight / height;
            EXPECT_NEAR(mm, expected, 1e-15 * 100);
            glm::dvec3 point = frame.eye + frame.forward * depth + frame.right * 13.0 + frame.up * 7.0;
            glm::dvec2 a = projectToPixel(camera, width, height, point).pixel;
            glm::dvec2 b = projectToPixel(camera, width, height, point + frame.right * mm + frame.up * mm).pixel;
            EXPECT_NEAR(b.x - a.x, 1.0, kTolerance);
            EXPECT_NEAR(b.y - a.y, -1.0, kTolerance);  // up in the world is up the image: y falls
        }
    }
}

}  // namespace
}  // namespace dovetail
