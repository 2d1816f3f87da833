// Issue 13's leftover: when the bsp pieces change (a mesh moved through
// another), MeshBuffers::setExtraTriangles sends the pieces' vertices and
// then every band value again, the meshes' own included (resendValues), not
// only the pieces'. What that costs against what made the pieces change: the
// bench scene's sphere through its torus, both banded, beside a banded mesh
// of Arg(0) more triangles that no piece touches (a skull-sized mesh: the
// values re-sent for nothing grow with it).
//   pieceRebuild:    the forest rebuilt after the relative motion (the cause)
//   piecesSent:      setExtraTriangles of the new pieces, glFinish'ed (vertices + every value)
//   valuesResent:    the values part alone: the same two GL calls on a buffer of
//                    3 floats a triangle, base and pieces, as resendValues makes them
// CPU time is the process's (llvmpipe's threads included).
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include "render/bsp_forest.h"
#include "render/gl_context.h"
#include "render/mesh_buffers.h"
#include "scene/procedural.h"

using namespace dovetail;

namespace {

// The sphere (2.9k triangles) through the torus (1.2k) of bench_paper.json,
// and a sphere far off with about `extra` triangles.
std::vector<Mesh> scene(int extra) {
    ProceduralMesh head, ring, far;
    head.shape = MeshShape::Sphere;
    head.radius = 30;
    head.segments = 64;
    head.rings = 24;
    ring.shape = MeshShape::Torus;
    ring.radius = 45;
    ring.tubeRadius = 8;
    ring.segments = 48;
    ring.rings = 12;
    std::vector<Mesh> meshes(extra > 0 ? 3 : 2);
    generateMesh(head, meshes[0]);
    generateMesh(ring, meshes[1]);
    meshes[0].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(10, 5, 0));
    meshes[1].transform = glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(1, 0, 0));
    if (extra > 0) {
        far.shape = MeshShape::Sphere;
        far.radius = 80;
        far.rings = 128;
        far.segments = extra / (2 * far.rings);  // a UV sphere: about 2 x rings x segments triangles
        generateMesh(far, meshes[2]);
        meshes[2].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(500, 0, 0));
    }
    for (size_t m = 0; m < meshes.size(); ++m) {
        meshes[m].id = ObjectId(m + 1);
        meshes[m].color.a = 0.5f;
    }
    return meshes;
}

// Every mesh banded (values of no meaning: only their count matters here).
MeshVertexBands bandsOf(const std::vector<Mesh>& meshes) {
    MeshVertexBands bands;
    for (const Mesh& mesh : meshes) {
        VertexBands& b = bands[mesh.id];
        for (size_t v = 0; v < mesh.positions.size(); ++v) b.values.push_back(float(v % 7));
    }
    return bands;
}

size_t triangles(const std::vector<Mesh>& meshes) {
    size_t count = 0;
    for (const Mesh& mesh : meshes) count += mesh.positions.size() / 3;
    return count;
}

void moveThrough(std::vector<Mesh>& meshes, int step) {
    meshes[0].transform = glm::translate(glm::dmat4(1.0), glm::dvec3(10 + 0.01 * (step % 50), 5, 0));
}

void pieceRebuild(benchmark::State& state) {
    std::vector<Mesh> meshes = scene(int(state.range(0)));
    BspForest forest;
    forest.update(meshes);
    int step = 0;
    for (auto _ : state) {
        moveThrough(meshes, ++step);
        if (!forest.update(meshes).piecesChanged) state.SkipWithError("the pieces did not change");
    }
    state.counters["pieces"] = double(forest.pieceCount());
    state.counters["triangles"] = double(triangles(meshes));
}

// Two piece sets, A and B (two positions of the sphere), sent in turn.
struct PieceSets {
    std::vector<glm::vec3> positions[2], normals[2];
    std::vector<uint32_t> meshes[2];
    std::vector<PieceSource> sources[2];
    explicit PieceSets(std::vector<Mesh>& scene) {
        BspForest forest;
        for (int k = 0; k < 2; ++k) {
            moveThrough(scene, 1 + 20 * k);
            forest.update(scene);
            positions[k] = forest.piecePositions();
            normals[k] = forest.pieceNormals();
            meshes[k] = forest.pieceMeshes();
            sources[k] = forest.pieceSources();
        }
    }
};

void piecesSent(benchmark::State& state) {
    std::unique_ptr<GLContext> context = createContext("auto");
    std::vector<Mesh> meshes = scene(int(state.range(0)));
    PieceSets sets(meshes);
    MeshBuffers buffers;
    buffers.upload(meshes);
    buffers.setVertexBands(meshes, bandsOf(meshes));
    int k = 0;
    const uint64_t valuesBefore = buffers.valuesUploaded();
    for (auto _ : state) {
        k ^= 1;
        buffers.setExtraTriangles(sets.positions[k], sets.normals[k], sets.meshes[k], sets.sources[k]);
        gl::Finish();
    }
    state.counters["values_per_update"] =
        double(buffers.valuesUploaded() - valuesBefore) / double(std::max<int64_t>(1, state.iterations()));
    state.counters["piece_values"] = double(3 * sets.sources[k].size());
    state.counters["triangles"] = double(triangles(meshes));
}

void valuesResent(benchmark::State& state) {
    std::unique_ptr<GLContext> context = createContext("auto");
    std::vector<Mesh> meshes = scene(int(state.range(0)));
    PieceSets sets(meshes);
    const std::vector<float> values(3 * (triangles(meshes) + sets.sources[0].size()), 0.5f);
    GLuint buffer = 0;
    gl::GenBuffers(1, &buffer);
    for (auto _ : state) {
        gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
        gl::BufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(values.size() * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
        gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(values.size() * sizeof(float)), values.data());
        gl::Finish();
    }
    gl::DeleteBuffers(1, &buffer);
    state.counters["values"] = double(values.size());
}

}  // namespace

BENCHMARK(pieceRebuild)->Arg(0)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(piecesSent)->Arg(0)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(valuesResent)->Arg(0)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
