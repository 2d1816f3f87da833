#pragma once
#include <stdexcept>
#include <string>

namespace dovetail {

// Bad input: names the file and the field. The CLI prints it and exits with 2.
class InputError : public std::runtime_error {
public:
    InputError(const std::string& file, const std::string& field, const std::string& message);
    const std::string& file() const { return file_; }
    const std::string& field() const { return field_; }

private:
    std::string file_;
    std::string field_;
};

}  // namespace dovetail
