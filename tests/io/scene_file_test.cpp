#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "io/input_error.h"
#include "io/scene_file.h"

using namespace dovetail;

namespace {
std::string errorOf(const std::string& text) {
    try {
        parseSceneText(text, "scene.json", ".");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}
const std::string kCamera = R"("camera": {"eye": [0, 0, 10], "center": [0, 0, 0]})";
}  // namespace

TEST(SceneFile, DefaultsForEveryRenderKeyLeftOut) {
    Scene scene = parseSceneText("{" + kCamera + "}", "scene.json", ".");
    EXPECT_EQ(scene.render.width, 512);
    EXPECT_EQ(scene.render.slices, 256);
    EXPECT_EQ(scene.render.msaa, 1);
    EXPECT_EQ(scene.render.intraSlabOrder, IntraSlabOrder::None);
    EXPECT_EQ(scene.camera.projection, Projection::Perspective);
}

TEST(SceneFile, ReadsVolumesMeshesAndTransforms) {
    Scene scene = parseSceneText(R"({
      "volumes": [{"name": "ct", "procedural": {"kind": "box", "dims": [4, 5, 6], "spacing": [1, 2, 3]},
                   "transform": [[1,0,0,10],[0,1,0,20],[0,0,1,30],[0,0,0,1]],
                   "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]], "unit_distance": 2}}],
      "meshes": [{"name": "q", "procedural": {"kind": "quad", "size": [2, 4]},
                  "transform": {"translate": [1, 2, 3], "rotate_deg": [0, 0, 90], "scale": [2, 2, 2]},
                  "color": [1, 0, 0, 0.5], "lit": false}],
      "camera": {"eye": [0, 0, 10], "center": [0, 0, 0], "ortho_height": 50},
      "background": [0.1, 0.2, 0.3],
      "render": {"width": 64, "height": 32, "slices": 10, "msaa": 4, "intra_slab_order": "none"}
    })", "scene.json", ".");
    ASSERT_EQ(scene.volumes.size(), 1u);
    const Volume& v = scene.volumes[0];
    EXPECT_EQ(v.dims, glm::ivec3(4, 5, 6));
    auto corners = v.worldCorners();
    EXPECT_NEAR(corners[7].x, 14.0, 1e-12);   // 10 + 4 * 1
    EXPECT_NEAR(corners[7].y, 30.0, 1e-12);   // 20 + 5 * 2
    EXPECT_NEAR(corners[7].z, 48.0, 1e-12);   // 30 + 6 * 3
    EXPECT_DOUBLE_EQ(v.transfer.unitDistance, 2.0);
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& m = scene.meshes[0];
    EXPECT_EQ(m.triangleCount(), 2u);
    glm::dvec3 p(m.transform * glm::dvec4(1, 0, 0, 1));  // x turned to y, doubled, moved
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.y, 4.0, 1e-12);
    EXPECT_NEAR(p.z, 3.0, 1e-12);
    EXPECT_TRUE(m.translucent());
    EXPECT_FALSE(m.lit);
    EXPECT_EQ(scene.camera.projection, Projection::Orthographic);
    EXPECT_EQ(scene.render.msaa, 4);
}

TEST(SceneFile, ErrorsNameTheJsonPath) {
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "meshes": [{"triangles": []}, {"triangles": []}, {"triangles": [], "color": [1, 0]}]})"),
              "scene.json: meshes[2].color: expected 4 numbers");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"width": "wide"}})"), "scene.json: render.width: expected an integer");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"msaa": 3}})"), "scene.json: render.msaa: expected 1, 2, 4, 8 or 16");
    EXPECT_EQ(errorOf(R"({"camera": {"eye": [0, 0, 10]}})"), "scene.json: camera.center: missing");
    EXPECT_NE(errorOf("{" + kCamera + R"(, "colour": 1})").find("colour: unknown key"), std::string::npos);
    EXPECT_NE(errorOf("{" + kCamera + R"(, "volumes": [{"procedural": {"kind": "box", "dims": [100000, 4, 4]}, "transfer_function": {"points": [[0,0,0,0,0]]}}]})")
                  .find("volumes[0].procedural.dims[0]: expected an integer from 1 to 4096"),
              std::string::npos);
    EXPECT_NE(errorOf("{" + kCamera + R"(, "volumes": [{"procedural": {"kind": "box", "dims": [4096, 4096, 4096]}, "transfer_function": {"points": [[0,0,0,0,0]]}}]})")
                  .find("too many voxels"),
              std::string::npos);
    EXPECT_NE(errorOf("{" + kCamera + R"(, "volumes": [{"procedural": {"kind": "box", "dims": [4, 4, 4]}, "transfer_function": {"points": [[1,0,0,0,0], [0,0,0,0,0]]}}]})")
                  .find("scalars must increase"),
              std::string::npos);
    EXPECT_NE(errorOf("{" + kCamera + R"(, "meshes": [{"triangles": [[0,0,0],[1,0,0]]}]})").find("multiple of 3"),
              std::string::npos);
}

TEST(SceneFile, NotJsonIsAnErrorNotACrash) {
    EXPECT_NE(errorOf("{\"camera\": ").find("scene.json: not valid JSON"), std::string::npos);
    EXPECT_NE(errorOf("[1, 2, 3]").find("expected an object"), std::string::npos);
    EXPECT_NE(errorOf("").find("not valid JSON"), std::string::npos);
}

// JSON has no NaN or infinity; a scene that writes them (or a literal beyond
// double range) is refused naming the field, the line and the column.
TEST(SceneFile, NonFiniteLiteralsNameTheirField) {
    // The column is that of the last character the parser read: the bad one.
    const std::string camera = "{\n\"camera\": {\"eye\": [0, 0, 10], \"center\": [0, 0, 0], ";
    EXPECT_EQ(errorOf(camera + "\"fov_deg\": NaN}}"),
              "scene.json: not valid JSON at camera.fov_deg (line 2, column 63): syntax error while parsing value - "
              "invalid literal; last read: '\"fov_deg\": N'");
    EXPECT_EQ(errorOf(camera + "\"up\": [0, -Infinity, 0]}}"),
              "scene.json: not valid JSON at camera.up[1] (line 2, column 63): syntax error while parsing value - "
              "invalid number; expected digit after '-'; last read: '-I'");
    EXPECT_EQ(errorOf(camera + "\"up\": [0, 1e999, 0]}}"),
              "scene.json: not valid JSON at camera.up[1] (line 2, column 66): number overflow parsing '1e999'");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "meshes": [{"triangles": [[0, 0, 0], [1, 0, 0], [0, 1, -1e400]]}]})"),
              "scene.json: not valid JSON at meshes[0].triangles[2][2] (line 1, column 114): number overflow "
              "parsing '-1e400'");
}

// Cameras that would render garbage with exit 0 are refused, naming the field.
TEST(SceneFile, AbsurdCamerasAreRefused) {
    auto withCamera = [](const std::string& camera) {
        // A 16 mm plate 8 mm off the view axis at its far corner: the scene's reach across the view.
        return errorOf(R"({"meshes": [{"triangles": [[-8, -8, 0], [8, -8, 0], [8, 8, 0]]}], "camera": )" + camera + "}");
    };
    const std::string eye = R"("eye": [0, 0, 50], "center": [0, 0, 0])";
    EXPECT_EQ(withCamera("{" + eye + R"(, "fov_deg": 30})"), "");
    EXPECT_EQ(withCamera("{" + eye + R"(, "fov_deg": 1})"), "");
    EXPECT_EQ(withCamera("{" + eye + R"(, "fov_deg": 170})"), "");
    EXPECT_EQ(withCamera("{" + eye + R"(, "fov_deg": 0.5})"), "scene.json: camera.fov_deg: expected degrees from 1 to 170");
    EXPECT_EQ(withCamera("{" + eye + R"(, "fov_deg": 175})"), "scene.json: camera.fov_deg: expected degrees from 1 to 170");
    // The plate reaches 8 sqrt(2) = 11.3 mm from the view axis: the view must be at least 11.3 / 1024 mm high.
    EXPECT_EQ(withCamera("{" + eye + R"(, "ortho_height": 0.0111})"), "");
    EXPECT_NE(withCamera("{" + eye + R"(, "ortho_height": 0.0110})")
                  .find("scene.json: camera.ortho_height: expected at least 0.011 mm"),
              std::string::npos);
    EXPECT_NE(withCamera("{" + eye + R"(, "ortho_height": 1e-300})").find("camera.ortho_height: expected at least"),
              std::string::npos);
    EXPECT_EQ(withCamera("{" + eye + R"(, "ortho_height": 2e12})"),
              "scene.json: camera.ortho_height: expected at most 1e+12 mm");
    // up along the view direction leaves the image's roll undefined; 0.01 rad off it is fine, 1e-4 is not.
    EXPECT_EQ(withCamera("{" + eye + R"(, "up": [0, 0, 1]})"),
              "scene.json: camera.up: parallel to the view direction (expected an angle of at least 0.001 rad)");
    EXPECT_EQ(withCamera("{" + eye + R"(, "up": [1e-4, 0, -1]})"),
              "scene.json: camera.up: parallel to the view direction (expected an angle of at least 0.001 rad)");
    EXPECT_EQ(withCamera("{" + eye + R"(, "up": [0.01, 0, -1]})"), "");
    EXPECT_EQ(withCamera(R"({"eye": [0, 0, 2e12], "center": [0, 0, 0]})"),
              "scene.json: camera.eye[2]: expected a coordinate within 1e+12 mm of the origin");
    EXPECT_EQ(withCamera(R"({"eye": [0, 0, 5], "center": [0, 0, 5]})"), "scene.json: camera.center: equals the eye");
}

// Settings each valid alone but not together are refused before anything is read or drawn.
TEST(SceneFile, RenderSettingsThatExcludeEachOther) {
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"msaa": 4, "intra_slab_order": "per-pixel"}})"),
              "scene.json: render: intra_slab_order per-pixel needs msaa 1 (its lists are per pixel), not 4");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"msaa": 1, "intra_slab_order": "per-pixel"}})"), "");
    // 2^28 samples in all (5 GiB of float target) is the most.
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"width": 8192, "height": 8192, "msaa": 4}})"), "");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"width": 16384, "height": 16384, "msaa": 2}})"),
              "scene.json: render: 16384 x 16384 pixels x 2 samples is more than 268435456 samples in all "
              "(the float target takes 20 bytes a sample)");
}

// Numbers finite in double but not in the float the GPU computes with (or far
// beyond any scene) rendered NaN or garbage with exit 0.
TEST(SceneFile, NumbersBeyondFloatOrWorldRangeAreRefused) {
    auto withVolume = [](const std::string& procedural, const std::string& points, const std::string& extra) {
        return errorOf("{" + kCamera + R"(, "volumes": [{"procedural": {"kind": "sphere", "dims": [4, 4, 4])" +
                       procedural + R"(}, "transfer_function": {"points": )" + points + "}" + extra + "}]}");
    };
    const std::string ramp = "[[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]";
    EXPECT_EQ(withVolume("", ramp, ""), "");
    EXPECT_EQ(withVolume("", "[[0, 0, 0, 0, 0], [1e-30, 1, 1, 1, 0.5]]", ""), "");
    EXPECT_EQ(withVolume("", "[[0, 0, 0, 0, 0], [1e-50, 1, 1, 1, 0.5]]", ""),
              "scene.json: volumes[0].transfer_function.points[1][0]: 1e-50 from the scalar before it "
              "(expected at least 2.94e-39: the GPU takes 1 / the gap in float)");
    EXPECT_EQ(withVolume("", "[[0, 0, 0, 0, 0], [1e39, 1, 1, 1, 0.5]]", ""),
              "scene.json: volumes[0].transfer_function.points[1][0]: expected a number within float range (3.4e+38)");
    // The noise lattice is indexed by int: 4096 voxels / 1e-9 would overflow it.
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "volumes": [{"procedural": {"kind": "noise", "dims": [4, 4, 4], "feature_size": 0.001},
                      "transfer_function": {"points": [[0, 0, 0, 0, 0.5]]}}]})"),
              "");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "volumes": [{"procedural": {"kind": "noise", "dims": [4, 4, 4], "feature_size": 1e-9},
                      "transfer_function": {"points": [[0, 0, 0, 0, 0.5]]}}]})"),
              "scene.json: volumes[0].procedural.feature_size: expected at least 0.001 (voxels)");
    EXPECT_EQ(withVolume(R"(, "value": 1e300)", ramp, ""),
              "scene.json: volumes[0].procedural.value: expected a number within float range (3.4e+38)");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "volumes": [{"procedural": {"kind": "box", "dims": [4, 4, 4]},
                      "transfer_function": {"points": [[0, 0, 0, 0, 0.5]], "unit_distance": 1e-50}}]})"),
              "scene.json: volumes[0].transfer_function.unit_distance: expected a number from 1e-06 to 1e+06 (mm)");
    EXPECT_EQ(withVolume("", ramp, R"(, "transform": {"translate": [0, 2e12, 0]})"),
              "scene.json: volumes[0]: a corner lies more than 1e+12 mm from the origin (after its transform)");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "meshes": [{"triangles": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                      "transform": {"translate": [1e200, 0, 0]}}]})"),
              "scene.json: meshes[0]: triangle 0 of mesh 'mesh0' has a vertex more than 1e+12 mm from the origin "
              "(after its transform)");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "meshes": [{"triangles": [[0, 0, 0], [1, 0, 0], [0, 1e300, 0]],
                      "transform": {"scale": [1, 1e-300, 1]}}]})"),
              "scene.json: meshes[0]: triangle 0 of mesh 'mesh0' has a vertex more than 1e+12 mm from the origin "
              "(in its own frame)");
}

// A series is chosen by UID (a string) or by index: the number, or its digits.
TEST(SceneFile, SeriesIsAUidOrAnIndex) {
    auto withSeries = [](const std::string& series) {
        return errorOf("{" + kCamera + R"(, "volumes": [{"file": "no/such/folder", "series": )" + series +
                       R"(, "transfer_function": {"points": [[0, 0, 0, 0, 0]]}}]})");
    };
    // Each reaches the reader, which finds no folder.
    for (const char* series : {"1", "\"1\"", "\"1.2.840.10008.1\""})
        EXPECT_EQ(withSeries(series).find("volumes[0].series"), std::string::npos) << series << ": " << withSeries(series);
    EXPECT_EQ(withSeries("-1"), "scene.json: volumes[0].series: expected a SeriesInstanceUID (a string) or an index "
                                "(an integer from 0)");
    EXPECT_EQ(withSeries("1.5"), "scene.json: volumes[0].series: expected a SeriesInstanceUID (a string) or an index "
                                 "(an integer from 0)");
}

TEST(SceneFile, MissingFileNamesIt) {
    try {
        loadSceneFile("no/such/scene.json");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()), "no/such/scene.json: cannot open the scene file");
    }
}

// A data file the scene names that is missing or broken: the message names the
// scene file and the object's JSON path, then the data file (as resolved from
// the scene's folder) and what its reader found, so a user knows which line to fix.
TEST(SceneFile, DataFileErrorsNameTheSceneAndTheObject) {
    std::filesystem::path folder = std::filesystem::temp_directory_path() / ("dovetail_scene_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "broken.stl") << "solid x\n  facet normal 0 0 1\n";  // cut short
    const std::string function = R"("transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 1, 1, 1]]})";
    auto errorIn = [&](const std::string& objects) {
        try {
            parseSceneText("{" + kCamera + ", " + objects + "}", "plan.json", folder.string());
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string();
    };
    std::string missingMesh =
        errorIn(R"("meshes": [{"name": "a", "procedural": {"kind": "quad"}}, {"name": "plate", "file": "no_plate.stl"}])");
    EXPECT_EQ(missingMesh.rfind("plan.json: meshes[1].file: " + (folder / "no_plate.stl").string() + ": ", 0), 0u)
        << missingMesh;
    EXPECT_NE(missingMesh.find("no such mesh file"), std::string::npos) << missingMesh;
    std::string missingVolume = errorIn(R"("volumes": [{"file": "no_ct.nii", )" + function + "}]");
    EXPECT_EQ(missingVolume.rfind("plan.json: volumes[0].file: " + (folder / "no_ct.nii").string() + ": ", 0), 0u)
        << missingVolume;
    // The reader's own field stays in the message after the data file.
    std::string broken = errorIn(R"("meshes": [{"file": "broken.stl"}])");
    EXPECT_EQ(broken.rfind("plan.json: meshes[0].file: " + (folder / "broken.stl").string() + ": ", 0), 0u) << broken;
}

// What a reader found (here: an image stack without spacing, so 1 mm was
// assumed) stays with the loaded scene, naming the volume, for render and view.
TEST(SceneFile, ReaderWarningsStayWithTheScene) {
    std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("dovetail_scene_" + std::to_string(::getpid())) / "stack";
    std::filesystem::create_directories(folder);
    for (int k : {1, 2}) cv::imwrite((folder / ("slice" + std::to_string(k) + ".png")).string(), cv::Mat(4, 4, CV_8U, cv::Scalar(k)));
    Scene scene = parseSceneText("{" + kCamera + R"(, "volumes": [{"file": "stack",
        "transfer_function": {"points": [[0, 0, 0, 0, 0], [2, 1, 1, 1, 1]]}}]})",
                                 "scene.json", folder.parent_path().string());
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("volumes[0]"), std::string::npos) << scene.warnings[0];
    EXPECT_NE(scene.warnings[0].find("carries no spacing: 1 mm assumed"), std::string::npos) << scene.warnings[0];
    // With the spacing given, nothing was assumed: no warning.
    Scene spaced = parseSceneText("{" + kCamera + R"(, "volumes": [{"file": "stack", "spacing": [1, 1, 2],
        "transfer_function": {"points": [[0, 0, 0, 0, 0], [2, 1, 1, 1, 1]]}}]})",
                                  "scene.json", folder.parent_path().string());
    EXPECT_TRUE(spaced.warnings.empty());
}

// The unit and the reader go by the extension in any case: TRI.GLTF is in
// metres like tri.gltf (the glTF specification), so both give the same mm.
TEST(SceneFile, ExtensionInCapitalsKeepsTheUnit) {
    std::filesystem::path folder = std::filesystem::temp_directory_path() / ("dovetail_scene_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    // One triangle (0,0,0) (1,0,0) (0,1,0), in metres.
    const char* gltf = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "max": [1, 1, 0], "min": [0, 0, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    for (const char* name : {"tri.gltf", "TRI.GLTF", "Tri.Gltf"}) {
        std::ofstream(folder / name) << gltf;
        Scene scene = parseSceneText("{" + kCamera + R"(, "meshes": [{"file": ")" + std::string(name) + R"("}]})",
                                     "scene.json", folder.string());
        ASSERT_EQ(scene.meshes.size(), 1u);
        EXPECT_EQ(scene.meshes[0].positions[1], glm::dvec3(1000, 0, 0)) << name;  // 1 m
    }
}

TEST(SceneFile, PreintegrationIsABooleanOffByDefault) {
    EXPECT_FALSE(parseSceneText("{" + kCamera + "}", "scene.json", ".").render.preintegration);
    EXPECT_TRUE(parseSceneText("{" + kCamera + R"(, "render": {"preintegration": true}})", "scene.json", ".")
                    .render.preintegration);
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"preintegration": 1}})"),
              "scene.json: render.preintegration: expected true or false");
}

TEST(SceneFile, PreintegrationSubstepsAreRampsPerShareTwoByDefault) {
    EXPECT_EQ(parseSceneText("{" + kCamera + "}", "scene.json", ".").render.preintegrationSubsteps, 2);
    EXPECT_EQ(parseSceneText("{" + kCamera + R"(, "render": {"preintegration_substeps": 8}})", "scene.json", ".")
                  .render.preintegrationSubsteps,
              8);
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"preintegration_substeps": 0}})"),
              "scene.json: render.preintegration_substeps: expected an integer from 1 to 64");
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"preintegration_substeps": 2.5}})"),
              "scene.json: render.preintegration_substeps: expected an integer");
}

TEST(SceneFile, EarlyTerminationIsABooleanOffByDefault) {
    EXPECT_FALSE(parseSceneText("{" + kCamera + "}", "scene.json", ".").render.earlyTermination);
    EXPECT_TRUE(parseSceneText("{" + kCamera + R"(, "render": {"early_termination": true}})", "scene.json", ".")
                    .render.earlyTermination);
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"early_termination": "yes"}})"),
              "scene.json: render.early_termination: expected true or false");
}

TEST(SceneFile, EmptySpaceSkippingIsABooleanOffByDefault) {
    EXPECT_FALSE(parseSceneText("{" + kCamera + "}", "scene.json", ".").render.emptySpaceSkipping);
    EXPECT_TRUE(parseSceneText("{" + kCamera + R"(, "render": {"empty_space_skipping": true}})", "scene.json", ".")
                    .render.emptySpaceSkipping);
    EXPECT_EQ(errorOf("{" + kCamera + R"(, "render": {"empty_space_skipping": 1}})"),
              "scene.json: render.empty_space_skipping: expected true or false");
}
