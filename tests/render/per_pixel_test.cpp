// The order of layers at exactly equal depth in every order.
//
// Equal depths (the coordinator's convention, issue 9 item 19): the later
// mesh in scene order is in front, and within a mesh the later triangle, as
// storage order paints them.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/error_metrics.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

Image renderInOrder(Scene scene, IntraSlabOrder order) {
    scene.render.intraSlabOrder = order;
    return render(scene);
}

}  // namespace

// Two meshes with the very same quad, and one mesh holding a quad twice with
// different normals (lit, so the copies shade differently): in every order
// the later one is in front. Closed form over a transparent volume:
// c_front + (1 - a_front) c_back, premultiplied; 1e-4 for float rounding.
TEST(EqualDepths, TheLaterMeshAndTheLaterTriangleAreInFront) {
    const glm::vec4 first(0.9f, 0.2f, 0.1f, 0.5f), second(0.1f, 0.3f, 0.9f, 0.6f);
    Scene coincident = headOnScene(32, 16, true);
    coincident.volumes.push_back(gelBox({1.0, 1.0, 1.0}, 0.0));
    coincident.meshes = {flatSquare(32.3, 500.0, first), flatSquare(32.3, 500.0, second)};
    const glm::dvec3 expectedMeshes =
        glm::dvec3(second) * double(second.a) + (1.0 - second.a) * glm::dvec3(first) * double(first.a);

    Scene twice = headOnScene(32, 16, true);
    twice.volumes.push_back(gelBox({1.0, 1.0, 1.0}, 0.0));
    Mesh copies = flatSquare(32.3, 500.0, first);
    copies.lit = true;
    const size_t corners = copies.positions.size();
    copies.normals.assign(corners, glm::vec3(0.0f, 0.0f, 1.0f));  // facing the eye: shade 1
    for (size_t i = 0; i < corners; ++i) {
        copies.positions.push_back(copies.positions[i]);
        copies.normals.push_back(glm::vec3(0.0f, 0.6f, 0.8f));  // shade 0.3 + 0.7 * 0.8
    }
    twice.meshes = {copies};
    const double laterShade = 0.3 + 0.7 * 0.8;
    const glm::dvec3 color(first);
    const double a = first.a;
    const glm::dvec3 expectedTriangles = color * laterShade * a + (1.0 - a) * color * a;

    for (IntraSlabOrder order :
         {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive, IntraSlabOrder::PerPixel})
        for (auto [scene, expected, what] : {std::tuple{&coincident, expectedMeshes, "two meshes"},
                                             std::tuple{&twice, expectedTriangles, "one mesh"}}) {
            Image image = renderInOrder(*scene, order);
            int wrong = 0;
            for (const glm::vec4& p : image.pixels) wrong += glm::length(glm::dvec3(p) - expected) > 1e-4;
            EXPECT_EQ(wrong, 0) << what << ", " << intraSlabOrderName(order) << ": centre "
                                << image.at(16, 16).r << " " << image.at(16, 16).g << " " << image.at(16, 16).b;
        }
}
