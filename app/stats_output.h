#pragma once
#include <string>

#include "render/frame_stats.h"

namespace dovetail {

std::string statsJson(const FrameStats& stats);
// Written whole or not at all (temporary file, then rename).
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace dovetail
