// The command line as a user meets it: exit codes, messages, and no output
// file left behind when the input is bad.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

struct Result {
    int code;
    std::string output;
};

Result run(const std::string& arguments) {
    std::string command = std::string(DOVETAIL_BINARY) + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string output;
    char buffer[512];
    while (fgets(buffer, sizeof(buffer), pipe)) output += buffer;
    int status = pclose(pipe);
    return {WEXITSTATUS(status), output};
}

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
    Result r = run("render " + scene.string() + " -o " + (folder / "out.png").string() + " --stats " +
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
    Result r = run("render " + scene.string() + " -o " + out.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("bad_color.json: meshes[0].color: expected 4 numbers"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, UnknownKeyIsAnError) {
    fs::path folder = temporaryFolder();
    std::string text = kGoodScene;
    text.replace(text.find("\"slices\""), 8, "\"slises\"");
    Result r = run("render " + writeScene(folder, "typo.json", text).string() + " -o " + (folder / "t.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("render.slises: unknown key"), std::string::npos) << r.output;
}

TEST(Cli, NonFiniteVertexNamesMeshAndTriangle) {
    fs::path folder = temporaryFolder();
    // JSON has no NaN or Inf: an overflowing literal is a JSON error...
    std::string text = kGoodScene;
    text.replace(text.find("[16, 16, 8]"), 11, "[16, 1e999, 8]");
    Result r = run("render " + writeScene(folder, "inf.json", text).string() + " -o " + (folder / "i.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("inf.json: not valid JSON"), std::string::npos) << r.output;
    // ...a transform that overflows a vertex names the mesh and triangle...
    text = kGoodScene;
    const std::string color = "\"color\": [0, 1, 0, 0.5]";
    text.replace(text.find(color), color.size(),
                 "\"color\": [0, 1, 0, 0.5], \"transform\": {\"scale\": [1e300, 1e300, 1e300]}");
    text.replace(text.find("[16, 16, 8]"), 11, "[16, 1e300, 8]");
    r = run("render " + writeScene(folder, "huge.json", text).string() + " -o " + (folder / "h.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("meshes[0]: triangle 0 of mesh 'plate' has a non-finite vertex"), std::string::npos)
        << r.output;
    // ...and so does a NaN in a mesh file.
    std::ofstream(folder / "nan.stl") << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                         "vertex 1 0 0\nvertex nan 1 0\nendloop\nendfacet\nendsolid x\n";
    text = kGoodScene;
    size_t begin = text.find("\"triangles\"");
    text.replace(begin, text.find("]],", begin) + 2 - begin, "\"file\": \"nan.stl\"");
    r = run("render " + writeScene(folder, "nan.json", text).string() + " -o " + (folder / "n.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("nan.stl: triangle 0: non-finite vertex"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(folder / "n.png"));
}

TEST(Cli, TruncatedSceneIsRejectedCleanly) {
    fs::path folder = temporaryFolder();
    std::string text = kGoodScene;
    Result r = run("render " + writeScene(folder, "cut.json", text.substr(0, text.size() / 2)).string() +
                   " -o " + (folder / "c.png").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("cut.json: not valid JSON"), std::string::npos) << r.output;
}

TEST(Cli, UnknownBackendListsTheValidOnes) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    Result r = run("render " + scene.string() + " -o " + (folder / "b.png").string() + " --backend vulkan");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.output.find("valid: auto, osmesa, egl, glfw"), std::string::npos) << r.output;
}

TEST(Cli, VerbosePrintsTheRenderer) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    Result r = run("render " + scene.string() + " -o " + (folder / "v.pfm").string() + " --backend osmesa --verbose");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("GL_RENDERER"), std::string::npos);
    EXPECT_TRUE(fs::exists(folder / "v.pfm"));
}

// The EGL backend renders the same image as OSMesa where both are llvmpipe.
TEST(Cli, EglBackendMatchesOsmesa) {
    fs::path folder = temporaryFolder();
    fs::path scene = writeScene(folder, "good.json", kGoodScene);
    Result osmesa = run("render " + scene.string() + " -o " + (folder / "o.pfm").string() + " --backend osmesa");
    Result egl = run("render " + scene.string() + " -o " + (folder / "e.pfm").string() + " --backend egl --verbose");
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
        Result r = run("render " + entry.path().string() + " -o " + (folder / "s.png").string() +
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
    Result r = run("render " + scene.string() + " -o " + (folder / "gap.png").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("dovetail render: warning: volumes[0]"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("missing slices: a gap of 5 mm"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(folder / "gap.png"));
}
