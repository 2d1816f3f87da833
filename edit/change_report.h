#pragma once
// What edits changed, for whoever keeps something derived from the scene up
// to date (the renderer reads and clears the Document's report each frame).
#include <cstdint>
#include <map>

#include "scene/object_id.h"

namespace dovetail {

// What changed in one volume or mesh, as flags; each says what to redo:
//   Geometry          its triangles or voxels: upload that object again
//   Placement         its transform: a matrix
//   Appearance        a mesh's colour (opacity included) or lit; a volume's opacity scale
//   TransferFunction  a volume's transfer function (points added or removed included)
//   Visibility        shown or hidden
//   Shading           a volume's gradient shading (on or off, its terms)
enum class Change : uint32_t {
    None = 0,
    Geometry = 1u << 0,
    Placement = 1u << 1,
    Appearance = 1u << 2,
    TransferFunction = 1u << 3,
    Visibility = 1u << 4,
    Shading = 1u << 5,
};
constexpr Change operator|(Change a, Change b) { return Change(uint32_t(a) | uint32_t(b)); }
constexpr Change operator&(Change a, Change b) { return Change(uint32_t(a) & uint32_t(b)); }
constexpr Change& operator|=(Change& a, Change b) { return a = a | b; }
// True when `changes` holds every flag of `flags`.
constexpr bool contains(Change changes, Change flags) { return flags != Change::None && (changes & flags) == flags; }

class ChangeReport {
public:
    void addObject(ObjectId object, Change change);
    void addCamera() { camera_ = true; }
    void addRenderSettings() { renderSettings_ = true; }
    void merge(const ChangeReport& other);
    void clear();

    // Change::None for an object nothing changed.
    Change object(ObjectId object) const;
    // Every changed object by id (ascending), with what changed.
    const std::map<ObjectId, Change>& objects() const { return objects_; }
    bool camera() const { return camera_; }
    bool renderSettings() const { return renderSettings_; }
    bool empty() const { return objects_.empty() && !camera_ && !renderSettings_; }

    bool operator==(const ChangeReport&) const = default;

private:
    std::map<ObjectId, Change> objects_;
    bool camera_ = false;
    bool renderSettings_ = false;
};

}  // namespace dovetail
