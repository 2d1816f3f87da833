#include "render/transfer_capacity.h"

namespace dovetail {
namespace {

int pointCount(const Volume& volume) { return static_cast<int>(volume.transfer.points.size()); }

}  // namespace

void TransferCapacities::reset(const Scene& scene) {
    capacities_.clear();
    for (const Volume& volume : scene.volumes) capacities_.push_back(pointCount(volume) + headroom_);
}

bool TransferCapacities::fit(const Scene& scene) const {
    if (scene.volumes.size() != capacities_.size()) return false;
    for (size_t v = 0; v < capacities_.size(); ++v)
        if (pointCount(scene.volumes[v]) > capacities_[v]) return false;
    return true;
}

bool TransferCapacities::grow(const Scene& scene) {
    if (scene.volumes.size() != capacities_.size()) {
        reset(scene);
        return true;
    }
    bool grew = false;
    for (size_t v = 0; v < capacities_.size(); ++v) {
        if (pointCount(scene.volumes[v]) <= capacities_[v]) continue;
        capacities_[v] = pointCount(scene.volumes[v]) + headroom_;
        grew = true;
    }
    return grew;
}

}  // namespace dovetail
