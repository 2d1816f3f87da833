#include "io/json_fields.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "io/input_error.h"

namespace dovetail {
namespace {

// Follows the parser through the text to say where it stopped: the JSON path
// of the value being read, and the byte it failed at.
class PathTracker : public nlohmann::json_sax<nlohmann::json> {
public:
    bool null() override { return valueDone(); }
    bool boolean(bool) override { return valueDone(); }
    bool number_integer(number_integer_t) override { return valueDone(); }
    bool number_unsigned(number_unsigned_t) override { return valueDone(); }
    bool number_float(number_float_t, const string_t&) override { return valueDone(); }
    bool string(string_t&) override { return valueDone(); }
    bool binary(binary_t&) override { return valueDone(); }
    bool start_object(std::size_t) override {
        levels_.push_back({false, 0, ""});
        return true;
    }
    bool key(string_t& name) override {
        levels_.back().key = name;
        return true;
    }
    bool end_object() override {
        levels_.pop_back();
        return valueDone();
    }
    bool start_array(std::size_t) override {
        levels_.push_back({true, 0, ""});
        return true;
    }
    bool end_array() override {
        levels_.pop_back();
        return valueDone();
    }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::json::exception& error) override {
        failedAt_ = position;
        reason_ = error.what();
        return false;
    }

    std::string path() const {
        std::string text;
        for (const Level& level : levels_) {
            if (level.array) text += "[" + std::to_string(level.index) + "]";
            else if (!level.key.empty()) text += (text.empty() ? "" : ".") + level.key;
        }
        return text;
    }
    std::size_t failedAt() const { return failedAt_; }
    // The library's reason without its "[json.exception...] parse error at line ..: " prefix.
    std::string reason() const {
        std::string text = reason_;
        size_t bracket = text.find("] ");
        if (text.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) text.erase(0, bracket + 2);
        if (text.rfind("parse error", 0) == 0) {
            size_t colon = text.find(": ");
            if (colon != std::string::npos) text.erase(0, colon + 2);
        }
        return text;
    }

private:
    struct Level {
        bool array;
        size_t index;
        std::string key;
    };
    bool valueDone() {
        if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
        return true;
    }
    std::vector<Level> levels_;
    std::size_t failedAt_ = 0;
    std::string reason_;
};

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception&) {
        // Parsed again, only to say where: errors are rare, scene files small.
        PathTracker tracker;
        nlohmann::json::sax_parse(text, &tracker);
        // The parser's position counts the characters read, the failing one last.
        size_t last = std::min(tracker.failedAt(), text.size());
        size_t newline = last == 0 ? std::string::npos : text.rfind('\n', last - 1);
        size_t lineStart = newline == std::string::npos ? 0 : newline + 1;
        size_t line = 1 + std::count(text.begin(), text.begin() + lineStart, '\n');
        size_t column = last - lineStart;
        std::string where = tracker.path().empty() ? "" : " at " + tracker.path();
        throw InputError(file, "", "not valid JSON" + where + " (line " + std::to_string(line) + ", column " +
                                       std::to_string(std::max<size_t>(column, 1)) + "): " + tracker.reason());
    }
}

void JsonFields::fail(const std::string& message) const {
    throw InputError(file_, path_.empty() ? "(top level)" : path_, message);
}

void JsonFields::expectObject(std::initializer_list<const char*> allowed) const {
    if (!value_.is_object()) fail("expected an object");
    for (const auto& [key, unused] : value_.items()) {
        bool known = false;
        for (const char* name : allowed) known = known || key == name;
        if (!known) {
            std::string list;
            for (const char* name : allowed) list += std::string(list.empty() ? "" : ", ") + name;
            JsonFields(unused, path_.empty() ? key : path_ + "." + key, file_)
                .fail("unknown key (expected one of: " + list + ")");
        }
    }
}

JsonFields JsonFields::child(const char* key) const {
    std::string childPath = path_.empty() ? key : path_ + "." + key;
    if (!has(key)) JsonFields(value_, childPath, file_).fail("missing");
    return JsonFields(value_.at(key), childPath, file_);
}

JsonFields JsonFields::element(size_t index) const {
    return JsonFields(value_.at(index), path_ + "[" + std::to_string(index) + "]", file_);
}

size_t JsonFields::arraySize() const {
    if (!value_.is_array()) fail("expected a list");
    return value_.size();
}

double JsonFields::number() const {
    if (!value_.is_number()) fail("expected a number");
    double v = value_.get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
}

double JsonFields::positiveNumber() const {
    double v = number();
    if (!(v > 0)) fail("expected a number greater than 0");
    return v;
}

int JsonFields::integer(int low, int high) const {
    if (!value_.is_number_integer() && !value_.is_number_unsigned())
        fail("expected an integer");
    double v = value_.get<double>();
    if (v < low || v > high)
        fail("expected an integer from " + std::to_string(low) + " to " + std::to_string(high));
    return static_cast<int>(v);
}

bool JsonFields::boolean() const {
    if (!value_.is_boolean()) fail("expected true or false");
    return value_.get<bool>();
}

std::string JsonFields::string() const {
    if (!value_.is_string()) fail("expected a string");
    return value_.get<std::string>();
}

glm::dvec3 JsonFields::vec3() const {
    if (!value_.is_array() || value_.size() != 3) fail("expected 3 numbers");
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
        if (!value_[i].is_number()) fail("expected 3 numbers");
        v[i] = element(i).number();
    }
    return v;
}

glm::dvec4 JsonFields::vec4() const {
    if (!value_.is_array() || value_.size() != 4) fail("expected 4 numbers");
    glm::dvec4 v;
    for (int i = 0; i < 4; ++i) {
        if (!value_[i].is_number()) fail("expected 4 numbers");
        v[i] = element(i).number();
    }
    return v;
}

glm::dvec3 JsonFields::vec3Or(const char* key, glm::dvec3 fallback) const {
    return has(key) ? child(key).vec3() : fallback;
}

double JsonFields::numberOr(const char* key, double fallback) const {
    return has(key) ? child(key).number() : fallback;
}

}  // namespace dovetail
