#pragma once
#include <string>

#include "scene/image.h"

namespace dovetail {

// Writes by extension: .png (8 bits per channel, RGB, linear values rounded) or
// .pfm (32-bit float RGB), whole or not at all (whole_file.h): a failed write
// leaves no half-written image. Throws InputError.
void writeImage(const Image& image, const std::string& path);

// Reads .pfm or .png back into linear floats. Throws InputError.
Image readImage(const std::string& path);

}  // namespace dovetail
