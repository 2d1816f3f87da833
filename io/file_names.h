#pragma once
#include <string>

namespace dovetail {

// A file's extension in lower case (".stl" for "PLATE.STL"): readers, writers
// and default units go by it, whatever case the name is written in.
std::string lowerCaseExtension(const std::string& path);

}  // namespace dovetail
