// Camera moves, framing, the standard views and the orientation marker
// (ui/camera_orbit.h, ui/standard_views.h). The views are checked on rendered
// images of a phantom whose landmarks are placed by anatomy, in LPS.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "render/reference/reference_renderer.h"
#include "scene/transform.h"
#include "ui/camera_orbit.h"
#include "ui/screen_view.h"
#include "ui/standard_views.h"

namespace dovetail {
namespace {

constexpr double kTolerance = 1e-9;  // double rounding of O(1e3) mm: ~1e-12

Camera obliqueCamera(Projection projection) {
    Camera camera;
    camera.eye = {240.0, -310.0, 180.0};
    camera.center = {15.0, 20.0, -30.0};
    camera.up = {0.0, 0.0, 1.0};
    camera.projection = projection;
    camera.fovDegrees = 35.0;
    camera.orthoHeight = 150.0;
    return camera;
}

// A point at the centre's depth follows the cursor exactly.
TEST(CameraViews, PanKeepsThePointUnderTheCursor) {
    const int width = 640, height = 400;
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera = obliqueCamera(projection);
        EyeFrame frame = eyeFrame(camera);
        glm::dvec3 point = camera.center + frame.right * 30.0 - frame.up * 12.0;  // at the centre's depth
        glm::dvec2 before = projectToPixel(camera, width, height, point).pixel;
        glm::dvec3 forward = camera.viewDirection();
        panCamera(camera, height, 37.0, -22.0);
        glm::dvec2 after = projectToPixel(camera, width, height, point).pixel;
        EXPECT_NEAR(after.x - before.x, 37.0, kTolerance);
        EXPECT_NEAR(after.y - before.y, -22.0, kTolerance);
        EXPECT_LT(glm::length(camera.viewDirection() - forward), kTolerance);  // panning does not turn
    }
}

// A volume in LPS, placed obliquely in the world, its voxels stored as NIfTI's
// RAS (the reader's index-to-local flips x and y): a 96 mm "head" with bright
// landmarks 40 mm from its centre at the patient's left, front and top.
enum class Landmark { LeftEar, Nose, Crown };

Scene phantom(Landmark landmark) {
    Scene scene;
    Volume volume;
    volume.dims = {24, 24, 24};
    volume.indexToLocal = glm::translate(glm::dmat4(1.0), {92.0, 92.0, 0.0}) * glm::scale(glm::dmat4(1.0), {-4.0, -4.0, 4.0});
    volume.transform = composeTransform({300.0, -50.0, 1000.0}, {20.0, -30.0, 50.0}, glm::dvec3(1.0));
    volume.voxels.allocate(ScalarType::Float32, 24 * 24 * 24);
    const glm::dvec3 centre(46.0, 46.0, 46.0);
    // LPS: +x the patient's left, -y anterior, +z superior.
    glm::dvec3 offset = landmark == Landmark::LeftEar ? glm::dvec3(40, 0, 0)
                        : landmark == Landmark::Nose  ? glm::dvec3(0, -40, 0)
                                                      : glm::dvec3(0, 0, 40);
    glm::ivec3 index(glm::round(glm::dvec3(glm::inverse(volume.indexToLocal) * glm::dvec4(centre + offset, 1.0))));
    for (int z = -1; z <= 1; ++z)
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x) {
                glm::ivec3 at = index + glm::ivec3(x, y, z);
                volume.voxels.set<float>((size_t(at.z) * 24 + at.y) * 24 + at.x, 1.0f);
            }
    volume.transfer.points = {{0.0, {0.0, 0.0, 0.0, 0.0}}, {1.0, {1.0, 1.0, 1.0, 0.5}}};
    scene.volumes.push_back(std::move(volume));
    scene.render.width = scene.render.height = 48;
    scene.render.slices = 96;
    scene.camera.fovDegrees = 30.0;
    return scene;
}

// The brightness-weighted centre of the rendered landmark, from the image's centre, in pixels.
glm::dvec2 landmarkOnImage(const Scene& scene) {
    ReferenceOptions options;
    options.mode = ReferenceMode::Slab;
    Image image = renderReference(scene, options);
    glm::dvec2 sum(0.0);
    double weight = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            double w = image.at(x, y).r;
            sum += w * glm::dvec2(x + 0.5, y + 0.5);
            weight += w;
        }
    EXPECT_GT(weight, 1.0) << "the landmark is not in the image";
    return sum / weight - glm::dvec2(0.5 * image.width, 0.5 * image.height);
}

// Where each landmark must appear, by anatomy: x, y: -1 the image's left or
// top, +1 its right or bottom, 0 the centre (on the line of sight); z: +1
// nearer the eye than the head's centre, -1 farther, 0 as near.
struct Expected {
    int x, y, z;
};
const std::map<StandardView, std::map<Landmark, Expected>> kAnatomy = {
    // Facing the patient: their left on the viewer's right (as radiology shows a coronal image).
    {StandardView::Anterior, {{Landmark::LeftEar, {+1, 0, 0}}, {Landmark::Nose, {0, 0, +1}}, {Landmark::Crown, {0, -1, 0}}}},
    {StandardView::Posterior, {{Landmark::LeftEar, {-1, 0, 0}}, {Landmark::Nose, {0, 0, -1}}, {Landmark::Crown, {0, -1, 0}}}},
    // From the patient's left side the face is on the image's left.
    {StandardView::Left, {{Landmark::LeftEar, {0, 0, +1}}, {Landmark::Nose, {-1, 0, 0}}, {Landmark::Crown, {0, -1, 0}}}},
    {StandardView::Right, {{Landmark::LeftEar, {0, 0, -1}}, {Landmark::Nose, {+1, 0, 0}}, {Landmark::Crown, {0, -1, 0}}}},
    // From above, face up: the patient's left on the image's left.
    {StandardView::Superior, {{Landmark::LeftEar, {-1, 0, 0}}, {Landmark::Nose, {0, -1, 0}}, {Landmark::Crown, {0, 0, +1}}}},
    // From the feet, face up: the patient's left on the right (as radiology shows an axial image).
    {StandardView::Inferior, {{Landmark::LeftEar, {+1, 0, 0}}, {Landmark::Nose, {0, -1, 0}}, {Landmark::Crown, {0, 0, -1}}}},
};

const char* viewName(StandardView view) {
    const char* names[] = {"anterior", "posterior", "left", "right", "superior", "inferior"};
    return names[static_cast<int>(view)];
}

// The landmarks sit 40 mm from the centre, some 10 pixels off at this framing;
// on the line of sight they are within a voxel's rounding (2 mm, under a pixel).
void expectSide(double offset, int side, const std::string& what) {
    if (side == 0) EXPECT_LT(std::abs(offset), 1.5) << what;
    else EXPECT_GT(offset * side, 5.0) << what;
}

TEST(CameraViews, StandardViewsShowTheAnatomyWhereItBelongs) {
    for (const auto& [view, landmarks] : kAnatomy)
        for (const auto& [landmark, expected] : landmarks) {
            Scene scene = phantom(landmark);
            setStandardView(scene.camera, scene, view, scene.render.width, scene.render.height);
            glm::dvec2 at = landmarkOnImage(scene);
            std::string what = std::string(viewName(view)) + " view, landmark " + std::to_string(int(landmark));
            expectSide(at.x, expected.x, what + " x");
            expectSide(at.y, expected.y, what + " y");
            // Depth of the landmark's voxels (through the volume's own index-to-world) against the head's centre.
            const Volume& volume = scene.volumes[0];
            glm::dvec3 landmarkSum(0.0), centreSum(0.0);
            int count = 0;
            for (int z = 0; z < 24; ++z)
                for (int y = 0; y < 24; ++y)
                    for (int x = 0; x < 24; ++x) {
                        glm::dvec3 world(volume.indexToWorld() * glm::dvec4(x, y, z, 1.0));
                        centreSum += world / (24.0 * 24.0 * 24.0);
                        if (volume.voxel(x, y, z) > 0.0) landmarkSum += world, ++count;
                    }
            EyeFrame eye = eyeFrame(scene.camera);
            double nearer = eye.depth(centreSum) - eye.depth(landmarkSum / double(count));
            expectSide(nearer / 4.0, expected.z, what + " depth (in 4 mm, near a pixel here)");
        }
}

// The marker's letters point where the landmarks were rendered.
TEST(CameraViews, OrientationMarkerPointsAtTheAnatomy) {
    const std::map<Landmark, char> letter = {{Landmark::LeftEar, 'L'}, {Landmark::Nose, 'A'}, {Landmark::Crown, 'S'}};
    Scene scene = phantom(Landmark::Nose);
    for (const auto& [view, landmarks] : kAnatomy) {
        setStandardView(scene.camera, scene, view, 48, 48);
        auto marker = orientationMarker(scene.camera, scenePatientFrame(scene));
        for (const auto& [landmark, expected] : landmarks) {
            const OrientationLetter* found = nullptr;
            for (const OrientationLetter& l : marker)
                if (l.letter == letter.at(landmark)) found = &l;
            ASSERT_NE(found, nullptr);
            std::string what = std::string(viewName(view)) + " " + found->letter;
            // Standard views look along patient axes: each letter is across the screen or along the sight.
            if (expected.x == 0 && expected.y == 0) {
                EXPECT_NEAR(glm::length(found->screen), 0.0, kTolerance) << what;
                EXPECT_NEAR(found->towardViewer, expected.z, kTolerance) << what;
            } else {
                EXPECT_NEAR(found->screen.x, expected.x, kTolerance) << what;
                EXPECT_NEAR(found->screen.y, expected.y, kTolerance) << what;
            }
        }
        // Opposite letters point opposite ways.
        for (int i = 0; i < 6; i += 2) EXPECT_LT(glm::length(marker[i].screen + marker[i + 1].screen), kTolerance);
    }
}

TEST(CameraViews, WithoutAVolumeTheWorldIsThePatientFrame) {
    Scene scene;
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 10}};
    scene.meshes.push_back(mesh);
    setStandardView(scene.camera, scene, StandardView::Anterior, 100, 100);
    EXPECT_LT(glm::length(scene.camera.viewDirection() - glm::dvec3(0, 1, 0)), kTolerance);
    EXPECT_LT(glm::length(eyeFrame(scene.camera).up - glm::dvec3(0, 0, 1)), kTolerance);
}

// The sphere through the scene's farthest corner, 5% larger, just fits the image's shorter side.
TEST(CameraViews, FrameSceneShowsTheWholeScene) {
    Scene scene = phantom(Landmark::Nose);
    Mesh mesh;  // a mesh away from the volume widens the sphere
    mesh.positions = {{0, 0, 0}, {20, 0, 0}, {0, 20, 5}};
    mesh.transform = glm::translate(glm::dmat4(1.0), {450.0, 60.0, 1100.0});
    scene.meshes.push_back(mesh);
    std::vector<glm::dvec3> corners;
    for (const glm::dvec3& corner : scene.volumes[0].worldCorners()) corners.push_back(corner);
    for (int i = 0; i < 8; ++i)
        corners.push_back(glm::dvec3(mesh.transform * glm::dvec4((i & 1) ? 20 : 0, (i & 2) ? 20 : 0, (i & 4) ? 5 : 0, 1.0)));
    for (Projection projection : {Projection::Perspective, Projection::Orthographic})
        for (auto [width, height] : {std::pair{640, 360}, std::pair{300, 500}}) {
            Camera camera = obliqueCamera(projection);
            glm::dvec3 forward = camera.viewDirection();
            frameScene(camera, scene, width, height);
            EXPECT_LT(glm::length(camera.viewDirection() - forward), kTolerance);
            double radius = 0.0;
            for (const glm::dvec3& corner : corners) radius = std::max(radius, glm::length(corner - camera.center));
            radius *= 1.05;
            ScreenView view{camera, width, height};
            double shorter = std::min(width, height);
            if (projection == Projection::Perspective) {
                // Seen from the eye, the sphere's tangents make half the shorter side's field of view.
                double distance = glm::length(camera.eye - camera.center);
                double halfAngle = std::asin(radius / distance);
                double halfVertical = glm::radians(camera.fovDegrees) / 2.0;
                double halfShorter = width < height ? std::atan(std::tan(halfVertical) * width / height) : halfVertical;
                EXPECT_NEAR(halfAngle, halfShorter, kTolerance);
            } else {
                EXPECT_NEAR(camera.orthoHeight / height * shorter, 2.0 * radius, kTolerance);
            }
            // Every corner of the scene is in the image.
            for (const glm::dvec3& corner : corners) {
                PixelPoint p = view.project(corner);
                EXPECT_GT(p.depth, 0.0);
                EXPECT_GE(p.pixel.x, 0.0);
                EXPECT_LE(p.pixel.x, width);
                EXPECT_GE(p.pixel.y, 0.0);
                EXPECT_LE(p.pixel.y, height);
            }
        }
}

// One turned volume: the sphere is the volume's own, half its diagonal (not its world box's).
TEST(CameraViews, SceneSphereOfATurnedVolumeIsItsOwn) {
    Scene scene = phantom(Landmark::Nose);
    glm::dvec3 centre;
    double radius;
    ASSERT_TRUE(sceneSphere(scene, centre, radius));
    EXPECT_NEAR(radius, 0.5 * 96.0 * std::sqrt(3.0), kTolerance);
    glm::dvec3 volumeCentre(scene.volumes[0].indexToWorld() * glm::dvec4(11.5, 11.5, 11.5, 1.0));
    EXPECT_LT(glm::length(centre - volumeCentre), kTolerance);
}

TEST(CameraViews, ResetIsTheAnteriorViewFramed) {
    Scene scene = phantom(Landmark::Nose);
    Camera reset = obliqueCamera(Projection::Perspective), anterior = reset;
    resetCamera(reset, scene, 200, 100);
    setStandardView(anterior, scene, StandardView::Anterior, 200, 100);
    EXPECT_LT(glm::length(reset.eye - anterior.eye), kTolerance);
    EXPECT_LT(glm::length(reset.up - anterior.up), kTolerance);
    // Looking from the front: along the patient's +y (posterior).
    EXPECT_LT(glm::length(reset.viewDirection() - scenePatientFrame(scene).axis(1)), kTolerance);
}

}  // namespace
}  // namespace dovetail
