// `dovetail sweep` as a user runs it: the CSV's columns and rows, errors that
// fall as slices rise, the Pareto column, the JSON and the plot, the images
// against separate `render` runs, and bad input refused before any work.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/app/run_dovetail.h"
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using Result = dovetail::test::CommandResult;
using dovetail::test::runDovetail;

std::string readFile(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(file)), {});
}

// A ball of gel with a hard edge (the procedural sphere: 1 inside, 0 outside)
// with a translucent triangle through its centre; in front of the volume, a
// red triangle stored before a blue one 0.05 mm behind it: storage order
// (none) draws them the wrong way round, bsp the right way, at every slice
// count (both are in front of every slice, in one bucket).
const char* kBallScene = R"({
  "volumes": [{"procedural": {"kind": "sphere", "dims": [16, 16, 16], "value": 1},
               "transfer_function": {"points": [[0, 0, 0, 0, 0], [1, 1, 0.5, 0.2, 0.2]]}}],
  "meshes": [{"name": "plate", "triangles": [[0, 0, 8], [16, 0, 8], [16, 16, 8]], "color": [0, 1, 0, 0.5]},
             {"name": "front", "triangles": [[1, 11, 20], [6, 11, 20], [1, 16, 20]], "color": [1, 0, 0, 0.6]},
             {"name": "back", "triangles": [[1, 11, 19.95], [6, 11, 19.95], [1, 16, 19.95]], "color": [0, 0, 1, 0.6]}],
  "camera": {"eye": [8, 8, 60], "center": [8, 8, 8], "fov_deg": 30},
  "render": {"width": 32, "height": 32, "slices": 16}
})";

using Row = std::map<std::string, std::string>;

std::vector<std::string> splitCommas(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    return fields;
}

// The header's names, and each row by them (the test scene's name needs no quoting).
std::vector<Row> parseCsv(const std::string& text, std::vector<std::string>& header) {
    std::stringstream stream(text);
    std::string line;
    std::getline(stream, line);
    header = splitCommas(line);
    std::vector<Row> rows;
    while (std::getline(stream, line)) {
        std::vector<std::string> fields = splitCommas(line);
        EXPECT_EQ(fields.size(), header.size()) << line;
        Row row;
        for (size_t i = 0; i < fields.size() && i < header.size(); ++i) row[header[i]] = fields[i];
        rows.push_back(row);
    }
    return rows;
}

double number(const Row& row, const std::string& column) { return std::stod(row.at(column)); }

// One sweep for the whole suite (2 slice counts x 2 orders at 32x32); the
// tests read its outputs.
class Sweep : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        folder_ = fs::temp_directory_path() / ("dovetail_sweep_" + std::to_string(::getpid()));
        fs::create_directories(folder_);
        std::ofstream(folder_ / "ball.json") << kBallScene;
        result_ = new Result(runDovetail("sweep " + scene().string() +
                                 " --slices 4,64 --order none,bsp --frames 3 --warmup 1 --csv " +
                                 (folder_ / "sweep.csv").string() + " --json " + (folder_ / "sweep.json").string() +
                                 " --plot " + (folder_ / "sweep.png").string() + " --images " +
                                 (folder_ / "images").string()));
        rows_ = new std::vector<Row>(parseCsv(readFile(folder_ / "sweep.csv"), header_));
    }
    static void TearDownTestSuite() {
        delete result_;
        delete rows_;
        std::error_code ignored;
        fs::remove_all(folder_, ignored);
    }
    static fs::path scene() { return folder_ / "ball.json"; }
    static const Row& rowOf(int slices, const std::string& order) {
        for (const Row& row : *rows_)
            if (row.at("slices") == std::to_string(slices) && row.at("order") == order) return row;
        throw std::runtime_error("no row for " + std::to_string(slices) + " slices, order " + order);
    }

    static fs::path folder_;
    static Result* result_;
    static std::vector<std::string> header_;
    static std::vector<Row>* rows_;
};

fs::path Sweep::folder_;
Result* Sweep::result_ = nullptr;
std::vector<std::string> Sweep::header_;
std::vector<Row>* Sweep::rows_ = nullptr;

TEST_F(Sweep, CsvHasTheColumnsAndOneRowPerSetting) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    const std::vector<std::string> expected = {
        "scene", "width",     "height",       "slices",       "msaa",     "order",     "frames",      "median_ms",
        "min_ms", "max_ms",   "stddev_ms",    "rmse",         "max_error", "share_over_1", "share_over_4", "pareto"};
    ASSERT_GE(header_.size(), expected.size());
    EXPECT_EQ(std::vector<std::string>(header_.begin(), header_.begin() + expected.size()), expected);
    ASSERT_EQ(rows_->size(), 4u);
    for (int slices : {4, 64})
        for (const char* order : {"none", "bsp"}) {
            const Row& row = rowOf(slices, order);
            EXPECT_EQ(row.at("scene"), "ball");
            EXPECT_EQ(row.at("width"), "32");
            EXPECT_EQ(row.at("height"), "32");
            EXPECT_EQ(row.at("msaa"), "1");  // the scene's, as no --msaa was given
            EXPECT_EQ(row.at("frames"), "3");
            double median = number(row, "median_ms"), low = number(row, "min_ms"), high = number(row, "max_ms");
            EXPECT_GT(low, 0.0);
            EXPECT_LE(low, median);
            EXPECT_LE(median, high);
            // A sample standard deviation of n >= 2 values within a range R is
            // at most R sqrt(n / (4 (n - 1))) <= R.
            EXPECT_GE(number(row, "stddev_ms"), 0.0);
            EXPECT_LE(number(row, "stddev_ms"), high - low + 1e-12);
            // RMSE over channels is at most the largest channel difference;
            // every pixel over 4/255 is also over 1/255.
            EXPECT_LE(number(row, "rmse"), number(row, "max_error"));
            EXPECT_LE(number(row, "share_over_4"), number(row, "share_over_1"));
            EXPECT_LE(number(row, "share_over_1"), 1.0);
            EXPECT_GE(number(row, "share_over_4"), 0.0);
        }
}

// The ball's edge is a step in opacity: a ray's path through it is measured in
// whole slice spacings, so entry and exit each miss up to half a spacing, an
// error of first order in the spacing. From 4 to 64 slices the spacing shrinks
// 16 times; the test asks for a quarter of that, with the exact order (bsp).
// Storage order adds the wrong order of the red and blue pair, which no slice
// count changes: at 64 slices it errs more than bsp.
TEST_F(Sweep, ErrorFallsAsSlicesRise) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    double coarse = number(rowOf(4, "bsp"), "rmse"), fine = number(rowOf(64, "bsp"), "rmse");
    EXPECT_GT(coarse, 4.0 * fine);
    EXPECT_GT(number(rowOf(4, "bsp"), "share_over_4"), number(rowOf(64, "bsp"), "share_over_4"));
    EXPECT_GT(number(rowOf(4, "none"), "rmse"), number(rowOf(64, "none"), "rmse"));
    EXPECT_GT(number(rowOf(64, "none"), "rmse"), number(rowOf(64, "bsp"), "rmse"));
}

// The Pareto column recomputed: a row is on the front unless another of its
// size is no slower and no worse, and better in one of the two.
void expectParetoColumnMatches(const std::vector<Row>& rows) {
    int onFront = 0;
    for (const Row& row : rows) {
        bool dominated = false;
        for (const Row& other : rows) {
            if (other.at("width") != row.at("width") || other.at("height") != row.at("height")) continue;
            double t = number(other, "median_ms"), e = number(other, "rmse");
            double rowT = number(row, "median_ms"), rowE = number(row, "rmse");
            dominated = dominated || (t <= rowT && e <= rowE && (t < rowT || e < rowE));
        }
        EXPECT_EQ(row.at("pareto"), dominated ? "0" : "1")
            << row.at("width") << "x" << row.at("height") << ", " << row.at("slices") << " slices, " << row.at("order")
            << ", MSAA " << row.at("msaa") << ", correction " << row.at("attenuation_correction");
        onFront += !dominated;
    }
    EXPECT_GE(onFront, 1);  // the fastest row is never dominated
}

TEST_F(Sweep, ParetoColumnMatchesTheRows) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    expectParetoColumnMatches(*rows_);
}

TEST_F(Sweep, JsonHoldsTheSameRows) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    nlohmann::json rows = nlohmann::json::parse(readFile(folder_ / "sweep.json"));
    ASSERT_TRUE(rows.is_array());
    ASSERT_EQ(rows.size(), rows_->size());
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row& csv = (*rows_)[i];
        EXPECT_EQ(rows[i]["order"], csv.at("order"));
        EXPECT_EQ(rows[i]["slices"].get<int>(), std::stoi(csv.at("slices")));
        EXPECT_EQ(rows[i]["median_ms"].get<double>(), number(csv, "median_ms"));  // both written exactly
        EXPECT_EQ(rows[i]["rmse"].get<double>(), number(csv, "rmse"));
        EXPECT_EQ(rows[i]["pareto"].get<bool>(), csv.at("pareto") == "1");
        // The summary recomputed from every timed frame: median of three, the
        // extremes, and the sample standard deviation (n - 1).
        std::vector<double> frames = rows[i]["frame_ms"].get<std::vector<double>>();
        ASSERT_EQ(frames.size(), 3u);
        std::sort(frames.begin(), frames.end());
        double mean = (frames[0] + frames[1] + frames[2]) / 3.0;
        double squares = 0.0;
        for (double frame : frames) squares += (frame - mean) * (frame - mean);
        EXPECT_EQ(frames[1], number(csv, "median_ms"));
        EXPECT_EQ(frames[0], number(csv, "min_ms"));
        EXPECT_EQ(frames[2], number(csv, "max_ms"));
        EXPECT_NEAR(std::sqrt(squares / 2.0), number(csv, "stddev_ms"), 1e-12 * (1.0 + frames[2]));
    }
}

TEST_F(Sweep, PlotIsAPng) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    std::string bytes = readFile(folder_ / "sweep.png");
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    for (const auto& entry : fs::directory_iterator(folder_))  // no temporary left beside it
        EXPECT_EQ(entry.path().filename().string().find(".sweep.png"), std::string::npos) << entry.path();
}

// One renderer serves every setting: each image must be what a separate
// `render` of that setting gives, bit for bit, and the exact reference what
// `render --reference exact` gives at the largest slice count (its step is a
// fraction of that spacing).
TEST_F(Sweep, ImagesMatchSeparateRenders) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    // The premise: the orders give different images here.
    EXPECT_FALSE(readFile(folder_ / "images" / "32x32_s4_msaa1_none.pfm") ==
                 readFile(folder_ / "images" / "32x32_s4_msaa1_bsp.pfm"));
    for (int slices : {4, 64})
        for (const char* order : {"none", "bsp"}) {
            fs::path alone = folder_ / ("alone_" + std::to_string(slices) + order + ".pfm");
            Result r = runDovetail("render " + scene().string() + " --slices " + std::to_string(slices) + " --order " + order +
                           " -o " + alone.string());
            ASSERT_EQ(r.code, 0) << r.output;
            fs::path swept = folder_ / "images" / ("32x32_s" + std::to_string(slices) + "_msaa1_" + order + ".pfm");
            ASSERT_TRUE(fs::exists(swept)) << swept;
            EXPECT_TRUE(readFile(alone) == readFile(swept)) << slices << " slices, order " << order;
        }
    fs::path reference = folder_ / "reference_alone.pfm";
    Result r = runDovetail("render " + scene().string() + " --slices 64 --reference exact -o " + reference.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(readFile(reference) == readFile(folder_ / "images" / "reference_exact_32x32.pfm"));
}

TEST_F(Sweep, GivenReferenceImageGivesTheSameErrors) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    fs::path csv = folder_ / "given.csv";
    Result r = runDovetail("sweep " + scene().string() + " --slices 4,64 --order none --frames 1 --warmup 0 --csv " +
                   csv.string() + " --reference-image " + (folder_ / "images" / "reference_exact_32x32.pfm").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("given (--reference-image)"), std::string::npos) << r.output;
    std::vector<std::string> header;
    std::vector<Row> given = parseCsv(readFile(csv), header);
    ASSERT_EQ(given.size(), 2u);
    for (const Row& row : given) {
        const Row& first = rowOf(std::stoi(row.at("slices")), "none");
        EXPECT_EQ(row.at("rmse"), first.at("rmse"));
        EXPECT_EQ(row.at("max_error"), first.at("max_error"));
    }
}

// Size, MSAA and the slab correction are swept like the rest: the image of
// 24x16, MSAA 4, correction off is what `render` gives for them, and differs
// from the one at MSAA 1 and from the one with the correction on. The plate
// sits inside the gel, where the correction acts, at 5 slices off a slice
// plane (at an even count it lies on one: nothing to correct).
TEST_F(Sweep, SizeMsaaAndCorrectionReachTheRenderer) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    fs::path images = folder_ / "more_settings";
    fs::path csv = folder_ / "more_settings.csv";
    Result r = runDovetail("sweep " + scene().string() + " --size 32,24x16 --msaa 1,4 --slices 5 --order none " +
                   "--attenuation-correction on,off --frames 1 --warmup 0 --csv " + csv.string() + " --images " +
                   images.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::vector<std::string> header;
    std::vector<Row> rows = parseCsv(readFile(csv), header);
    ASSERT_EQ(rows.size(), 8u);
    expectParetoColumnMatches(rows);  // two sizes: a front each
    // Size outermost, then MSAA, then the correction.
    EXPECT_EQ(rows[7].at("width") + "x" + rows[7].at("height"), "24x16");
    EXPECT_EQ(rows[7].at("msaa"), "4");
    EXPECT_EQ(rows[7].at("attenuation_correction"), "off");
    fs::path alone = folder_ / "alone_more_settings.pfm";
    r = runDovetail("render " + scene().string() + " --width 24 --height 16 --msaa 4 --slices 5 " +
            "--attenuation-correction off -o " + alone.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::string swept = readFile(images / "24x16_s5_msaa4_none_uncorrected.pfm");
    EXPECT_TRUE(swept == readFile(alone));
    EXPECT_FALSE(swept == readFile(images / "24x16_s5_msaa1_none_uncorrected.pfm"));
    EXPECT_FALSE(swept == readFile(images / "24x16_s5_msaa4_none.pfm"));
}

// The ball scene with render.preintegration on and `substeps` ramps, written
// beside it: what `render` needs to draw a pre-integrated setting alone.
fs::path preintegratedCopy(const fs::path& folder, int substeps) {
    nlohmann::json scene = nlohmann::json::parse(kBallScene);
    scene["render"]["preintegration"] = true;
    scene["render"]["preintegration_substeps"] = substeps;
    fs::path path = folder / ("ball_preintegrated" + std::to_string(substeps) + ".json");
    std::ofstream(path) << scene.dump();
    return path;
}

// --preintegration off,on with --substeps 2,8: one row per slice count off
// (the ramps are not drawn there) and one per slice count and substep count
// on, each with its columns and its own method; each image what `render`
// gives for that scene setting, bit for bit; against the slab reference, each
// row's reference is the slab reference of the same setting (it models the
// ramps), so the rows with pre-integration are compared with a pre-integrated
// reference, not the plain one.
TEST_F(Sweep, PreintegrationAndSubstepsAreSweptWithTheirColumns) {
    ASSERT_EQ(result_->code, 0) << result_->output;
    fs::path images = folder_ / "preintegrated";
    fs::path csv = folder_ / "preintegrated.csv", json = folder_ / "preintegrated.json";
    Result r = runDovetail("sweep " + scene().string() + " --slices 4,16 --order none --preintegration off,on " +
                           "--substeps 2,8 --reference slab --frames 1 --warmup 0 --csv " + csv.string() +
                           " --json " + json.string() + " --images " + images.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::vector<std::string> header;
    std::vector<Row> rows = parseCsv(readFile(csv), header);
    for (const char* column : {"preintegration", "substeps", "method"})
        EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
    ASSERT_EQ(rows.size(), 6u);
    // Off first, then on with each substep count; slice count innermost.
    const std::vector<std::tuple<std::string, int, int>> expected = {
        {"off", 0, 4}, {"off", 0, 16}, {"on", 2, 4}, {"on", 2, 16}, {"on", 8, 4}, {"on", 8, 16}};
    std::set<std::string> methods;
    for (size_t i = 0; i < rows.size(); ++i) {
        const auto& [preintegration, substeps, slices] = expected[i];
        EXPECT_EQ(rows[i].at("preintegration"), preintegration) << i;
        EXPECT_EQ(rows[i].at("substeps"), std::to_string(substeps)) << i;
        EXPECT_EQ(rows[i].at("slices"), std::to_string(slices)) << i;
        const std::string method = rows[i].at("method");
        EXPECT_EQ(method, substeps ? "none / MSAA 1 / pre-integration " + std::to_string(substeps) : "none / MSAA 1");
        methods.insert(method);
    }
    EXPECT_EQ(methods.size(), 3u);  // a curve per combination, the slice counts along it
    expectParetoColumnMatches(rows);
    nlohmann::json objects = nlohmann::json::parse(readFile(json));
    ASSERT_EQ(objects.size(), rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(objects[i]["preintegration"], rows[i].at("preintegration"));
        EXPECT_EQ(objects[i]["substeps"].get<int>(), std::stoi(rows[i].at("substeps")));
        EXPECT_EQ(objects[i]["method"], rows[i].at("method"));
    }

    const std::string plain = readFile(images / "32x32_s4_msaa1_none.pfm");
    for (int substeps : {2, 8}) {
        fs::path copy = preintegratedCopy(folder_, substeps);
        const std::string tag = "_preintegrated" + std::to_string(substeps);
        for (int slices : {4, 16}) {
            fs::path alone = folder_ / ("alone" + tag + "_s" + std::to_string(slices) + ".pfm");
            Result drawn = runDovetail("render " + copy.string() + " --slices " + std::to_string(slices) +
                                       " --order none -o " + alone.string());
            ASSERT_EQ(drawn.code, 0) << drawn.output;
            std::string swept = readFile(images / ("32x32_s" + std::to_string(slices) + "_msaa1_none" + tag + ".pfm"));
            ASSERT_FALSE(swept.empty()) << tag << ", " << slices << " slices";
            EXPECT_TRUE(swept == readFile(alone)) << tag << ", " << slices << " slices";
            fs::path traced = folder_ / ("alone_slab" + tag + "_s" + std::to_string(slices) + ".pfm");
            Result reference = runDovetail("render " + copy.string() + " --slices " + std::to_string(slices) +
                                           " --reference slab -o " + traced.string());
            ASSERT_EQ(reference.code, 0) << reference.output;
            EXPECT_TRUE(readFile(images / ("reference_slab_32x32_s" + std::to_string(slices) + tag + ".pfm")) ==
                        readFile(traced))
                << tag << ", " << slices << " slices";
        }
        // The premise: pre-integration changes the image.
        EXPECT_FALSE(readFile(images / ("32x32_s4_msaa1_none" + tag + ".pfm")) == plain) << tag;
    }
    EXPECT_FALSE(readFile(images / "32x32_s4_msaa1_none_preintegrated2.pfm") ==
                 readFile(images / "32x32_s4_msaa1_none_preintegrated8.pfm"));
}

TEST_F(Sweep, BadInputExitsWith2NamingTheOptionAndWritesNothing) {
    fs::path csv = folder_ / "bad.csv";
    const std::string tail = " --frames 1 --warmup 0 --csv " + csv.string();
    struct Case {
        std::string arguments, environment, named;
    };
    std::vector<Case> cases = {
        {"--slices 0,abc", "", "--slices"},
        {"--slices 4,,64", "", "--slices"},
        {"--slices 4,4", "", "--slices: '4' is given twice"},
        {"--order none,sideways", "", "--order: unknown order 'sideways'"},
        {"--msaa 1,3", "", "--msaa"},
        {"--size 0", "", "--size"},
        {"--size 32x", "", "--size"},
        {"--attenuation-correction maybe", "", "--attenuation-correction"},
        {"--preintegration yes", "", "--preintegration: expected on or off"},
        {"--preintegration on,on", "", "--preintegration: 'on' is given twice"},
        {"--preintegration on --substeps 0", "", "--substeps"},
        {"--preintegration on --substeps 65", "", "--substeps"},
        {"--preintegration on --substeps 2,x", "", "--substeps"},
        {"--preintegration on --substeps 8,8", "", "--substeps: '8' is given twice"},
        {"--substeps 4", "", "--substeps: pre-integration is off in every setting"},
        {"--preintegration off --substeps 4", "", "--substeps: pre-integration is off in every setting"},
        {"--frames 0", "", "--frames"},
        {"--reference approximate", "", "--reference"},
        {"--plot " + (folder_ / "plot.txt").string(), "", "--plot"},
        {"--plot " + (folder_ / "plot.png").string(), "DOVETAIL_PYTHON=/nonexistent/python3", "matplotlib"},
        {"--reference-image " + (folder_ / "images" / "reference_exact_32x32.pfm").string() + " --size 16", "",
         "--reference-image"},
        {"--json " + (folder_ / "no_such_folder" / "out.json").string(), "", "--json"},
    };
    for (const Case& c : cases) {
        // The case last: a repeated option takes its last value.
        Result r = runDovetail("sweep " + scene().string() + tail + " " + c.arguments, c.environment);
        EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(c.named), std::string::npos) << c.arguments << "\n" << r.output;
        EXPECT_FALSE(fs::exists(csv)) << c.arguments;
        EXPECT_FALSE(fs::exists(folder_ / "plot.png")) << c.arguments;
    }
    Result missing = runDovetail("sweep " + (folder_ / "missing.json").string() + tail);
    EXPECT_EQ(missing.code, 2) << missing.output;
    EXPECT_NE(missing.output.find("missing.json"), std::string::npos) << missing.output;
    EXPECT_FALSE(fs::exists(csv));
}

TEST(SweepHelp, NamesTheOptionsAndTheUnits) {
    Result r = runDovetail("sweep --help");
    EXPECT_EQ(r.code, 0);
    for (const char* word : {"--slices", "--order", "--preintegration", "--substeps", "--csv", "--plot", "--reference-image", "0..1"})
        EXPECT_NE(r.output.find(word), std::string::npos) << word;
}

}  // namespace
