// The reference renderer against closed forms, and the GL renderer against the
// reference on closed forms: a flat quad inside a homogeneous gel (Beer-Lambert
// in front of and behind it), and two quads sharing a slab.
#include <cmath>

#include <gtest/gtest.h>

#include "render/reference/reference_renderer.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

const glm::dvec3 kGel(0.3, 0.5, 0.9), kBackground(0.1, 0.1, 0.1);
const glm::vec4 kQuad(1.0f, 0.6f, 0.1f, 0.5f);
const double kAlpha = 0.02;

// Colour through the gel box (depth 136 to 200) with the quad at world z, so
// `front` mm of gel lie in front of it and `z` mm behind.
glm::dvec3 gelWithQuad(double front, double behind) {
    double sigma = extinction(kAlpha);
    double e1 = std::exp(-sigma * front), e2 = std::exp(-sigma * behind);
    glm::dvec3 quad(kQuad), afterQuad = kGel * (1 - e2) + e2 * kBackground;
    double a = kQuad.a;
    return kGel * (1 - e1) + e1 * (a * quad + (1 - a) * afterQuad);
}

Scene gelScene(double z, int slices, bool corrected = false) {
    Scene scene = headOnScene(16, slices, true);
    scene.render.attenuationCorrection = corrected;
    scene.background = kBackground;
    scene.volumes.push_back(gelBox(kGel, kAlpha));
    scene.meshes.push_back(flatSquare(z, 40.0, kQuad));
    return scene;
}

}  // namespace

TEST(Reference, GelWithAQuadMatchesBeerLambert) {
    for (ReferenceMode mode : {ReferenceMode::Exact}) {
        for (double z : {3.3, 10.3, 31.7, 50.05, 63.9}) {
            Scene scene = gelScene(z, 64);
            ReferenceOptions options;
            options.mode = mode;
            glm::dvec3 got(renderReference(scene, options).at(8, 8));
            glm::dvec3 expected = gelWithQuad(kBoxSize - z, z);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-4) << "z " << z;
        }
    }
}

// The slab discretisation moves the quad to the boundary between the slabs of
// its two neighbouring slices: the gel in front counts (slices in front) x d
// instead of its true depth. The colour is affine in exp(-sigma * front) with
// slope a_q (c_q - c_g) (expand gelWithQuad), so the error is
// a_q (c_q - c_g) (exp(-sigma front') - exp(-sigma front)), at most
// a_q |c_q - c_g| (1 - exp(-sigma d / 2)) exp(-sigma (front - d/2)): the
// paper's Fig. 13 step. The GL image must show exactly that, within float.
TEST(Reference, GlRendererShowsThePredictedSlabError) {
    for (int slices : {16, 64}) {
        double d = kBoxSize / slices;
        for (double z : {3.3, 10.3, 31.7, 50.05}) {
            Scene scene = gelScene(z, slices);
            glm::dvec3 gl(render(scene).at(8, 8));
            // Slices at z = (k + 0.5) d; those at z >= the quad's lie in front.
            int inFront = slices - static_cast<int>(std::ceil(z / d - 0.5));
            double frontGl = inFront * d;
            glm::dvec3 predicted = gelWithQuad(frontGl, kBoxSize - frontGl);
            glm::dvec3 exact = gelWithQuad(kBoxSize - z, z);
            double sigma = extinction(kAlpha);
            double bound = kQuad.a * (1 - std::exp(-sigma * d / 2)) * std::exp(-sigma * (kBoxSize - z - d / 2));
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(gl[c], predicted[c], 2e-4) << slices << " slices, z " << z;
                EXPECT_LE(std::abs(gl[c] - exact[c]), bound * std::abs(kQuad[c] - kGel[c]) + 2e-4)
                    << slices << " slices, z " << z;
            }
        }
    }
}

// Two quads in one slab: storage order none errs by exactly
// T_front a1 a2 |C2 - C1| where the order is wrong, and not at all where it is right.
TEST(Reference, NoneOrderErrsByThePapersTermExactlyWhereTheOrderIsWrong) {
    const glm::vec4 far(0.9f, 0.1f, 0.2f, 0.6f), near(0.1f, 0.8f, 0.3f, 0.5f);
    for (bool rightOrder : {true, false}) {
        Scene scene = headOnScene(16, 64, true);
        scene.render.attenuationCorrection = false;  // the paper's model
        scene.background = kBackground;
        scene.volumes.push_back(gelBox(kGel, kAlpha));
        Mesh a = flatSquare(32.1, 40.0, far), b = flatSquare(32.3, 40.0, near);  // one slab
        scene.meshes = rightOrder ? std::vector<Mesh>{a, b} : std::vector<Mesh>{b, a};
        glm::dvec3 gl(render(scene).at(8, 8));
        ReferenceOptions options;
        options.mode = ReferenceMode::Slab;
        glm::dvec3 reference(renderReference(scene, options).at(8, 8));
        double front = std::exp(-extinction(kAlpha) * 32.0);  // 32 slices of 1 mm in front
        for (int c = 0; c < 3; ++c) {
            double expected = rightOrder ? 0.0 : front * far.a * near.a * std::abs(near[c] - far[c]);
            EXPECT_NEAR(std::abs(gl[c] - reference[c]), expected, 2e-4) << (rightOrder ? "right" : "wrong");
        }
    }
}

// With the slab correction the quad sees exactly the gel in front of it: the
// only error left is float32 (2e-4, as in compositing_test.cpp), far inside
// the 1/255, wherever the quad sits in its slab, including on a slice
// plane and on the boundary between two slices' shares.
TEST(Reference, CorrectedAttenuationRemovesTheSlabStep) {
    double worstUncorrected = 0.0;
    for (int step = 0; step <= 40; ++step) {
        double z = 30.5 + step * (1.0 / 40.0) + 1e-3;  // across one whole slab (64 slices, d = 1)
        glm::dvec3 exact = gelWithQuad(kBoxSize - z, z);
        glm::dvec3 corrected(render(gelScene(z, 64, true)).at(8, 8));
        glm::dvec3 uncorrected(render(gelScene(z, 64, false)).at(8, 8));
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(corrected[c], exact[c], 2e-4) << "z " << z;
            worstUncorrected = std::max(worstUncorrected, std::abs(uncorrected[c] - exact[c]));
        }
    }
    // The step the correction removes is there without it (the paper's Fig. 13).
    EXPECT_GT(worstUncorrected, 1e-3);
}

// A translucent sphere centred on the view axis: every ray well inside its
// outline crosses the front and the back surface once each, also the rays
// through the diagonal pixels, which pass within rounding of the meridian
// edges at 45 degrees, and the centre pixel's of an odd size, exactly through
// both poles (a vertex shared by a fan). Measured before the watertight test:
// one or two pixels of the odd-sized perspective views showed one surface only.
TEST(Reference, SphereOnTheViewAxisShowsBothSurfacesOnEveryPixel) {
    for (int size : {33, 64, 65})
        for (bool orthographic : {true, false}) {
            Scene scene = headOnScene(size, 16, orthographic);
            scene.background = kBackground;
            Mesh sphere;
            ProceduralMesh description;
            description.shape = MeshShape::Sphere;
            description.radius = 20.0;
            description.segments = 32;
            description.rings = 16;
            generateMesh(description, sphere);
            const glm::dvec3 centre(kBoxSize / 2, kBoxSize / 2, 32.0);
            sphere.transform[3] = glm::dvec4(centre, 1.0);
            sphere.color = kQuad;
            sphere.lit = false;
            scene.meshes.push_back(sphere);
            Image image = renderReference(scene, ReferenceOptions{});
            const double a = kQuad.a;
            size_t checked = 0, wrong = 0;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    // Where the pixel centre's ray passes the sphere's centre (the camera of headOnScene).
                    double nx = 2.0 * (x + 0.5) / size - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / size;
                    glm::dvec3 eye = scene.camera.eye, direction(0.0, 0.0, -1.0);
                    if (orthographic) {
                        eye += glm::dvec3(nx, ny, 0.0) * (0.5 * scene.camera.orthoHeight);
                    } else {
                        double tanHalf = std::tan(glm::radians(scene.camera.fovDegrees) / 2);
                        direction = glm::normalize(glm::dvec3(nx * tanHalf, ny * tanHalf, -1.0));
                    }
                    // Inside the polygon that is the mesh's outline: its vertices lie on the sphere.
                    if (glm::length(glm::cross(centre - eye, direction)) > 0.9 * description.radius) continue;
                    ++checked;
                    bool right = true;
                    for (int c = 0; c < 3; ++c) {
                        double once = a * kQuad[c] + (1 - a) * kBackground[c];
                        double twice = a * kQuad[c] + (1 - a) * once;
                        right = right && std::abs(image.at(x, y)[c] - twice) <= 1e-6;  // float output
                    }
                    if (!right) ++wrong;
                }
            EXPECT_EQ(wrong, 0u) << size << " pixels, " << (orthographic ? "orthographic" : "perspective");
            EXPECT_GT(checked, size_t(size * size / 8)) << size;
        }
}

// A mesh that holds the same quad twice (a doubled wall in an exported
// model): the GL path draws both copies, so the reference composites both,
// layer over layer; and a ray through the quad's diagonal, which the two
// triangles of each copy share, still meets each copy once.
TEST(Reference, CoincidentTrianglesOfOneMeshAreCompositedEachTime) {
    Scene scene = headOnScene(16, 16, true);
    scene.background = kBackground;
    Mesh doubled = flatSquare(32.0, 40.0, kQuad);
    doubled.positions.insert(doubled.positions.end(), doubled.positions.begin(), doubled.positions.end());
    scene.meshes.push_back(doubled);
    Image reference = renderReference(scene, ReferenceOptions{});
    Image gl = render(scene);
    const double a = kQuad.a;
    for (int c = 0; c < 3; ++c) {
        double once = a * kQuad[c] + (1 - a) * kBackground[c];
        double twice = a * kQuad[c] + (1 - a) * once;
        for (int i = 4; i < 12; ++i) {  // along the diagonal, inside the quad (+-20 mm of the 80 mm view)
            EXPECT_NEAR(reference.at(i, i)[c], twice, 1e-6) << "pixel " << i;  // float output
            EXPECT_NEAR(reference.at(i, 15 - i)[c], twice, 1e-6) << "pixel " << i;
            EXPECT_NEAR(gl.at(i, i)[c], twice, 2e-4) << "GL, pixel " << i;  // float32 blending
        }
    }
}
