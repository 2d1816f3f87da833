// The command line as a user meets it: exit codes, messages, and no output
// file left behind when the input is bad.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/app/run_dovetail.h"

namespace fs = std::filesystem;

namespace {

using Result = dovetail::test::CommandResult;
using dovetail::test::runDovetail;

fs::path temporaryFolder() {
    fs::path folder = fs::temp_directory_path() / ("dovetail_cli_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    return folder;
}

fs::path writeScene(const fs::path& folder, const std::string& name, const std::string& text) {
    fs::path path = folder / name;
    std::ofstream(path) << text;
    return path;
}

const char* kGoodScene = R"({
  "volumes": [{"procedural": {"kind": "sphere", "dims": [16, 16, 16], "value": 1},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 0.5, 0.2, 0.2]]}}],
  "meshes": [{"name": "plate", "triangles": [[0, 0, 8], [16, 0, 8], [16, 16, 8]], "color": [0, 1, 0, 0.5]}],
  "camera": {"eye": [8, 8, 60], "center": [8, 8, 8], "fov_deg": 30},
  "render": {"width": 32, "height": 32, "slices": 16}
})";

}  // namespace

TEST(Cli, RendersAPngAndStats) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    Result r = runDovetail("render " + scene.string() + " -o " + (folder / "out.png").string() + " --stats " +
                   (folder / "stats.json").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(folder / "out.png"));
    std::ifstream stats(folder / "stats.json");
    std::string text((std::istreambuf_iterator<char>(stats)), {});
    EXPECT_NE(text.find("\"triangles_drawn\""), std::string::npos);
    EXPECT_NE(text.find("\"translucent_triangles\": 1"), std::string::npos);
    EXPECT_NE(text.find("\"slices\": 16"), std::string::npos);
}

TEST(Cli, BadFieldNamesItsJsonPathAndLeavesNoImage) {
    fs::path folder = temporaryFolder();
    std::string text = kGoodScene;
    text.replace(text.find("[0, 1, 0, 0.5]"), 14, "[0, 1, 0]");
    fs::path scene = writeScene(folder, "bad_color.json", text);
    fs::path out = folder / "bad.png";
    Result r = runDovetail("render " + scene.string() + " -o " + out.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("bad_color.json: meshes[0].color: expected 4 numbers"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, UnknownKeyIsAnError) {
    fs::path folder = temporaryFolder();
    std::string text = kGoodScene;
    text.replace(text.find("\"slices\""), 8, "\"slises\"");
    Result r = runDovetail("render " + writeScene(folder, "typo.json", text).string() + " -o " + (folder / "t.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("render.slises: unknown key"), std::string::npos) << r.output;
}

TEST(Cli, NonFiniteVertexNamesMeshAndTriangle) {
    fs::path folder = temporaryFolder();
    // JSON has no NaN or Inf: an overflowing literal is a JSON error...
    std::string text = kGoodScene;
    text.replace(text.find("[16, 16, 8]"), 11, "[16, 1e999, 8]");
    Result r = runDovetail("render " + writeScene(folder, "inf.json", text).string() + " -o " + (folder / "i.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("inf.json: not valid JSON"), std::string::npos) << r.output;
    // ...a transform that overflows a vertex names the mesh and triangle...
    text = kGoodScene;
    const std::string color = "\"color\": [0, 1, 0, 0.5]";
    text.replace(text.find(color), color.size(),
                 "\"color\": [0, 1, 0, 0.5], \"transform\": {\"scale\": [1e300, 1e300, 1e300]}");
    text.replace(text.find("[16, 16, 8]"), 11, "[16, 1e300, 8]");
    r = runDovetail("render " + writeScene(folder, "huge.json", text).string() + " -o " + (folder / "h.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("meshes[0]: triangle 0 of mesh 'plate' has a non-finite vertex"), std::string::npos)
        << r.output;
    // ...and so does a NaN in a mesh file.
    std::ofstream(folder / "nan.stl") << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                         "vertex 1 0 0\nvertex nan 1 0\nendloop\nendfacet\nendsolid x\n";
    text = kGoodScene;
    size_t begin = text.find("\"triangles\"");
    text.replace(begin, text.find("]],", begin) + 2 - begin, "\"file\": \"nan.stl\"");
    r = runDovetail("render " + writeScene(folder, "nan.json", text).string() + " -o " + (folder / "n.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("nan.stl: triangle 0: non-finite vertex"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(folder / "n.png"));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// Values that rendered garbage with exit 0 (or failed after loading): each is
// refused with exit 2, the file and field (or option) named, no image left.
TEST(Cli, AbsurdValuesAreRefusedAndLeaveNoImage) {
    fs::path folder = temporaryFolder();
    struct Case {
        std::string scene, arguments, message;
    };
    const std::string fov = "\"fov_deg\": 30";
    const Case cases[] = {
        {replaced(kGoodScene, fov, "\"fov_deg\": 0.001"), "", "absurd.json: camera.fov_deg: expected degrees from 1 to 170"},
        {replaced(kGoodScene, fov, "\"fov_deg\": 179.9"), "", "absurd.json: camera.fov_deg: expected degrees from 1 to 170"},
        {replaced(kGoodScene, fov, "\"ortho_height\": 1e-9"), "", "absurd.json: camera.ortho_height: expected at least"},
        {replaced(kGoodScene, fov, "\"up\": [0, 0, 1]"), "", "absurd.json: camera.up: parallel to the view direction"},
        {replaced(kGoodScene, fov, "\"fov_deg\": NaN"), "", "absurd.json: not valid JSON at camera.fov_deg"},
        {replaced(kGoodScene, "\"slices\": 16", "\"slices\": 16, \"msaa\": 4, \"intra_slab_order\": \"per-pixel\""), "",
         "absurd.json: render: intra_slab_order per-pixel needs msaa 1"},
        {replaced(kGoodScene, "[1, 1, 0.5, 0.2, 0.2]", "[1e-50, 1, 0.5, 0.2, 0.2]"), "",
         "absurd.json: volumes[0].transfer_function.points[1][0]: 1e-50 from the scalar before it"},
        {replaced(kGoodScene, "0.2]]}", "0.2]], \"unit_distance\": 1e-50}"), "",
         "absurd.json: volumes[0].transfer_function.unit_distance: expected a number from 1e-06 to 1e+06 (mm)"},
        {replaced(kGoodScene, "\"value\": 1", "\"value\": 1e300"), "",
         "absurd.json: volumes[0].procedural.value: expected a number within float range"},
        {replaced(kGoodScene, "\"value\": 1},", "\"value\": 1}, \"shading\": {\"diffuse\": -0.5},"), "",
         "absurd.json: volumes[0].shading.diffuse: expected a number from 0 to 10"},
        {replaced(kGoodScene, "\"value\": 1},", "\"value\": 1}, \"shading\": {\"shininess\": 0},"), "",
         "absurd.json: volumes[0].shading.shininess: expected a number from 1 to 1000"},
        {replaced(kGoodScene, "\"value\": 1},", "\"value\": 1}, \"shading\": {\"enabled\": 1},"), "",
         "absurd.json: volumes[0].shading.enabled: expected"},
        {replaced(kGoodScene, "\"value\": 1},", "\"value\": 1}, \"shading\": {\"glossy\": 1},"), "",
         "absurd.json: volumes[0].shading.glossy: unknown key"},
        {kGoodScene, "--order per-pixel --msaa 2", "intra_slab_order per-pixel needs msaa 1 (its lists are per pixel), not 2"},
        {kGoodScene, "--width 16384 --height 16384 --msaa 4", "more than 268435456 samples in all"},
        {kGoodScene, "--slices 0", "--slices: expected an integer from 1 to 16384, got '0'"},
        {kGoodScene, "--reference exact --step-fraction 1e-12",
         "--step-fraction 1e-12: 16 slices / 1e-12 is 1.6e+13 steps along a ray, more than 2147483647"},
        {kGoodScene, "--error-vs exact --slices 16384 --step-fraction 1e-6",
         "--step-fraction 1e-6: 16384 slices / 1e-06 is 1.64e+10 steps along a ray, more than 2147483647"},
        {kGoodScene, "--reference exact --step-fraction nan", "--step-fraction: expected a number, got 'nan'"},
    };
    for (const Case& c : cases) {
        fs::path scene = writeScene(folder, "absurd.json", c.scene);
        fs::path out = folder / "absurd.png";
        fs::remove(out);
        Result r = runDovetail("render " + scene.string() + " -o " + out.string() + " " + c.arguments);
        EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << "\n" << r.output;
        EXPECT_FALSE(fs::exists(out)) << c.arguments;
    }
}

// More samples than the context gives (llvmpipe gives 4 or 8, never 16) is
// refused with the reason once the context exists, before the scene is uploaded.
TEST(Cli, MsaaBeyondTheContextIsRefusedBeforeRendering) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    fs::path out = folder / "msaa.png";
    Result r = runDovetail("render " + scene.string() + " -o " + out.string() + " --msaa 16 --verbose");
    if (r.output.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "not llvmpipe: " << r.output;
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("dovetail render: msaa 16: the GL context (llvmpipe"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("samples per pixel"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    // What it does give renders.
    r = runDovetail("render " + scene.string() + " -o " + out.string() + " --msaa 4");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
}

// Every output path is checked before the work: a bad --stats path left the
// image behind after the whole render.
TEST(Cli, OutputPathsAreCheckedBeforeTheWork) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    std::ofstream(folder / "plain.txt") << "not a folder";
    const std::string image = (folder / "first.png").string(), stats = (folder / "first.json").string();
    // A wrong extension is a usage mistake (the usage follows the message); a
    // folder that is not there is the file system's: the message alone, not
    // 25 lines of usage burying it.
    struct Case {
        std::string arguments, message;
        bool usage = false;
    };
    const std::string missing = (folder / "missing").string();
    const Case cases[] = {
        {"-o " + image + " --stats " + missing + "/s.json",
         "--stats " + missing + "/s.json: the folder " + missing + " does not exist"},
        {"-o " + image + " --stats " + (folder / "plain.txt/s.json").string(),
         "--stats " + (folder / "plain.txt/s.json").string() + ": " + (folder / "plain.txt").string() + " is not a folder"},
        {"-o " + image + " --stats " + (folder / "s.txt").string(),
         "--stats " + (folder / "s.txt").string() + ": expected a .json file", true},
        {"-o " + missing + "/out.png --stats " + stats, "-o " + missing + "/out.png: the folder " + missing + " does not exist"},
        {"-o " + folder.string() + "/ --stats " + stats, "-o " + folder.string() + "/: expected a .png or .pfm file", true},
        {"-o " + (folder / "out.jpg").string(), "-o " + (folder / "out.jpg").string() + ": expected a .png or .pfm file",
         true},
    };
    for (const Case& c : cases) {
        fs::remove(image);
        fs::remove(stats);
        Result r = runDovetail("render " + scene.string() + " " + c.arguments);
        EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << "\n" << r.output;
        EXPECT_EQ(r.output.find("--width W --height H") != std::string::npos, c.usage) << c.arguments << "\n" << r.output;
        EXPECT_FALSE(fs::exists(image)) << c.arguments;
        EXPECT_FALSE(fs::exists(stats)) << c.arguments;
    }
    // A folder nobody may write in (only where permissions bind: not for root).
    fs::path locked = folder / "locked";
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    if (::access(locked.c_str(), W_OK) != 0) {
        Result r = runDovetail("render " + scene.string() + " -o " + image + " --stats " + (locked / "s.json").string());
        EXPECT_EQ(r.code, 2) << r.output;
        EXPECT_NE(r.output.find("cannot write in " + locked.string()), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(image));
    }
    fs::permissions(locked, fs::perms::owner_all);
    // Linux's /proc takes no new file, from root either: the probe, not the permission bits, tells.
    if (fs::is_directory("/proc/self")) {
        Result r = runDovetail("render " + scene.string() + " -o /proc/dovetail.png --stats " + stats);
        EXPECT_EQ(r.code, 2) << r.output;
        EXPECT_NE(r.output.find("-o /proc/dovetail.png: cannot write in /proc"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(stats));
    }
    // A capital extension is the same format.
    Result r = runDovetail("render " + scene.string() + " -o " + (folder / "UPPER.PNG").string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(folder / "UPPER.PNG"));
    // compare's heatmap likewise.
    r = runDovetail("compare " + (folder / "UPPER.PNG").string() + " " + (folder / "UPPER.PNG").string() + " --heatmap " +
            missing + "/h.png");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("--heatmap " + missing + "/h.png: the folder " + missing + " does not exist"),
              std::string::npos) << r.output;
}

// view's options are parsed strictly and its screenshot path checked before a
// window opens (atoi read "abc" as 0 frames: a viewer that never stops).
TEST(Cli, ViewRefusesBadOptionsBeforeOpeningAWindow) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    const std::string shot = (folder / "shot.png").string();
    struct Case {
        std::string arguments, message;
    };
    const Case cases[] = {
        {"--frames abc --screenshot " + shot, "--frames: expected an integer from 1 to 1000000, got 'abc'"},
        {"--frames -1 --screenshot " + shot, "--frames: expected an integer from 1 to 1000000, got '-1'"},
        {"--frames 1e3 --screenshot " + shot, "--frames: expected an integer from 1 to 1000000, got '1e3'"},
        {"--frames ' 5' --screenshot " + shot, "--frames: expected an integer from 1 to 1000000, got ' 5'"},
        {"--frames 3 --screenshot " + (folder / "missing/shot.png").string(),
         "--screenshot " + (folder / "missing/shot.png").string() + ": the folder " + (folder / "missing").string() +
             " does not exist"},
        {"--frames 3 --screenshot " + (folder / "shot.bmp").string(),
         "--screenshot " + (folder / "shot.bmp").string() + ": expected a .png or .pfm file"},
        {"--screenshot " + shot, "--screenshot needs --frames N"},
        {"--frame 3", "unknown option --frame"},
    };
    for (const Case& c : cases) {
        Result r = runDovetail("view " + scene.string() + " " + c.arguments);
        EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
        EXPECT_NE(r.output.find("dovetail view: " + c.message), std::string::npos) << c.arguments << "\n" << r.output;
        EXPECT_FALSE(fs::exists(shot)) << c.arguments;
    }
    // The render command's integers likewise: no sign but '-', no spaces, nothing after.
    for (const char* width : {"+64", "' 64'", "64px", "0x40", "6.4e1"}) {
        Result r = runDovetail("render " + scene.string() + " -o " + (folder / "w.png").string() + " --width " + width);
        EXPECT_EQ(r.code, 2) << width << "\n" << r.output;
        EXPECT_NE(r.output.find("--width: expected an integer from 1 to 16384"), std::string::npos) << r.output;
    }
}

// info's --spacing: three numbers and nothing else (sscanf took "1,2,3abc").
TEST(Cli, InfoSpacingIsParsedStrictly) {
    fs::path folder = temporaryFolder();
    std::ofstream(folder / "v.raw", std::ios::binary) << std::string(8, '\1');
    std::ofstream(folder / "v.json") << R"({"raw": "v.raw", "dims": [2, 2, 2], "type": "uint8"})";
    const std::string volume = (folder / "v.json").string();
    EXPECT_EQ(runDovetail("info " + volume + " --spacing 1,2,3").code, 0);
    for (const char* spacing : {"1,2,3abc", "1,2", "1,2,3,4", "1,,2,3", "1,-2,3", "1,nan,3", "' 1,2,3'"}) {
        Result r = runDovetail("info " + volume + " --spacing " + spacing);
        EXPECT_EQ(r.code, 2) << spacing << "\n" << r.output;
        EXPECT_NE(r.output.find("--spacing: expected three positive numbers, SX,SY,SZ"), std::string::npos)
            << spacing << "\n" << r.output;
    }
}

// make-samples checks its folder and reads its MRI before writing anything.
TEST(Cli, MakeSamplesChecksItsInputsFirst) {
    fs::path folder = temporaryFolder();
    std::ofstream(folder / "plain.txt") << "not a folder";
    Result r = runDovetail("make-samples " + (folder / "plain.txt/samples").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("dovetail make-samples: " + (folder / "plain.txt/samples").string() +
                            ": cannot create the folder"),
              std::string::npos)
        << r.output;
    fs::path samples = folder / "samples";
    r = runDovetail("make-samples " + samples.string() + " --mri " + (folder / "no_such.nii.gz").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_FALSE(fs::exists(samples / "cranial_plate.stl")) << r.output;
}

TEST(Cli, TruncatedSceneIsRejectedCleanly) {
    fs::path folder = temporaryFolder();
    std::string text = kGoodScene;
    Result r = runDovetail("render " + writeScene(folder, "cut.json", text.substr(0, text.size() / 2)).string() +
                   " -o " + (folder / "c.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("cut.json: not valid JSON"), std::string::npos) << r.output;
}

TEST(Cli, UnknownBackendListsTheValidOnes) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    Result r = runDovetail("render " + scene.string() + " -o " + (folder / "b.png").string() + " --backend vulkan");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("valid: auto, osmesa, egl, glfw"), std::string::npos) << r.output;
}

TEST(Cli, VerbosePrintsTheRenderer) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    Result r = runDovetail("render " + scene.string() + " -o " + (folder / "v.pfm").string() + " --backend osmesa --verbose");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("GL_RENDERER"), std::string::npos);
    EXPECT_TRUE(fs::exists(folder / "v.pfm"));
}

// The EGL backend renders the same image as OSMesa where both are llvmpipe.
TEST(Cli, EglBackendMatchesOsmesa) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    Result osmesa = runDovetail("render " + scene.string() + " -o " + (folder / "o.pfm").string() + " --backend osmesa");
    Result egl = runDovetail("render " + scene.string() + " -o " + (folder / "e.pfm").string() + " --backend egl --verbose");
    ASSERT_EQ(osmesa.code, 0) << osmesa.output;
    if (egl.code != 0) GTEST_SKIP() << "no EGL display here: " << egl.output;
    if (egl.output.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "EGL is not llvmpipe here";
    std::ifstream a(folder / "o.pfm", std::ios::binary), b(folder / "e.pfm", std::ios::binary);
    std::string bytesA((std::istreambuf_iterator<char>(a)), {}), bytesB((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(bytesA, bytesB);
}

TEST(Cli, EverySampleSceneRenders) {
    fs::path folder = temporaryFolder();
    int scenes = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(DOVETAIL_SOURCE) / "sample_data/scenes")) {
        if (entry.path().extension() != ".json") continue;
        ++scenes;
        Result r = runDovetail("render " + entry.path().string() + " -o " + (folder / "s.png").string() +
                       " --width 64 --height 64 --slices 32");
        EXPECT_EQ(r.code, 0) << entry.path() << ": " << r.output;
    }
    EXPECT_GT(scenes, 0);
}

// A reader's warning for a volume read through a scene (here: a DICOM series
// with a slice missing) reaches the user on stderr, and the image is made.
TEST(Cli, RenderPrintsTheReadersWarnings) {
    fs::path series = fs::path("/usr/lib/python3/dist-packages/pydicom/data/test_files/dicomdirtests/98892001/CT5N");
    if (!fs::exists(series)) GTEST_SKIP() << series << " is not installed (./run installs python3-pydicom)";
    fs::path folder = temporaryFolder() / "gap";
    fs::create_directories(folder);
    // 5 slices 2.5 mm apart (z 8.76 down to -1.24): leave out the middle one.
    for (const char* name : {"2062", "2392", "3023", "3353"})
        fs::copy_file(series / name, folder / name, fs::copy_options::overwrite_existing);
    fs::path scene = writeScene(folder.parent_path(), "gap.json", R"({
      "volumes": [{"file": "gap", "transfer_function": {"points": [[-1024, 0, 0, 0, 0], [1000, 1, 1, 1, 0.5]]}}],
      "camera": {"eye": [0, 0, 300], "center": [0, 0, 0], "fov_deg": 30},
      "render": {"width": 16, "height": 16, "slices": 8}
    })");
    Result r = runDovetail("render " + scene.string() + " -o " + (folder / "gap.png").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("dovetail render: warning: volumes[0]"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("missing slices: a gap of 5 mm"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(folder / "gap.png"));
}
