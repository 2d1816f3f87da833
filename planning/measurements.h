#pragma once
// The values of distance and angle markups (scene/plan_objects.h).
#include <string>

#include "scene/plan_objects.h"

namespace dovetail {

// A distance in mm (two points); an angle in degrees (three points, at the
// middle one, from 0 to 180). NaN for an angle with an arm of zero length.
double measurementValue(const Measurement& measurement);
const char* measurementUnit(const Measurement& measurement);  // "mm" or "deg"
// "gap: 12.5 mm", "cup inclination: 40.2 deg".
std::string measurementText(const Measurement& measurement);

}  // namespace dovetail
