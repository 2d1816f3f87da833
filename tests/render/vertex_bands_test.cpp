// Meshes coloured by bands of per-vertex values (scene/vertex_bands.h): the GL
// renderer against the closed form and against the reference, and the
// uploads a recolouring costs.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/gl_context.h"
#include "render/reference/reference_renderer.h"
#include "render/slab_renderer.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

// 40 pixels over the orthographic view's 80 mm: 2 mm a pixel, column i's
// centre at world x = 2 i - 7. The 40 mm square spans x 12 to 52, and each
// vertex's value is its world x - 12, so the interpolated value at column i
// is exactly 2 i - 19 (a linear function interpolates to itself): odd
// integers. Band limits at even ones stand 1 mm (half a pixel) from every
// pixel centre, so no sample is near an edge and every pixel has one band.
constexpr int kSize = 40;
double valueAtColumn(int column) { return 2.0 * column - 19.0; }

VertexBands squareBands(const Mesh& square) {
    VertexBands bands;
    bands.bands = {10.0, 24.0};
    for (const glm::dvec3& p : square.positions)
        bands.values.push_back(float((square.transform * glm::dvec4(p, 1.0)).x - 12.0));
    return bands;
}

Scene squareScene(float alpha) {
    Scene scene = headOnScene(kSize, 16, true);
    scene.background = {0.1, 0.1, 0.1};
    scene.meshes.push_back(flatSquare(30.0, 40.0, glm::vec4(1.0f, 1.0f, 1.0f, alpha)));
    scene.meshes.back().id = 7;
    return scene;
}

Image renderWithBands(const Scene& scene, const MeshVertexBands& bands, FrameStats* stats = nullptr) {
    render(scene);  // makes the shared context current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.setVertexBands(scene, bands);
    renderer.render(scene);
    if (stats) *stats = renderer.stats();
    Image image;
    renderer.readImage(image);
    return image;
}

// The square and an invisible (alpha 0: it adds nothing to any pixel) square
// crossing it along a slanted line, so the bsp tree cuts the banded square's
// triangles into pieces whose corners lie inside them.
Scene cutSquareScene(float alpha) {
    Scene scene = squareScene(alpha);
    Mesh cutter = flatSquare(0.0, 60.0, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
    cutter.id = 8;
    cutter.transform = glm::translate(glm::dmat4(1.0), glm::dvec3(31.0, 32.0, 30.0)) *
                       glm::rotate(glm::dmat4(1.0), glm::radians(25.0), glm::dvec3(0, 0, 1)) *
                       glm::rotate(glm::dmat4(1.0), glm::radians(80.0), glm::dvec3(0, 1, 0));
    scene.meshes.push_back(cutter);
    return scene;
}

// Pixel (x, y) against the closed form of EveryPixelShowsTheBandOfItsInterpolatedValue.
glm::dvec3 expectedPixel(const Scene& scene, const VertexBands& bands, float alpha, int x, int y) {
    const double worldX = 2.0 * x - 7.0, worldY = 2.0 * y - 7.0;
    if (!(worldX > 12 && worldX < 52 && worldY > 12 && worldY < 52)) return scene.background;
    glm::dvec3 band(bandColor(bands, valueAtColumn(x)));
    return double(alpha) * band + (1.0 - double(alpha)) * scene.background;
}

}  // namespace

// Each pixel of the square shows its column's band (over the background, by
// the square's opacity): the closed form, in GL and in the reference, opaque
// and translucent. Tolerance: float rounding of a few operations on values
// of order 1 (the reference is double), as the other closed-form tests.
TEST(VertexBands, EveryPixelShowsTheBandOfItsInterpolatedValue) {
    for (float alpha : {1.0f, 0.5f}) {
        Scene scene = squareScene(alpha);
        MeshVertexBands bands{{7, squareBands(scene.meshes[0])}};
        Image gl = renderWithBands(scene, bands);
        ReferenceOptions options;
        options.vertexBands = bands;
        Image reference = renderReference(scene, options);
        int reds = 0, ambers = 0, greens = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double worldX = 2.0 * x - 7.0, worldY = 2.0 * y - 7.0;
                glm::dvec3 expected = scene.background;
                if (worldX > 12 && worldX < 52 && worldY > 12 && worldY < 52) {
                    double value = valueAtColumn(x);
                    glm::dvec3 band(bandColor(bands[7], value));
                    expected = double(alpha) * band + (1.0 - double(alpha)) * scene.background;
                    (value < 10 ? reds : value < 24 ? ambers : greens) += 1;
                }
                for (int c = 0; c < 3; ++c) {
                    ASSERT_NEAR(gl.at(x, y)[c], expected[c], 2e-4) << "GL, pixel " << x << ", " << y << ", alpha " << alpha;
                    ASSERT_NEAR(reference.at(x, y)[c], expected[c], 1e-5)
                        << "reference, pixel " << x << ", " << y << ", alpha " << alpha;
                }
            }
        // Values 1 to 39 at columns 10 to 29: red 1..9, amber 11..23, green 25..39 (times 20 rows).
        EXPECT_EQ(reds, 5 * 20);
        EXPECT_EQ(ambers, 7 * 20);
        EXPECT_EQ(greens, 8 * 20);
    }
}

// Without bands (or with bands for another mesh) the mesh keeps its colour.
TEST(VertexBands, AMeshWithoutBandsKeepsItsColour) {
    Scene scene = squareScene(1.0f);
    MeshVertexBands other{{8, VertexBands{}}};
    EXPECT_TRUE(sameBytes(renderWithBands(scene, other), render(scene)));
    ReferenceOptions options;
    options.vertexBands = other;
    EXPECT_TRUE(sameBytes(renderReference(scene, options), renderReference(scene, {})));
}

// A recolouring sends the values alone, and only when they changed; a
// geometry upload drops the mesh's bands; a wrong count is refused.
TEST(VertexBands, RecolouringSendsValuesNotTriangles) {
    Scene scene = squareScene(1.0f);
    render(scene);
    SlabRenderer renderer;
    renderer.setScene(scene);
    const uint64_t triangles = renderer.meshBuffers().trianglesUploaded();
    const uint64_t valuesBefore = renderer.meshBuffers().valuesUploaded();
    MeshVertexBands bands{{7, squareBands(scene.meshes[0])}};
    renderer.setVertexBands(scene, bands);
    EXPECT_EQ(renderer.meshBuffers().trianglesUploaded(), triangles);
    EXPECT_EQ(renderer.meshBuffers().valuesUploaded(), valuesBefore + scene.meshes[0].positions.size());
    renderer.setVertexBands(scene, bands);  // the same values: nothing sent
    EXPECT_EQ(renderer.meshBuffers().valuesUploaded(), valuesBefore + scene.meshes[0].positions.size());
    ASSERT_NE(renderer.meshBuffers().bandsOf(0), nullptr);

    ChangeReport geometry;
    geometry.addObject(7, Change::Geometry);
    renderer.update(scene, geometry);
    EXPECT_EQ(renderer.meshBuffers().bandsOf(0), nullptr);

    bands[7].values.pop_back();
    EXPECT_THROW(renderer.setVertexBands(scene, bands), std::invalid_argument);
    ReferenceOptions options;
    options.vertexBands = bands;
    EXPECT_THROW(renderReference(scene, options), std::invalid_argument);
}

// In every order the pieces the bsp tree cut from a banded triangle carry its
// values (interpolated at their corners), so every pixel shows its band as in
// storage order: the closed form, with the square cut by an invisible mesh.
// The adaptive order at a negative tolerance sorts every slab (draws the
// pieces). Tolerance as in EveryPixelShowsTheBandOfItsInterpolatedValue;
// the interpolated values stand a whole 1 mm from every band limit, far
// beyond the float rounding of the weights.
TEST(VertexBands, BspAndAdaptivePiecesShowTheBandsOfTheirSourceTriangles) {
    const float alpha = 0.5f;
    for (IntraSlabOrder order :
         {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive, IntraSlabOrder::PerPixel}) {
        Scene scene = cutSquareScene(alpha);
        scene.render.intraSlabOrder = order;
        scene.render.adaptiveTolerance = -1.0;
        MeshVertexBands bands{{7, squareBands(scene.meshes[0])}};
        FrameStats stats;
        Image gl = renderWithBands(scene, bands, &stats);
        const char* name = intraSlabOrderName(order);
        if (order == IntraSlabOrder::Bsp || order == IntraSlabOrder::Adaptive) {
            EXPECT_GT(stats.trianglesAfterSplit, 4u) << name << ": the cutter split no triangle";
        }
        if (order == IntraSlabOrder::Adaptive) {
            EXPECT_GT(stats.slabsSorted, 0) << name;
        }
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                glm::dvec3 expected = expectedPixel(scene, bands[7], alpha, x, y);
                for (int c = 0; c < 3; ++c) {
                    ASSERT_NEAR(gl.at(x, y)[c], expected[c], 2e-4) << name << ", pixel " << x << ", " << y;
                }
            }
    }
}

// The adaptive order's bound takes the band colours of a banded mesh: the
// square's two triangles overlap on screen in one slab, so with bands their
// pair can err by a^2 times the band colours' spread (0.25 * 0.8 on the red
// channel, amber 0.95 to green 0.15: far over the default 1/255) and the slab is sorted; in its own plain colour they commute.
TEST(VertexBands, AdaptiveBoundUsesTheBandColours) {
    Scene scene = squareScene(0.5f);
    scene.render.intraSlabOrder = IntraSlabOrder::Adaptive;
    FrameStats plain, banded;
    renderWithBands(scene, {}, &plain);
    renderWithBands(scene, {{7, squareBands(scene.meshes[0])}}, &banded);
    EXPECT_EQ(plain.slabsSorted, 0);
    EXPECT_GT(banded.slabsSorted, 0);
}

// Bands set after the pieces were cut (a recolouring during a bsp view) reach
// the pieces too, and the values alone are sent: no triangle.
TEST(VertexBands, RecolouringAfterTheCutReachesThePieces) {
    const float alpha = 0.5f;
    Scene scene = cutSquareScene(alpha);
    scene.render.intraSlabOrder = IntraSlabOrder::Bsp;
    render(scene);
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene);  // pieces on the GPU, without bands
    const uint64_t triangles = renderer.meshBuffers().trianglesUploaded();
    MeshVertexBands bands{{7, squareBands(scene.meshes[0])}};
    renderer.setVertexBands(scene, bands);
    renderer.render(scene);
    EXPECT_EQ(renderer.meshBuffers().trianglesUploaded(), triangles);
    EXPECT_GT(renderer.stats().trianglesAfterSplit, 4u);
    Image gl;
    renderer.readImage(gl);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::dvec3 expected = expectedPixel(scene, bands[7], alpha, x, y);
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(gl.at(x, y)[c], expected[c], 2e-4) << "pixel " << x << ", " << y;
            }
        }
}
