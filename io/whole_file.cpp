#include "io/whole_file.h"

#include <filesystem>
#include <fstream>

#include "io/input_error.h"

namespace dovetail {

void writeWholeFile(const std::string& path, const std::string& bytes, const std::string& what) {
    std::filesystem::path target(path);
    std::string hiddenName = target.filename().string();
    hiddenName.insert(hiddenName.begin(), '.');
    hiddenName.append(".partial");
    std::filesystem::path temporary = target.parent_path() / hiddenName;
    bool written = false;
    {
        std::ofstream out(temporary, std::ios::binary);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        written = static_cast<bool>(out);
    }
    std::error_code error;
    if (written) std::filesystem::rename(temporary, target, error);
    if (!written || error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw InputError(path, "", "cannot write the " + what);
    }
}

}  // namespace dovetail
