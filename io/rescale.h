#pragma once
#include "scene/volume.h"

namespace dovetail {

// value = stored * slope + intercept. Integer data stays integer (int16 where
// every result fits, as CT in Hounsfield units does); otherwise float32.
void applyRescale(Volume& volume, double slope, double intercept);

}  // namespace dovetail
