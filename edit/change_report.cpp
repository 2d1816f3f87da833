#include "edit/change_report.h"

namespace dovetail {

void ChangeReport::addObject(ObjectId object, Change change) {
    if (change != Change::None) objects_[object] |= change;
}

void ChangeReport::merge(const ChangeReport& other) {
    for (const auto& [object, change] : other.objects_) addObject(object, change);
    camera_ = camera_ || other.camera_;
    renderSettings_ = renderSettings_ || other.renderSettings_;
}

void ChangeReport::clear() { *this = ChangeReport(); }

Change ChangeReport::object(ObjectId object) const {
    auto found = objects_.find(object);
    return found == objects_.end() ? Change::None : found->second;
}

}  // namespace dovetail
