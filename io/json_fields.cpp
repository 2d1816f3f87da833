#include "io/json_fields.h"

#include <cmath>

#include "io/input_error.h"

namespace dovetail {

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
