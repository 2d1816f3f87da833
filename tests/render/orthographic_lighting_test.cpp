// Lighting in an orthographic view: the headlight shines along the view
// direction, the same for every pixel (the reference shades with the ray
// direction). A flat lit quad turned by an angle t from facing the eye is then
// shaded 0.3 + 0.7 cos t on every pixel, wherever it lies on the screen; a
// point light at the eye (the direction to the eye from each fragment) shades
// quads off the axis differently (by 0.05 here, 20 mm off the axis at 100 mm).
// Tolerance: float rounding of the normal and the blend, 1e-4.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

constexpr double kQuadSize = 24.0;
constexpr int kPixels = 64;
constexpr double kPixelSize = 80.0 / kPixels;  // headOnScene's orthoHeight over the image

// A lit quad centred at `centre` (z = 100 in the world, 100 mm from the eye),
// turned by `degrees` about `axis`.
Mesh turnedQuad(const glm::dvec2& centre, const glm::dvec3& axis, double degrees, const glm::vec4& color) {
    Mesh mesh;
    ProceduralMesh description;
    description.size = glm::dvec3(kQuadSize, kQuadSize, 0.0);
    generateMesh(description, mesh);
    mesh.transform = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(centre, 100.0)), glm::radians(degrees), axis);
    mesh.color = color;
    mesh.lit = true;
    return mesh;
}

// Pixels whose centre lies inside the quad's outline on the screen, two
// pixels clear of its edges; `halfWidth` and `halfHeight` in mm.
template <typename Check>
void forInnerPixels(const glm::dvec2& centre, double halfWidth, double halfHeight, Check check) {
    for (int y = 0; y < kPixels; ++y)
        for (int x = 0; x < kPixels; ++x) {
            glm::dvec2 world(kBoxSize / 2 + (x + 0.5 - kPixels / 2) * kPixelSize,
                             kBoxSize / 2 - (y + 0.5 - kPixels / 2) * kPixelSize);
            glm::dvec2 offset = glm::abs(world - centre);
            if (offset.x < halfWidth - 2 * kPixelSize && offset.y < halfHeight - 2 * kPixelSize) check(x, y);
        }
}

}  // namespace

TEST(OrthographicLighting, EveryPixelIsLitAlongTheViewDirection) {
    const glm::dvec2 opaqueCentre(14.0, 50.0), translucentCentre(50.0, 14.0);
    const glm::vec4 opaqueColor(0.9f, 0.6f, 0.3f, 1.0f), translucentColor(0.3f, 0.8f, 0.6f, 0.5f);
    const double opaqueTurn = 50.0, translucentTurn = 35.0;
    const double opaqueShade = 0.3 + 0.7 * std::cos(glm::radians(opaqueTurn));
    const double translucentShade = 0.3 + 0.7 * std::cos(glm::radians(translucentTurn));
    const IntraSlabOrder orders[] = {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive,
                                     IntraSlabOrder::PerPixel};
    // Without a volume, and with a transparent one and the slab correction on
    // (the two ways the polygon shader is set up).
    for (bool withVolume : {false, true})
        for (IntraSlabOrder order : orders)
            for (int msaa : {1, 4}) {
                if (order == IntraSlabOrder::PerPixel && msaa > 1) continue;
                Scene scene = headOnScene(kPixels, 16, true);
                if (withVolume) {
                    scene.volumes.push_back(gelBox({1.0, 1.0, 1.0}, 0.0));
                    scene.render.attenuationCorrection = true;
                }
                scene.render.intraSlabOrder = order;
                scene.render.msaa = msaa;
                scene.meshes = {turnedQuad(opaqueCentre, {1.0, 0.0, 0.0}, opaqueTurn, opaqueColor),
                                turnedQuad(translucentCentre, {0.0, 1.0, 0.0}, -translucentTurn, translucentColor)};
                Image image = render(scene);
                std::string label = std::string(intraSlabOrderName(order)) + ", msaa " + std::to_string(msaa) +
                                    (withVolume ? ", in a volume" : "");
                int checked = 0, wrong = 0;
                auto expectColor = [&](int x, int y, const glm::dvec3& expected) {
                    ++checked;
                    glm::dvec3 got(image.at(x, y));
                    if (glm::length(got - expected) > 1e-4 && wrong++ < 3)
                        ADD_FAILURE() << label << " pixel " << x << ", " << y << ": " << got.r << " " << got.g << " "
                                      << got.b << ", expected " << expected.r << " " << expected.g << " "
                                      << expected.b;
                };
                // Turned about x the quad's height shrinks on the screen, about y its width.
                const double half = kQuadSize / 2;
                forInnerPixels(opaqueCentre, half, half * std::cos(glm::radians(opaqueTurn)), [&](int x, int y) {
                    expectColor(x, y, glm::dvec3(opaqueColor) * opaqueShade);
                });
                forInnerPixels(translucentCentre, half * std::cos(glm::radians(translucentTurn)), half,
                               [&](int x, int y) {
                                   expectColor(x, y, glm::dvec3(translucentColor) * translucentShade *
                                                         double(translucentColor.a));
                               });
                EXPECT_GT(checked, 200) << label;
                EXPECT_EQ(wrong, 0) << label << " of " << checked;
            }
}
