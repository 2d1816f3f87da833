#pragma once
// The edit test scene (edit_test_scene.h's objects) as a file, for sessions,
// which name their scene file and its hash.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace dovetail::testing {

inline const char* const kSessionSceneText = R"({
  "volumes": [
    {"name": "ct", "procedural": {"kind": "box", "dims": [4, 4, 4]},
     "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]}},
    {"name": "mr", "procedural": {"kind": "sphere", "dims": [4, 4, 4]},
     "transfer_function": {"points": [[0, 0, 0, 0, 0]]}}
  ],
  "meshes": [
    {"name": "plate", "procedural": {"kind": "box", "size": [4, 3, 1]}, "color": [1, 0.5, 0.25, 0.5]},
    {"name": "screw", "triangles": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "lit": false}
  ],
  "camera": {"eye": [0, 0, 50], "center": [0, 0, 0]}
})";

// A fresh folder for one test.
inline std::filesystem::path sessionScratch(const std::string& name) {
    std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                   ("dovetail_session_" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline std::string writeText(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

inline std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace dovetail::testing
