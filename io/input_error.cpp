#include "io/input_error.h"

namespace dovetail {
namespace {
std::string compose(const std::string& file, const std::string& field, const std::string& message) {
    std::string text = file;
    if (!field.empty()) {
        if (!text.empty()) text.append(": ");
        text.append(field);
    }
    text.append(": ");
    text.append(message);
    return text;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& field, const std::string& message)
    : std::runtime_error(compose(file, field, message)), file_(file), field_(field) {}

}  // namespace dovetail
