#include "tests/render/counted_frame.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "io/scene_file.h"
#include "render/slab_renderer.h"
#include "tests/render/gl_test_support.h"

namespace dovetail::testing {

CountedFrame renderCounted(const Scene& scene) {
    render(Scene{});  // makes the shared context current
    SlabRenderer renderer;
    renderer.setScene(scene);
    renderer.setCountFragments(true);
    renderer.render(scene);
    CountedFrame frame;
    renderer.readImage(frame.image);
    frame.stats = renderer.stats();
    return frame;
}

double largestDifference(const Image& a, const Image& b) {
    double largest = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) largest = std::max(largest, double(std::abs(a.pixels[i][c] - b.pixels[i][c])));
    return largest;
}

std::vector<std::pair<std::string, Scene>> loadSampleScenes() {
    namespace fs = std::filesystem;
    std::vector<std::pair<std::string, Scene>> scenes;
    for (const char* name : {"prosthesis_fit", "scalpel_rehearsal", "bench_paper"}) {
        const std::string path = std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/" + name + ".json";
        if (std::string(name) != "bench_paper" && !fs::exists(std::string(DOVETAIL_SOURCE) + "/sample_data/generated")) {
            std::cerr << "skipped " << name << ": sample_data/generated is missing (./run makes it)\n";
            continue;
        }
        scenes.emplace_back(name, loadSceneFile(path));
    }
    return scenes;
}

}  // namespace dovetail::testing
