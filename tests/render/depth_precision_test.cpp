// Depth order with the eye inside a volume: the near plane is then fitted to
// a tiny fraction of the far one (frame_view.cpp), which a conventional
// depth buffer resolves only to millimetres at a metre. Three quads 0.1 mm
// apart (a translucent one in front of an opaque one, another translucent one
// behind it) must keep their order on every pixel, at every depth.
//
// Closed form: the medium is fully transparent, so a pixel is the front quad
// over the opaque one, a T + (1 - a) O; the quad behind must not show. What
// may differ is float rounding of two blends (1e-5); a lost order costs at
// least a |T - O| / 2 = 0.15 on some channel.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

constexpr double kCube = 2400.0;       // the volume around the eye, mm
constexpr double kGap = 0.1;           // between the quads, mm
const glm::vec4 kFront(0.2f, 0.9f, 0.3f, 0.5f), kOpaque(0.8f, 0.1f, 0.1f, 1.0f), kBehind(0.1f, 0.2f, 0.9f, 0.5f);

// A fully transparent volume 2.4 m wide with the eye at its centre.
Scene eyeInsideScene() {
    Scene scene;
    Volume volume;
    volume.name = "air";
    ProceduralVolume description;
    description.dims = glm::ivec3(16);
    description.spacing = glm::dvec3(kCube / 16);
    generateVolume(description, volume);
    volume.transfer.points = {{0.0, glm::dvec4(1.0, 1.0, 1.0, 0.0)}, {1.0, glm::dvec4(1.0, 1.0, 1.0, 0.0)}};
    scene.volumes.push_back(volume);
    const double centre = kCube / 2;
    scene.camera.eye = {centre, centre, centre};
    scene.camera.center = {centre, centre, 0.0};
    scene.camera.fovDegrees = 45.0;
    scene.render.width = scene.render.height = 48;
    scene.render.slices = 256;
    return scene;
}

// A quad facing the eye at `depth`, turned by `tilt` degrees about x around
// the point on the view axis at `axisDepth`; three times as wide as that
// depth, so that it fills the view (45 degrees) and, turned by 30 degrees,
// stays in front of the eye.
Mesh quadAt(double depth, double axisDepth, double tilt, const glm::vec4& color) {
    Mesh mesh;
    ProceduralMesh description;
    description.size = glm::dvec3(3.0 * axisDepth, 3.0 * axisDepth, 0.0);
    generateMesh(description, mesh);
    const double centre = kCube / 2;
    glm::dmat4 aroundAxis = glm::translate(glm::dmat4(1.0), glm::dvec3(centre, centre, centre - axisDepth));
    glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(tilt), glm::dvec3(1.0, 0.0, 0.0));
    glm::dmat4 offset = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, axisDepth - depth));
    mesh.transform = aroundAxis * turn * offset;
    mesh.color = color;
    mesh.lit = false;
    return mesh;
}

}  // namespace

TEST(DepthPrecision, QuadsATenthOfAMillimetreApartKeepTheirOrderWithTheEyeInside) {
    const glm::dvec3 front(kFront), opaque(kOpaque);
    const glm::dvec3 expected = double(kFront.a) * front + (1.0 - kFront.a) * opaque;
    const IntraSlabOrder orders[] = {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive,
                                     IntraSlabOrder::PerPixel};
    for (double depth : {30.0, 300.0, 1000.0})
        for (double tilt : {0.0, 30.0})
            for (IntraSlabOrder order : orders)
                for (int msaa : {1, 4}) {
                    if (order == IntraSlabOrder::PerPixel && msaa > 1) continue;
                    Scene scene = eyeInsideScene();
                    scene.render.intraSlabOrder = order;
                    scene.render.msaa = msaa;
                    // Along the quads' normal: the opaque one in the middle.
                    scene.meshes = {quadAt(depth - kGap, depth, tilt, kFront), quadAt(depth, depth, tilt, kOpaque),
                                    quadAt(depth + kGap, depth, tilt, kBehind)};
                    Image image = render(scene);
                    int wrong = 0;
                    for (const glm::vec4& p : image.pixels)
                        for (int c = 0; c < 3; ++c)
                            if (std::abs(p[c] - expected[c]) > 1e-4) {
                                ++wrong;
                                break;
                            }
                    EXPECT_EQ(wrong, 0) << "depth " << depth << " mm, tilt " << tilt << ", order "
                                        << intraSlabOrderName(order) << ", msaa " << msaa;
                }
}
