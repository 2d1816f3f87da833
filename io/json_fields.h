#pragma once
// Typed reads from a JSON tree that name the JSON path on every error
// (`meshes[2].color: expected 4 numbers`).
#include <initializer_list>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace dovetail {

// Parses JSON text; an error (a literal NaN or Infinity, a number beyond
// double range, bad syntax) throws InputError naming `file`, the JSON path the
// parser had reached, the line and the column.
nlohmann::json parseJsonText(const std::string& text, const std::string& file);

class JsonFields {
public:
    JsonFields(const nlohmann::json& value, std::string path, const std::string& file)
        : value_(value), path_(std::move(path)), file_(file) {}

    const nlohmann::json& value() const { return value_; }
    const std::string& path() const { return path_; }
    [[noreturn]] void fail(const std::string& message) const;

    // This node must be an object whose keys are all in `allowed`.
    void expectObject(std::initializer_list<const char*> allowed) const;
    bool has(const char* key) const { return value_.is_object() && value_.contains(key); }
    JsonFields child(const char* key) const;
    JsonFields element(size_t index) const;
    size_t arraySize() const;  // fails unless an array

    double number() const;
    double positiveNumber() const;
    int integer(int low, int high) const;
    bool boolean() const;
    std::string string() const;
    glm::dvec3 vec3() const;
    glm::dvec4 vec4() const;
    glm::dvec3 vec3Or(const char* key, glm::dvec3 fallback) const;
    double numberOr(const char* key, double fallback) const;

private:
    const nlohmann::json& value_;
    std::string path_;
    const std::string& file_;
};

}  // namespace dovetail
