#pragma once
// A study laid out as on disk for the plan tests: ROOT/data/ct.json (a raw
// volume and its sidecar), ROOT/meshes/plate.stl, ROOT/scenes/scene.json
// naming them relatively, beside a procedural volume, a triangle mesh and a
// procedural mesh.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/stl_file.h"
#include "scene/procedural.h"

namespace dovetail::testing {

// An empty folder of the test program's own.
inline std::filesystem::path planScratch(const std::string& name) {
    namespace fs = std::filesystem;
    fs::path folder = fs::temp_directory_path() / ("dovetail_plan_" + std::to_string(::getpid())) / name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

inline const char* kPlanTestScene = R"({
  "volumes": [
    {"name": "ct", "file": "../data/ct.json", "transform": {"translate": [-4, -4, -8]},
     "transfer_function": {"points": [[-1000, 0, 0, 0, 0], [1000, 1, 0.9, 0.8, 0.3]]}},
    {"name": "shell", "procedural": {"kind": "shell", "dims": [24, 24, 24], "spacing": [0.5, 0.5, 0.5],
                                     "value": 2, "radius": 5, "thickness": 1.5},
     "transform": {"translate": [-6, -6, -6]},
     "transfer_function": {"points": [[0, 0, 0, 0, 0], [2, 0.2, 0.5, 1, 0.4]], "unit_distance": 0.5}}
  ],
  "meshes": [
    {"name": "plate", "file": "../meshes/plate.stl", "units": "cm", "color": [0.25, 0.65, 1, 0.45]},
    {"name": "pin", "triangles": [[0, 0, 3], [2, 0, -1], [0, 2, -1], [0, 0, 3], [0, 2, -1], [-2, -1, -1],
                                  [0, 0, 3], [-2, -1, -1], [2, 0, -1], [2, 0, -1], [-2, -1, -1], [0, 2, -1]],
     "color": [1, 0.8, 0.2, 0.6], "lit": false},
    {"name": "ring", "procedural": {"kind": "torus", "radius": 4, "tube_radius": 1, "segments": 24, "rings": 8},
     "transform": {"translate": [0, 0, 2], "rotate_deg": [30, 0, 0]}, "color": [0.9, 0.3, 0.3, 0.5]}
  ],
  "camera": {"eye": [30, 20, 40], "center": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 30},
  "background": [0.05, 0.05, 0.1],
  "render": {"width": 64, "height": 64, "slices": 48}
})";

// Writes the study under `root`; returns the scene file's path.
inline std::string writePlanTestStudy(const std::filesystem::path& root) {
    namespace fs = std::filesystem;
    fs::create_directories(root / "data");
    fs::create_directories(root / "meshes");
    fs::create_directories(root / "scenes");
    std::vector<int16_t> voxels;
    for (int i = 0; i < 8 * 8 * 8; ++i) voxels.push_back(static_cast<int16_t>((i * 37) % 2000 - 1000));
    std::ofstream(root / "data" / "ct.raw", std::ios::binary)
        .write(reinterpret_cast<const char*>(voxels.data()), static_cast<std::streamsize>(voxels.size() * 2));
    std::ofstream(root / "data" / "ct.json")
        << R"({"raw": "ct.raw", "dims": [8, 8, 8], "type": "int16", "spacing": [1, 1, 2], "modality": "CT"})";
    Mesh plate;
    ProceduralMesh box;
    box.shape = MeshShape::Box;
    box.size = {0.6, 0.4, 0.1};  // cm: the scene reads it as 6 x 4 x 1 mm
    generateMesh(box, plate);
    writeStlFile(plate, (root / "meshes" / "plate.stl").string());
    std::ofstream(root / "scenes" / "scene.json") << kPlanTestScene;
    return (root / "scenes" / "scene.json").string();
}

}  // namespace dovetail::testing
