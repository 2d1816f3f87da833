#include "app/command_line.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/file_names.h"
#include "io/input_error.h"
#include "io/whole_file.h"

namespace dovetail {

CommandLine CommandLine::parse(const std::vector<std::string>& words, const std::set<std::string>& valued,
                               const std::set<std::string>& switches) {
    CommandLine line;
    for (size_t i = 0; i < words.size(); ++i) {
        const std::string& word = words[i];
        if (word.size() > 1 && word[0] == '-') {
            std::string name = word;
            if (name == "-o") name = "--output";
            if (valued.count(name)) {
                if (i + 1 >= words.size()) throw UsageError(name + " needs a value");
                line.values[name] = words[++i];
            } else if (switches.count(name)) {
                line.flags.insert(name);
            } else {
                throw UsageError("unknown option " + word);
            }
        } else {
            line.positionals.push_back(word);
        }
    }
    return line;
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
}

std::optional<int> CommandLine::integer(const std::string& name, int low, int high) const {
    std::optional<std::string> text = value(name);
    if (!text) return std::nullopt;
    long long v = 0;
    const char* end = text->data() + text->size();
    auto [stop, error] = std::from_chars(text->data(), end, v);
    if (text->empty() || error != std::errc() || stop != end || v < low || v > high)
        throw UsageError(name + ": expected an integer from " + std::to_string(low) + " to " +
                         std::to_string(high) + ", got '" + *text + "'");
    return static_cast<int>(v);
}

std::optional<std::string> CommandLine::outputPath(const std::string& name,
                                                  std::initializer_list<const char*> extensions) const {
    std::optional<std::string> path = value(name);
    if (!path) return std::nullopt;
    std::string shown = (name == "--output" ? "-o" : name) + " " + *path + ": ";
    std::string extension = lowerCaseExtension(*path);
    std::string expected;
    bool known = false;
    for (const char* e : extensions) {
        known = known || extension == e;
        expected += std::string(expected.empty() ? "" : " or ") + e;
    }
    if (!known) throw UsageError(shown + "expected a " + expected + " file");
    std::string reason = unwritablePathReason(*path);
    // Not a usage mistake: the message alone, without the usage text after it.
    if (!reason.empty()) throw InputError(shown.substr(0, shown.size() - 2), "", reason);
    return path;
}

namespace {

// The whole of [begin, end) as one finite number.
bool parseNumber(const char* begin, const char* end, double& v) {
    auto [stop, error] = std::from_chars(begin, end, v);
    return begin != end && error == std::errc() && stop == end && std::isfinite(v);
}

}  // namespace

std::optional<double> CommandLine::number(const std::string& name) const {
    std::optional<std::string> text = value(name);
    if (!text) return std::nullopt;
    double v = 0;
    if (!parseNumber(text->data(), text->data() + text->size(), v))
        throw UsageError(name + ": expected a number, got '" + *text + "'");
    return v;
}

std::optional<std::vector<double>> CommandLine::numbers(const std::string& name, size_t count) const {
    std::optional<std::string> text = value(name);
    if (!text) return std::nullopt;
    std::vector<double> list;
    const char* begin = text->data();
    const char* end = begin + text->size();
    while (true) {
        const char* comma = std::find(begin, end, ',');
        double v = 0;
        if (!parseNumber(begin, comma, v)) return std::vector<double>();  // the caller names what it expected
        list.push_back(v);
        if (comma == end) break;
        begin = comma + 1;
    }
    if (list.size() != count) return std::vector<double>();
    return list;
}

}  // namespace dovetail
