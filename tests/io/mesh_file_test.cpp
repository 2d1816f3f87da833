#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/input_error.h"
#include "io/mesh_file.h"
#include "io/stl_file.h"
#include "scene/sample_meshes.h"

using namespace dovetail;
namespace fs = std::filesystem;

namespace {
fs::path folder() {
    static fs::path f = [] {
        fs::path p = fs::temp_directory_path() / ("dovetail_mesh_" + std::to_string(::getpid()));
        fs::create_directories(p);
        return p;
    }();
    return f;
}
// A unit square as two triangles, in each text format.
const char* kObj = "# square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n";
const char* kOff = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
const char* kPly = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
}  // namespace

TEST(MeshFile, TextFormatsGiveTheSameTriangles) {
    std::ofstream(folder() / "s.obj") << kObj;
    std::ofstream(folder() / "s.off") << kOff;
    std::ofstream(folder() / "s.ply") << kPly;
    for (const char* name : {"s.obj", "s.off", "s.ply"}) {
        Mesh mesh = readMeshFile((folder() / name).string(), 1.0);
        ASSERT_EQ(mesh.triangleCount(), 2u) << name;  // the quad fanned
        EXPECT_EQ(mesh.positions[4], glm::dvec3(1, 1, 0)) << name;
        ASSERT_EQ(mesh.normals.size(), 6u) << name;   // computed
        EXPECT_NEAR(std::abs(mesh.normals[0].z), 1.0f, 1e-6) << name;
    }
}

TEST(MeshFile, BinaryPlyBothByteOrders) {
    for (bool big : {false, true}) {
        std::string header = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                             " 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                             "element face 1\nproperty list uchar uint vertex_indices\nend_header\n";
        std::string data;
        auto put = [&](const void* p, size_t n) {
            std::string bytes(static_cast<const char*>(p), n);
            if (big) std::reverse(bytes.begin(), bytes.end());
            data += bytes;
        };
        for (double v : {0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 3.0, 0.5}) put(&v, 8);
        uint8_t n = 3;
        data += static_cast<char>(n);
        for (uint32_t i : {0u, 1u, 2u}) put(&i, 4);
        std::ofstream(folder() / "b.ply", std::ios::binary) << header << data;
        Mesh mesh = readMeshFile((folder() / "b.ply").string(), 1.0);
        ASSERT_EQ(mesh.triangleCount(), 1u);
        EXPECT_EQ(mesh.positions[2], glm::dvec3(0, 3, 0.5)) << (big ? "big" : "little");
    }
}

TEST(MeshFile, StlRoundTripAndUnits) {
    Mesh plate = cranialPlate();
    writeStlFile(plate, (folder() / "plate.stl").string());
    Mesh back = readMeshFile((folder() / "plate.stl").string(), 1000.0);  // as if the file were in metres
    ASSERT_EQ(back.triangleCount(), plate.triangleCount());
    EXPECT_NEAR(back.positions[7].x, plate.positions[7].x * 1000.0, 1e-3 * 1000.0 * 1e-3);
    EXPECT_GT(plate.triangleCount(), 3500u);  // "about 4k triangles"
    EXPECT_LT(plate.triangleCount(), 4500u);
    EXPECT_NEAR(double(scalpel().triangleCount()), 400.0, 100.0);  // "about 400"
}

TEST(MeshFile, GltfAppliesNodeTransforms) {
    // One triangle (0,0,0) (1,0,0) (0,1,0), under a node moved by (1, 0, 0) m.
    std::ofstream(folder() / "t.gltf")
        << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"children": [1], "translation": [1, 0, 0]}, {"mesh": 0, "scale": [2, 2, 2]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "max": [1, 1, 0], "min": [0, 0, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    Mesh mesh = readMeshFile((folder() / "t.gltf").string(), 1000.0);
    ASSERT_EQ(mesh.triangleCount(), 1u);
    EXPECT_NEAR(mesh.positions[0].x, 1000.0, 1e-9);  // parent translation, in mm
    EXPECT_NEAR(mesh.positions[1].x, 3000.0, 1e-9);  // 1 + 2 * 1 m
    EXPECT_NEAR(mesh.positions[2].y, 2000.0, 1e-9);
}

TEST(MeshFile, BadFilesNameWhatIsWrong) {
    std::ofstream(folder() / "bad.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 9\n";
    try {
        readMeshFile((folder() / "bad.obj").string(), 1.0);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_EQ(error.field(), "face 0");
    }
    std::ofstream(folder() / "nan.off") << "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n";
    try {
        readMeshFile((folder() / "nan.off").string(), 1.0);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_EQ(error.field(), "vertex 1");
    }
    EXPECT_THROW(readMeshFile((folder() / "none.stl").string(), 1.0), InputError);
    std::ofstream(folder() / "x.dae") << "<collada/>";
    EXPECT_THROW(readMeshFile((folder() / "x.dae").string(), 1.0), InputError);
}

// PLATE.STL, S.OBJ: the reader and the default unit go by the extension in any case.
TEST(MeshFile, ExtensionInCapitalsChangesNeitherReaderNorUnit) {
    std::ofstream(folder() / "S.OBJ") << kObj;
    writeStlFile(scalpel(), (folder() / "KNIFE.STL").string());
    EXPECT_EQ(readMeshFile((folder() / "S.OBJ").string(), 1.0).positions[4], glm::dvec3(1, 1, 0));
    EXPECT_EQ(readMeshFile((folder() / "KNIFE.STL").string(), 1.0).triangleCount(), scalpel().triangleCount());
    EXPECT_EQ(defaultUnitScale("implant.GLTF"), 1000.0);
    EXPECT_EQ(defaultUnitScale("implant.Glb"), 1000.0);
    EXPECT_EQ(defaultUnitScale("implant.STL"), 1.0);
    EXPECT_TRUE(isMeshFileName("IMPLANT.PLY"));
    EXPECT_FALSE(isMeshFileName("head.nii"));
}
