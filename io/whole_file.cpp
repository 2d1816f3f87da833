#include "io/whole_file.h"

#include <filesystem>
#include <fstream>

#include "io/input_error.h"

namespace dovetail {

namespace {

// The hidden file a write goes to before it is renamed over `target`.
std::filesystem::path temporaryFor(const std::filesystem::path& target) {
    std::string hiddenName = target.filename().string();
    hiddenName.insert(hiddenName.begin(), '.');
    hiddenName.append(".partial");
    return target.parent_path() / hiddenName;
}

}  // namespace

std::string unwritablePathReason(const std::string& path) {
    std::filesystem::path target(path);
    std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
    std::error_code error;
    if (target.filename().empty() || std::filesystem::is_directory(target, error)) return "is a folder, not a file";
    if (!std::filesystem::exists(folder, error)) return "the folder " + folder.string() + " does not exist";
    if (!std::filesystem::is_directory(folder, error)) return folder.string() + " is not a folder";
    // Tried, not guessed from permissions: root, read-only mounts and ACLs all answer alike.
    std::filesystem::path probe = temporaryFor(target);
    {
        std::ofstream out(probe, std::ios::binary | std::ios::app);
        if (!out) return "cannot write in " + folder.string();
    }
    std::filesystem::remove(probe, error);
    return "";
}

void writeWholeFile(const std::string& path, const std::string& bytes, const std::string& what) {
    std::filesystem::path target(path);
    std::filesystem::path temporary = temporaryFor(target);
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
