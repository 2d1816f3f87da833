#include "app/sweep_plan.h"

#include <algorithm>

namespace dovetail {

namespace {

constexpr int kLargestSide = 16384;
constexpr int kLargestSliceCount = 16384;

int parseInteger(const std::string& option, const std::string& item, int low, int high) {
    size_t used = 0;
    long value = 0;
    try {
        value = std::stol(item, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (item.empty() || used != item.size() || value < low || value > high)
        throw UsageError(option + ": expected integers from " + std::to_string(low) + " to " +
                         std::to_string(high) + " separated by commas, got '" + item + "'");
    return static_cast<int>(value);
}

template <typename T>
void refuseRepeats(const std::string& option, const std::vector<T>& items, const std::vector<std::string>& words) {
    for (size_t i = 0; i < items.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (items[i] == items[j]) throw UsageError(option + ": '" + words[i] + "' is given twice");
}

}  // namespace

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    size_t start = 0;
    while (true) {
        size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) return items;
        start = comma + 1;
    }
}

std::vector<int> parseIntegerList(const std::string& option, const std::string& text, int low, int high) {
    std::vector<std::string> words = splitList(text);
    std::vector<int> values;
    for (const std::string& word : words) values.push_back(parseInteger(option, word, low, high));
    refuseRepeats(option, values, words);
    return values;
}

std::vector<ImageSize> parseSizeList(const std::string& option, const std::string& text) {
    std::vector<std::string> words = splitList(text);
    std::vector<ImageSize> sizes;
    for (const std::string& word : words) {
        size_t cross = word.find('x');
        try {
            if (cross == std::string::npos) {
                int side = parseInteger(option, word, 1, kLargestSide);
                sizes.push_back({side, side});
            } else {
                sizes.push_back({parseInteger(option, word.substr(0, cross), 1, kLargestSide),
                                 parseInteger(option, word.substr(cross + 1), 1, kLargestSide)});
            }
        } catch (const UsageError&) {
            throw UsageError(option + ": expected sizes N or WIDTHxHEIGHT (1 to " + std::to_string(kLargestSide) +
                             ") separated by commas, got '" + word + "'");
        }
    }
    refuseRepeats(option, sizes, words);
    return sizes;
}

SweepPlan SweepPlan::parse(const CommandLine& line, const RenderSettings& scene) {
    SweepPlan plan;
    plan.sizes = {{scene.width, scene.height}};
    plan.slices = {scene.slices};
    plan.msaa = {scene.msaa};
    plan.orders = {scene.intraSlabOrder};
    plan.corrections = {scene.attenuationCorrection};
    plan.preintegrations = {scene.preintegration};
    plan.substeps = {scene.preintegrationSubsteps};
    if (auto text = line.value("--size")) plan.sizes = parseSizeList("--size", *text);
    if (auto text = line.value("--slices")) plan.slices = parseIntegerList("--slices", *text, 1, kLargestSliceCount);
    if (auto text = line.value("--msaa")) {
        plan.msaa = parseIntegerList("--msaa", *text, 1, 16);
        for (int samples : plan.msaa)
            if (samples & (samples - 1))
                throw UsageError("--msaa: expected 1, 2, 4, 8 or 16 separated by commas, got '" +
                                 std::to_string(samples) + "'");
    }
    if (auto text = line.value("--order")) {
        std::vector<std::string> words = splitList(*text);
        plan.orders.clear();
        for (const std::string& word : words) {
            IntraSlabOrder order;
            if (!parseIntraSlabOrder(word, order))
                throw UsageError("--order: unknown order '" + word + "' (valid: none, bsp, adaptive, per-pixel)");
            plan.orders.push_back(order);
        }
        refuseRepeats("--order", plan.orders, words);
    }
    if (auto text = line.value("--attenuation-correction")) {
        std::vector<std::string> words = splitList(*text);
        plan.corrections.clear();
        for (const std::string& word : words) {
            if (word != "on" && word != "off")
                throw UsageError("--attenuation-correction: expected on or off separated by commas, got '" + word +
                                 "'");
            plan.corrections.push_back(word == "on");
        }
        refuseRepeats("--attenuation-correction", plan.corrections, words);
    }
    if (auto text = line.value("--preintegration")) {
        std::vector<std::string> words = splitList(*text);
        plan.preintegrations.clear();
        for (const std::string& word : words) {
            if (word != "on" && word != "off")
                throw UsageError("--preintegration: expected on or off separated by commas, got '" + word + "'");
            plan.preintegrations.push_back(word == "on");
        }
        refuseRepeats("--preintegration", plan.preintegrations, words);
    }
    if (auto text = line.value("--substeps")) {
        plan.substeps = parseIntegerList("--substeps", *text, 1, kMaxPreintegrationSubsteps);
        // Without pre-integration the ramps are never drawn: a sweep over them would repeat one image.
        if (std::find(plan.preintegrations.begin(), plan.preintegrations.end(), true) == plan.preintegrations.end())
            throw UsageError("--substeps: pre-integration is off in every setting (add --preintegration on)");
    }
    return plan;
}

std::vector<SweepSetting> SweepPlan::settings(std::vector<std::string>& skipped) const {
    std::vector<SweepSetting> all;
    skipped.clear();
    for (const ImageSize& size : sizes)
        for (int samples : msaa)
            for (IntraSlabOrder order : orders) {
                if (order == IntraSlabOrder::PerPixel && samples > 1) {
                    skipped.push_back(std::to_string(size.width) + "x" + std::to_string(size.height) +
                                      " per-pixel at MSAA " + std::to_string(samples) +
                                      " (the per-pixel order needs MSAA 1)");
                    continue;
                }
                for (bool correction : corrections)
                    for (bool preintegrated : preintegrations) {
                        // Off: one row per slice count, whatever the substeps.
                        std::vector<int> ramps = preintegrated ? substeps : std::vector<int>{0};
                        for (int ramp : ramps)
                            for (int count : slices)
                                all.push_back({size, count, samples, order, correction, preintegrated, ramp});
                    }
            }
    return all;
}

int SweepPlan::largestSliceCount() const { return *std::max_element(slices.begin(), slices.end()); }

}  // namespace dovetail
