#include "ui/pick_mode.h"

#include <algorithm>

#include "edit/plan_commands.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

size_t pointsNeeded(PickTool tool) {
    switch (tool) {
        case PickTool::Landmark: return 2;  // the patient's side, then the mesh's
        case PickTool::Distance: return 2;
        case PickTool::Angle: return 3;
        case PickTool::Off: break;
    }
    return 0;
}

template <typename Item>
std::vector<std::string> namesOf(const std::vector<Item>& items) {
    std::vector<std::string> names;
    for (const Item& item : items) names.push_back(item.name);
    return names;
}

const LandmarkPair* pairNamed(const Scene& scene, const std::string& name) {
    for (const LandmarkPair& pair : scene.plan.landmarks)
        if (pair.name == name) return &pair;
    return nullptr;
}

}  // namespace

std::string firstFreeName(const std::string& prefix, const std::vector<std::string>& taken) {
    for (size_t number = 1;; ++number) {
        std::string name = prefix + std::to_string(number);
        if (std::find(taken.begin(), taken.end(), name) == taken.end()) return name;
    }
}

void PickMode::start(PickTool tool, ObjectId mesh) {
    tool_ = tool;
    mesh_ = tool == PickTool::Landmark ? mesh : kNoObjectId;
    pending_.clear();
    message_.clear();
    replacing_.reset();
}

void PickMode::escape() {
    message_.clear();
    if (replacing_) endReplacing();
    else if (!pending_.empty()) pending_.clear();
    else stop();
}

void PickMode::startReplacing(const LandmarkPair& pair, LandmarkSide side) {
    const PickTool before = replacing_ ? replacing_->returnTo : tool_;
    const ObjectId beforeMesh = replacing_ ? returnMesh_ : mesh_;
    start(PickTool::Landmark, pair.mesh);
    replacing_ = LandmarkReplacing{pair.name, side, before};
    returnMesh_ = beforeMesh;
}

void PickMode::endReplacing() {
    const PickTool tool = replacing_->returnTo;
    start(tool, tool == PickTool::Landmark ? returnMesh_ : kNoObjectId);
}

PickOutcome PickMode::replace(const Scene& scene, const ScreenView& view, const glm::dvec2& pixel) {
    PickOutcome outcome;
    const LandmarkPair* pair = pairNamed(scene, replacing_->name);
    const Mesh* mesh = pair ? findMesh(scene, pair->mesh) : nullptr;
    if (!mesh) {  // undone or removed since
        endReplacing();
        outcome.message = message_ = "the pair '" + (pair ? pair->name : std::string()) + "' is gone: nothing re-placed";
        return outcome;
    }
    outcome.pick = ScenePicker(scene, options()).pick(view.ray(pixel));
    const bool patientSide = replacing_->side == LandmarkSide::Patient;
    if (outcome.pick.kind == PickedKind::Nothing) {
        outcome.message = message_ = patientSide ? "no volume under the cursor (only air: the ray gathers almost no opacity)"
                                                 : "'" + mesh->name + "' is not under the cursor";
        return outcome;
    }
    LandmarkPair moved = *pair;
    if (patientSide) moved.fixed = outcome.pick.world;
    else moved.moving = outcome.pick.local;  // the mesh's own frame, as a pair first placed
    outcome.command = std::make_unique<EditLandmark>(PlanEdit::Move, moved);
    endReplacing();
    return outcome;
}

PickOptions PickMode::options() const {
    PickOptions options;
    if (tool_ == PickTool::Landmark) {
        const bool patientSide = replacing_ ? replacing_->side == LandmarkSide::Patient : pending_.empty();
        options.meshes = !patientSide;
        options.volumes = patientSide;
        options.onlyMesh = mesh_;
    }
    return options;
}

std::string PickMode::prompt(const Scene& scene) const {
    switch (tool_) {
        case PickTool::Off: return "";
        case PickTool::Landmark: {
            const Mesh* mesh = findMesh(scene, mesh_);
            if (!mesh) return "select a mesh to place its landmarks";
            if (replacing_)
                return replacing_->side == LandmarkSide::Patient
                           ? "click the new point of '" + replacing_->name + "' on the patient (a volume) (Esc: keep it)"
                           : "click the new point of '" + replacing_->name + "' on '" + mesh->name + "' (Esc: keep it)";
            if (pending_.empty()) return "click the landmark on the patient (a volume)";
            return "click the same landmark on '" + mesh->name + "' (Esc: drop the first point)";
        }
        case PickTool::Distance:
            return pending_.empty() ? "click the distance's first point" : "click its second point (Esc: start again)";
        case PickTool::Angle:
            if (pending_.empty()) return "click the angle's first arm end";
            if (pending_.size() == 1) return "click its vertex (Esc: start again)";
            return "click its second arm end (Esc: start again)";
    }
    return "";
}

PickOutcome PickMode::click(const Scene& scene, const ScreenView& view, const glm::dvec2& pixel) {
    PickOutcome outcome;
    if (!active()) return outcome;
    if (replacing_) return replace(scene, view, pixel);
    const Mesh* mesh = findMesh(scene, mesh_);
    if (tool_ == PickTool::Landmark && !mesh) {
        outcome.message = message_ = "select a mesh to place its landmarks";
        return outcome;
    }
    outcome.pick = ScenePicker(scene, options()).pick(view.ray(pixel));
    if (outcome.pick.kind == PickedKind::Nothing) {
        const bool patientSide = tool_ == PickTool::Landmark && pending_.empty();
        outcome.message = tool_ != PickTool::Landmark ? "nothing under the cursor to place a point on"
                          : patientSide               ? "no volume under the cursor (only air: the ray gathers almost no opacity)"
                                                      : "'" + mesh->name + "' is not under the cursor";
        message_ = outcome.message;
        return outcome;
    }
    message_.clear();
    pending_.push_back(outcome.pick.world);
    if (pending_.size() < pointsNeeded(tool_)) return outcome;
    if (tool_ == PickTool::Landmark) {
        LandmarkPair pair;
        pair.name = firstFreeName("L", namesOf(scene.plan.landmarks));
        pair.mesh = mesh_;
        pair.fixed = pending_[0];
        pair.moving = outcome.pick.local;  // the mesh's own frame: it stays on the mesh as the mesh moves
        outcome.command = std::make_unique<EditLandmark>(PlanEdit::Add, pair);
    } else {
        Measurement measurement;
        measurement.name = firstFreeName(tool_ == PickTool::Angle ? "angle " : "distance ",
                                         namesOf(scene.plan.measurements));
        measurement.points = pending_;
        outcome.command = std::make_unique<EditMeasurement>(PlanEdit::Add, measurement);
    }
    pending_.clear();
    return outcome;
}

bool ClickOrDrag::becameDrag(const glm::dvec2& at) {
    if (!pressedAt_ || glm::length(at - *pressedAt_) <= kSlopPixels) return false;
    pressedAt_.reset();
    return true;
}

bool ClickOrDrag::release() {
    const bool click = pressedAt_.has_value();
    pressedAt_.reset();
    return click;
}

}  // namespace dovetail
