#pragma once
#include <cstdint>

namespace dovetail {

// A volume's or mesh's identity in its scene: unique among all its volumes and
// meshes, kept by saving and loading, never reused for another object. Names
// are for people (and session files); ids are for code holding on to an object.
using ObjectId = uint32_t;
constexpr ObjectId kNoObjectId = 0;  // not yet assigned
constexpr ObjectId kMaxObjectId = 2147483647;  // what a scene file may give

}  // namespace dovetail
