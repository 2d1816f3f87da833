#include "app/sweep_results.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <nlohmann/json.hpp>

namespace dovetail {

namespace {

const char* const kColumns[] = {
    "scene",     "width",        "height",       "slices", "msaa",   "order",
    "frames",    "median_ms",    "min_ms",       "max_ms", "stddev_ms", "rmse",
    "max_error", "share_over_1", "share_over_4", "pareto", "attenuation_correction",
    "reference", "reference_s",  "bucketing_ms", "drawing_ms", "drawn_ratio", "preintegration",
    "substeps",  "method"};

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

// The shortest text that reads back as the same double.
std::string number(double value) {
    char text[32];
    auto [end, error] = std::to_chars(text, text + sizeof(text), value);
    return error == std::errc() ? std::string(text, end) : "nan";
}

bool dominates(const SweepRow& a, const SweepRow& b) {
    bool noWorse = a.time.median <= b.time.median && a.error.rmse <= b.error.rmse;
    bool better = a.time.median < b.time.median || a.error.rmse < b.error.rmse;
    return noWorse && better;
}

}  // namespace

std::string sweepMethod(const SweepSetting& s) {
    std::string name = std::string(intraSlabOrderName(s.order)) + " / MSAA " + std::to_string(s.msaa);
    if (!s.attenuationCorrection) name += " / correction off";
    if (s.preintegration) name += " / pre-integration " + std::to_string(s.substeps);
    return name;
}

FrameTimes summarizeFrameTimes(std::vector<double> milliseconds) {
    FrameTimes times;
    times.frames = static_cast<int>(milliseconds.size());
    if (milliseconds.empty()) return times;
    std::sort(milliseconds.begin(), milliseconds.end());
    size_t n = milliseconds.size();
    times.median = n % 2 ? milliseconds[n / 2] : 0.5 * (milliseconds[n / 2 - 1] + milliseconds[n / 2]);
    times.min = milliseconds.front();
    times.max = milliseconds.back();
    if (n > 1) {
        double mean = std::accumulate(milliseconds.begin(), milliseconds.end(), 0.0) / n;
        double squares = 0.0;
        for (double value : milliseconds) squares += (value - mean) * (value - mean);
        times.stddev = std::sqrt(squares / (n - 1));
    }
    return times;
}

void markParetoFront(std::vector<SweepRow>& rows) {
    for (SweepRow& row : rows) {
        row.pareto = std::none_of(rows.begin(), rows.end(), [&](const SweepRow& other) {
            return other.setting.size == row.setting.size && dominates(other, row);
        });
    }
}

std::string sweepCsv(const std::string& scene, const std::string& reference, const std::vector<SweepRow>& rows) {
    std::string text;
    for (const char* column : kColumns) text += std::string(text.empty() ? "" : ",") + column;
    text += "\n";
    for (const SweepRow& row : rows) {
        const SweepSetting& s = row.setting;
        std::vector<std::string> fields = {csvField(scene),
                                           std::to_string(s.size.width),
                                           std::to_string(s.size.height),
                                           std::to_string(s.slices),
                                           std::to_string(s.msaa),
                                           intraSlabOrderName(s.order),
                                           std::to_string(row.time.frames),
                                           number(row.time.median),
                                           number(row.time.min),
                                           number(row.time.max),
                                           number(row.time.stddev),
                                           number(row.error.rmse),
                                           number(row.error.maxAbs),
                                           number(row.error.shareOver1),
                                           number(row.error.shareOver4),
                                           row.pareto ? "1" : "0",
                                           s.attenuationCorrection ? "on" : "off",
                                           reference,
                                           number(row.referenceSeconds),
                                           number(row.bucketingMs),
                                           number(row.drawingMs),
                                           number(row.drawnRatio),
                                           s.preintegration ? "on" : "off",
                                           std::to_string(s.substeps),
                                           csvField(sweepMethod(s))};
        for (size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + fields[i];
        text += "\n";
    }
    return text;
}

std::string sweepJson(const std::string& scene, const std::string& reference, const std::vector<SweepRow>& rows) {
    nlohmann::json array = nlohmann::json::array();
    for (const SweepRow& row : rows) {
        const SweepSetting& s = row.setting;
        array.push_back({{"scene", scene},
                         {"width", s.size.width},
                         {"height", s.size.height},
                         {"slices", s.slices},
                         {"msaa", s.msaa},
                         {"order", intraSlabOrderName(s.order)},
                         {"frames", row.time.frames},
                         {"median_ms", row.time.median},
                         {"min_ms", row.time.min},
                         {"max_ms", row.time.max},
                         {"stddev_ms", row.time.stddev},
                         {"rmse", row.error.rmse},
                         {"max_error", row.error.maxAbs},
                         {"share_over_1", row.error.shareOver1},
                         {"share_over_4", row.error.shareOver4},
                         {"pareto", row.pareto},
                         {"attenuation_correction", s.attenuationCorrection ? "on" : "off"},
                         {"reference", reference},
                         {"reference_s", row.referenceSeconds},
                         {"bucketing_ms", row.bucketingMs},
                         {"drawing_ms", row.drawingMs},
                         {"drawn_ratio", row.drawnRatio},
                         {"preintegration", s.preintegration ? "on" : "off"},
                         {"substeps", s.substeps},
                         {"method", sweepMethod(s)},
                         {"frame_ms", row.frameMs}});
    }
    return array.dump(2) + "\n";
}

std::string sweepTable(const std::vector<SweepRow>& rows) {
    std::string text = "size       slices msaa order      corr  pre  median ms   min ms   max ms  sd ms      rmse  max/255"
                       "  >1/255  >4/255  front\n";
    for (const SweepRow& row : rows) {
        const SweepSetting& s = row.setting;
        char line[256];
        std::string size = std::to_string(s.size.width) + "x" + std::to_string(s.size.height);
        std::snprintf(line, sizeof(line),
                      "%-10s %6d %4d %-10s %-4s %-4s %10.2f %8.2f %8.2f %6.2f %9.3g %8.2f %6.2f%% %6.2f%%  %s\n",
                      size.c_str(), s.slices, s.msaa, intraSlabOrderName(s.order),
                      s.attenuationCorrection ? "on" : "off",
                      s.preintegration ? ("x" + std::to_string(s.substeps)).c_str() : "off", row.time.median, row.time.min, row.time.max,
                      row.time.stddev, row.error.rmse, row.error.maxAbs * 255.0, row.error.shareOver1 * 100.0,
                      row.error.shareOver4 * 100.0, row.pareto ? "*" : "");
        text += line;
    }
    return text;
}

}  // namespace dovetail
