// Meshes whose vertices are written in patient coordinates, far from the
// origin (STL exports of planning tools: 1e5 to 1e7 mm), against the same
// meshes written around the origin and placed there by their transform.
// The transform path is exact (eye matrices in double, frame_view.h); the
// written-far path must give the same image: a float holds 1e7 to 1 mm, more
// than a pixel here (1.1 mm), so converting the vertices to float as written
// moves edges by pixels. Kept relative to a per-mesh origin in double, the
// two differ by the double rounding of the written vertices (1e7 * 2^-53 mm),
// far below a pixel: no pixel may differ by more than 1/255.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "render/error_metrics.h"
#include "scene/procedural.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace {

Mesh sphere(const glm::dvec3& centre, double radius, const glm::vec4& color) {
    Mesh mesh;
    ProceduralMesh description;
    description.shape = MeshShape::Sphere;
    description.radius = radius;
    description.segments = 40;
    description.rings = 20;
    generateMesh(description, mesh);
    mesh.transform = glm::translate(glm::dmat4(1.0), centre);
    mesh.color = color;
    mesh.lit = false;
    return mesh;
}

// Two translucent balls crossing each other in a gel, a third beside them on
// the screen sharing the depth of the first one's front (slabs where the
// adaptive order must not sort), a lit opaque plate behind them; everything
// placed at `offset` by its transform.
Scene placedByTransform(const glm::dvec3& offset) {
    Scene scene = headOnScene(64, 64, false);
    scene.render.attenuationCorrection = true;
    scene.volumes.push_back(gelBox({0.3, 0.5, 0.9}, 0.02));
    Mesh plate = flatSquare(6.0, 50.0, {0.9f, 0.8f, 0.2f, 1.0f});
    plate.lit = true;
    scene.meshes = {sphere({26.0, 32.0, 34.0}, 14.0, {0.9f, 0.3f, 0.2f, 0.4f}),
                    sphere({38.0, 30.0, 30.0}, 14.0, {0.2f, 0.8f, 0.4f, 0.4f}),
                    sphere({32.0, 4.0, 50.0}, 8.0, {0.3f, 0.3f, 0.9f, 0.5f}), plate};
    glm::dmat4 shift = glm::translate(glm::dmat4(1.0), offset);
    for (Volume& volume : scene.volumes) volume.transform = shift * volume.transform;
    for (Mesh& mesh : scene.meshes) mesh.transform = shift * mesh.transform;
    scene.camera.eye += offset;
    scene.camera.center += offset;
    return scene;
}

// The same scene with each mesh's transform applied to its vertices.
Scene writtenFar(Scene scene) {
    for (Mesh& mesh : scene.meshes) {
        for (glm::dvec3& p : mesh.positions) p = glm::dvec3(mesh.transform * glm::dvec4(p, 1.0));
        mesh.transform = glm::dmat4(1.0);  // translations only: the normals stand
    }
    return scene;
}

}  // namespace

TEST(MeshOrigin, VerticesWrittenFarFromTheOriginRenderAsIfPlacedByTheTransform) {
    const glm::dvec3 offsets[] = {{1e5, -1e5, 1e5}, {-3e6, 2e6, -1e6}, {1e7, -1e7, 1e7}};
    for (const glm::dvec3& offset : offsets)
        for (IntraSlabOrder order :
             {IntraSlabOrder::None, IntraSlabOrder::Bsp, IntraSlabOrder::Adaptive, IntraSlabOrder::PerPixel}) {
            Scene placed = placedByTransform(offset);
            placed.render.intraSlabOrder = order;
            Scene far = writtenFar(placed);
            std::string label = std::string(intraSlabOrderName(order)) + " at " + std::to_string(offset.x);
            ErrorMetrics difference = compareImages(render(placed), render(far));
            EXPECT_EQ(difference.shareOver1, 0.0) << label << ": worst at " << difference.worstX << ", "
                                                  << difference.worstY;
            EXPECT_LE(difference.maxAbs, 1.0 / 255) << label;
            // The bsp trees are built on the same triangles: the same cuts;
            // the adaptive bound sees the same screen boxes: the same slabs sorted.
            if (order == IntraSlabOrder::Bsp)
                EXPECT_EQ(renderStats(placed).trianglesAfterSplit, renderStats(far).trianglesAfterSplit) << label;
            if (order == IntraSlabOrder::Adaptive)
                EXPECT_EQ(renderStats(placed).slabsSorted, renderStats(far).slabsSorted) << label;
        }
}
