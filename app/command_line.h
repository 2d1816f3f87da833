#pragma once
// A small long-option parser: `--name value` and `--flag`, positionals in order.
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace dovetail {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CommandLine {
    std::vector<std::string> positionals;
    std::map<std::string, std::string> values;
    std::set<std::string> flags;

    // `valued` options take the next word; `switches` take none; others are errors.
    static CommandLine parse(const std::vector<std::string>& words, const std::set<std::string>& valued,
                             const std::set<std::string>& switches);
    bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
    std::optional<std::string> value(const std::string& name) const;
    // An integer option within [low, high], or nothing when absent. The whole
    // word must be the number: no sign but '-', no spaces, nothing after it.
    std::optional<int> integer(const std::string& name, int low, int high) const;
    // A finite number option, as strictly, or nothing when absent.
    std::optional<double> number(const std::string& name) const;
    // `count` finite numbers separated by commas ("1,2,3"), as strictly; an
    // empty list when the word is not that (the caller says what it expected).
    std::optional<std::vector<double>> numbers(const std::string& name, size_t count) const;
    // An output file option, or nothing when absent: its extension (in any
    // case) one of `extensions`, its folder there and writable, checked now,
    // before the work that produces it.
    std::optional<std::string> outputPath(const std::string& name, std::initializer_list<const char*> extensions) const;
};

}  // namespace dovetail
