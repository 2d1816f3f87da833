#include "tests/render/gl_test_support.h"

#include <cmath>
#include <cstring>
#include <memory>

#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "scene/procedural.h"

namespace dovetail::testing {

Image render(const Scene& scene) {
    static std::unique_ptr<GLContext> context = createContext("osmesa");
    context->makeCurrent();
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene);
    Image image;
    renderer.readImage(image);
    return image;
}

FrameStats renderStats(const Scene& scene) {
    render(scene);  // makes the shared context current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.render(scene);
    return renderer.stats();
}

double extinction(double alpha) { return -std::log1p(-alpha); }

bool sameBytes(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(a.pixels[0])) == 0;
}

Volume gelBox(const glm::dvec3& rgb, double alpha) {
    Volume volume;
    volume.name = "gel";
    ProceduralVolume d;
    d.dims = glm::ivec3(64);
    generateVolume(d, volume);
    volume.transfer.points = {{0.0, glm::dvec4(rgb, alpha)}, {1.0, glm::dvec4(rgb, alpha)}};
    return volume;
}

Mesh flatSquare(double z, double size, const glm::vec4& color) {
    Mesh mesh;
    ProceduralMesh d;
    d.size = glm::dvec3(size, size, 0.0);
    generateMesh(d, mesh);
    mesh.transform[3] = glm::dvec4(kBoxSize / 2, kBoxSize / 2, z, 1.0);
    mesh.color = color;
    mesh.lit = false;
    return mesh;
}

Scene headOnScene(int size, int slices, bool orthographic) {
    Scene scene;
    scene.camera.eye = {kBoxSize / 2, kBoxSize / 2, kEyeZ};
    scene.camera.center = {kBoxSize / 2, kBoxSize / 2, 0.0};
    scene.camera.up = {0, 1, 0};
    if (orthographic) {
        scene.camera.projection = Projection::Orthographic;
        scene.camera.orthoHeight = 80.0;
    } else {
        scene.camera.fovDegrees = 20.0;
    }
    scene.render.width = scene.render.height = size;
    scene.render.slices = slices;
    scene.render.msaa = 1;
    // The closed forms of the paper's model assume no slab correction; the
    // tests that check the correction turn it on.
    scene.render.attenuationCorrection = false;
    return scene;
}

}  // namespace dovetail::testing
