// One limit on the number of volumes (kMaxVolumes, scene/scene.h) in every
// place: a scene file with more is refused naming the field (exit 2, no image
// written), and both renderers throw if handed more in memory, where the
// reference used to drop every volume after the 16th without a word.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/app/run_dovetail.h"

#include "io/input_error.h"
#include "io/scene_file.h"
#include "render/reference/reference_renderer.h"
#include "tests/render/gl_test_support.h"

using namespace dovetail;
using namespace dovetail::testing;

namespace fs = std::filesystem;

namespace {

// `count` thin gel slabs side by side, each its own volume, seen head-on.
Scene slabsScene(size_t count) {
    Scene scene = headOnScene(8, 16, true);
    for (size_t i = 0; i < count; ++i) {
        Volume volume = gelBox({0.5, 0.5, 0.5}, 0.0005);  // optical depth 0.032 each
        volume.transform[3] = glm::dvec4(0.0, 0.0, -double(i), 1.0);
        scene.volumes.push_back(volume);
    }
    return scene;
}

std::string sceneText(size_t volumes) {
    std::string text = R"({"volumes": [)";
    for (size_t i = 0; i < volumes; ++i)
        text += std::string(i ? ", " : "") +
                R"({"procedural": {"kind": "box", "dims": [4, 4, 4]}, "transfer_function": {"points": [[0, 1, 1, 1, 0.1]]}})";
    return text + R"(], "camera": {"eye": [2, 2, 30], "center": [2, 2, 2]}, "render": {"width": 8, "height": 8}})";
}

fs::path writeScene(const std::string& name, size_t volumes) {
    fs::path folder = fs::temp_directory_path() / ("dovetail_volume_limit_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    fs::path path = folder / name;
    std::ofstream(path) << sceneText(volumes);
    return path;
}

}  // namespace

TEST(VolumeLimit, SceneFilesRefuseMoreThanTheLimitNamingTheField) {
    fs::path most = writeScene("most.json", kMaxVolumes), over = writeScene("over.json", kMaxVolumes + 1);
    EXPECT_EQ(loadSceneFile(most.string()).volumes.size(), kMaxVolumes);
    try {
        loadSceneFile(over.string());
        FAIL() << "a scene with " << kMaxVolumes + 1 << " volumes was read";
    } catch (const InputError& error) {
        std::string message = error.what();
        EXPECT_NE(message.find("over.json"), std::string::npos) << message;
        EXPECT_NE(message.find("volumes"), std::string::npos) << message;
        EXPECT_NE(message.find("at most " + std::to_string(kMaxVolumes)), std::string::npos) << message;
    }
}

TEST(VolumeLimit, RenderExitsWithCode2AndWritesNothing) {
    fs::path over = writeScene("over_cli.json", kMaxVolumes + 1);
    fs::path image = over.parent_path() / "over.png";
    for (const char* mode : {"", " --reference exact", " --error-vs exact"}) {
        fs::remove(image);
        auto [code, output] = dovetail::test::runDovetail("render " + over.string() + " -o " + image.string() + mode);
        EXPECT_EQ(code, 2) << mode << ": " << output;
        EXPECT_NE(output.find("volumes"), std::string::npos) << output;
        EXPECT_FALSE(fs::exists(image)) << mode;
    }
}

TEST(VolumeLimit, BothRenderersTakeTheLimitAndThrowBeyondIt) {
    Scene most = slabsScene(kMaxVolumes), over = slabsScene(kMaxVolumes + 1);
    // At the limit both render, and the last volume is there: the GL image
    // and the slab reference (the same slices) see the same medium, within
    // float32 (2e-4, as in reference_test.cpp), and one volume less shows.
    ReferenceOptions slab;
    slab.mode = ReferenceMode::Slab;
    Image gl = render(most), reference = renderReference(most, slab);
    Image fewerReference = renderReference(slabsScene(kMaxVolumes - 1), slab);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(gl.at(4, 4)[c], reference.at(4, 4)[c], 2e-4);
        EXPECT_GT(std::abs(reference.at(4, 4)[c] - fewerReference.at(4, 4)[c]), 1e-3);
    }
    EXPECT_THROW(render(over), std::invalid_argument);
    EXPECT_THROW(renderReference(over, ReferenceOptions{}), std::invalid_argument);
}
