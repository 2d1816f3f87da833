// Quality by budget: the slice count --max-error chooses against measured
// errors, the probe's sub-sampled reference, and the options' errors.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "app/quality_budget.h"
#include "io/scene_file.h"
#include "render/error_metrics.h"
#include "render/gl_context.h"
#include "render/reference/reference_renderer.h"
#include "render/slab_renderer.h"

namespace fs = std::filesystem;

namespace dovetail {
namespace {

GLContext& context() {
    static std::unique_ptr<GLContext> shared = createContext("osmesa");
    return *shared;
}

// The skull phantom (a procedural shell, steep transfer function) with its
// translucent implant and plate: analytic, and slicing errs on it by a
// first-order amount (docs/performance.md).
Scene phantom(int side) {
    Scene scene = loadSceneFile(std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/phantom_implant.json");
    scene.render.width = scene.render.height = side;
    scene.render.msaa = 1;
    return scene;
}

double measuredRmse(SlabRenderer& renderer, Scene scene, int slices, const Image& reference) {
    scene.render.slices = slices;
    renderer.render(scene);
    Image image;
    renderer.readImage(image);
    return compareImages(image, reference).rmse;
}

TEST(QualityBudget, ChosenSlicesMeetTheErrorAndOneFewerDoesNot) {
    context();
    // 96 x 96 is under 128 x 128: the probe uses every pixel, so its
    // measurements are the full image's and the claim is exact, no margin.
    Scene scene = phantom(96);
    SlabRenderer renderer;
    renderer.setScene(scene);
    const double maxError = 0.01;
    BudgetChoice choice = chooseForMaxError(renderer, scene, maxError, ReferenceOptions{});
    EXPECT_EQ(choice.sampleStep, 1);
    EXPECT_EQ(scene.render.slices, 256);  // the scene's own, restored
    ASSERT_GT(choice.slices, 1);
    ASSERT_LT(choice.slices, kMostBudgetSlices);
    // Measured here apart from the search: a fresh renderer and the whole image.
    Image reference = renderReference(scene, ReferenceOptions{});
    SlabRenderer fresh;
    fresh.setScene(scene);
    EXPECT_LE(measuredRmse(fresh, scene, choice.slices, reference), maxError);
    EXPECT_GT(measuredRmse(fresh, scene, choice.slices - 1, reference), maxError);
    // The fit of the first probes (the phantom's slicing error is of first
    // order or steeper): p about 1 or more, and it predicts the count's error
    // within a quarter (the search corrects the rest).
    EXPECT_GT(choice.errorFit.p, 0.8);
    EXPECT_NEAR(choice.predictedError / maxError, 1.0, 0.25);
}

TEST(QualityBudget, SubsampledChoiceMeetsTheErrorOnTheFullImage) {
    context();
    // 256 x 256: the probe traces 128 x 128 (k = 2) and holds the RMSE's
    // upper confidence bound to E; the full image at the chosen count must
    // then be within E (the bound's purpose; a statistical margin, so this is
    // one deterministic case, not a proof).
    Scene scene = phantom(256);
    SlabRenderer renderer;
    renderer.setScene(scene);
    const double maxError = 0.01;
    BudgetChoice choice = chooseForMaxError(renderer, scene, maxError, ReferenceOptions{});
    ASSERT_EQ(choice.sampleStep, 2);
    Image reference = renderReference(scene, ReferenceOptions{});
    SlabRenderer fresh;
    fresh.setScene(scene);
    EXPECT_LE(measuredRmse(fresh, scene, choice.slices, reference), maxError) << choice.line();
}

TEST(QualityBudget, RmseUpperBoundIsTheMeanPlusZStandardErrors) {
    // Half the pixels off by e in every channel, half exact: squared errors
    // e^2 and 0, mean e^2 / 2, sample variance (N / (N - 1)) e^4 / 4.
    const int n = 100;
    const double e = 0.1;
    Image image(n, 1), reference(n, 1);
    for (int x = 0; x < n; x += 2) image.at(x, 0) = glm::vec4(glm::vec3(float(e)), 1.0f);
    const double ef = double(float(e));  // the image holds floats
    const double mean = ef * ef / 2, sd = std::sqrt(double(n) / (n - 1) * ef * ef * ef * ef / 4);
    EXPECT_NEAR(rmseUpperBound(image, reference, 0.0), compareImages(image, reference).rmse, 1e-12);
    EXPECT_NEAR(rmseUpperBound(image, reference, 2.0), std::sqrt(mean + 2.0 * sd / std::sqrt(double(n))), 1e-12);
    // Every pixel off alike: no spread, no margin.
    Image even(n, 1), zero(n, 1);
    for (glm::vec4& pixel : even.pixels) pixel = glm::vec4(0.2f);
    EXPECT_NEAR(rmseUpperBound(even, zero, 2.0), compareImages(even, zero).rmse, 1e-9);
}

TEST(QualityBudget, ProbeStepLeavesEnoughSamplesAndDividesBothSides) {
    EXPECT_EQ(probeSampleStep(96, 96), 1);
    EXPECT_EQ(probeSampleStep(512, 512), 4);   // 128 x 128
    EXPECT_EQ(probeSampleStep(300, 300), 2);   // 150 x 150; 3 would leave 100 x 100
    EXPECT_EQ(probeSampleStep(600, 400), 2);   // 300 x 200; 4 would leave 150 x 100
    EXPECT_EQ(probeSampleStep(509, 512), 1);   // no common divisor
}

TEST(QualityBudget, SubsampledReferenceTracesTheFullImagesPixelCentres) {
    // The small reference with the probe's offset must be the full one's
    // pixels at (k i + k/2, k j + k/2): the same rays, so equal up to the
    // rounding of the ray set-up (double precision, far below 1e-6), for
    // even and odd steps.
    for (int step : {2, 3}) {
        Scene scene = phantom(48 * step);
        Image full = renderReference(scene, ReferenceOptions{});
        ReferenceOptions options;
        options.sampleOffset = probeSampleOffset(step);
        scene.render.width = scene.render.height = 48;
        Image small = renderReference(scene, options);
        ErrorMetrics difference = compareImages(subsample(full, step), small);
        EXPECT_LT(difference.maxAbs, 1e-6) << "step " << step << " at " << difference.worstX << ", "
                                          << difference.worstY;
    }
}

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

TEST(QualityBudget, OptionErrorsExit2AndWriteNothing) {
    fs::path folder = fs::temp_directory_path() / ("dovetail_budget_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    const fs::path out = folder / "out.png";
    const std::string scene = std::string(DOVETAIL_SOURCE) + "/sample_data/scenes/quad_in_gel.json";
    struct Case {
        std::string arguments, message;
    };
    const Case cases[] = {
        {"--max-error 0.01 --target-ms 50", "--max-error and --target-ms exclude each other"},
        {"--max-error 0", "--max-error: expected an RMSE in (0, 1] (linear RGB), got '0'"},
        {"--max-error -0.1", "--max-error: expected an RMSE in (0, 1]"},
        {"--max-error 2", "--max-error: expected an RMSE in (0, 1]"},
        {"--max-error abc", "--max-error: expected a number, got 'abc'"},
        {"--target-ms 0", "--target-ms: expected milliseconds above 0, got '0'"},
        {"--target-ms -5", "--target-ms: expected milliseconds above 0"},
        {"--target-ms 50 --slices 64", "--target-ms chooses the slices: not with --slices"},
        {"--max-error 0.01 --reference exact", "not with --reference"},
    };
    for (const Case& c : cases) {
        fs::remove(out);
        Result r = run("render " + scene + " -o " + out.string() + " " + c.arguments);
        EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << "\n" << r.output;
        EXPECT_FALSE(fs::exists(out)) << c.arguments;
    }
    // The viewer's idle quality by budget: refused before any window opens.
    for (const std::string& value : {"0", "-1", "1.5"}) {
        Result r = run("view " + scene + " --max-error " + value);
        EXPECT_EQ(r.code, 2) << value << "\n" << r.output;
        EXPECT_NE(r.output.find("--max-error: expected an RMSE in (0, 1]"), std::string::npos) << r.output;
    }
    fs::remove_all(folder);
}

}  // namespace
}  // namespace dovetail
