#pragma once
// Placing plan points by clicking in the 3D view (no window, GL or ImGui): a
// click casts the pixel's ray (ui/screen_view.h, the render's camera) through
// ScenePicker (planning/picking.h), and once an item has all its points it
// becomes one command for the document:
//   - a landmark pair: first the point on the patient (volumes only: meshes
//     are looked through), then the same point on the pair's mesh (that mesh
//     only): AddLandmark;
//   - a distance (two points) or an angle (three, at the middle one), on
//     whatever is nearest: AddMeasurement.
//   - one side of an existing pair placed again (a mis-click mended): one
//     click, on a volume for the patient's side or on the pair's mesh for
//     the mesh's, moves that point alone: MoveLandmark, one undo step; the
//     mode then goes back to the tool it was in.
// The points placed before the item is complete are pending here, not in the
// plan: Esc drops them (a second Esc leaves the mode).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "edit/command.h"
#include "planning/picking.h"
#include "ui/screen_view.h"

namespace dovetail {

enum class PickTool { Off, Landmark, Distance, Angle };
enum class LandmarkSide { Patient, Mesh };

// The pair whose one side the next click places again.
struct LandmarkReplacing {
    std::string name;
    LandmarkSide side = LandmarkSide::Patient;
    PickTool returnTo = PickTool::Off;  // the tool before, taken up again after the click or Esc
};

// What one click did.
struct PickOutcome {
    Pick pick;                         // what the ray met (PickedKind::Nothing: the click placed nothing)
    std::unique_ptr<Command> command;  // set when the click completed an item
    std::string message;               // why nothing was placed, for the user
};

class PickMode {
public:
    PickTool tool() const { return tool_; }
    bool active() const { return tool_ != PickTool::Off; }
    // Starts placing with `tool`, dropping any pending points; a landmark pair
    // belongs to `mesh` (its moving side is picked on it).
    void start(PickTool tool, ObjectId mesh = kNoObjectId);
    void stop() { start(PickTool::Off); }
    // Esc: drops the pending points, or leaves the mode when there are none;
    // while re-placing a side, goes back to the tool before.
    void escape();
    // The next click places `side` of `pair` again (pending points dropped).
    void startReplacing(const LandmarkPair& pair, LandmarkSide side);
    const std::optional<LandmarkReplacing>& replacing() const { return replacing_; }

    // The pick through `pixel` (image pixels of `view`) and what it places.
    PickOutcome click(const Scene& scene, const ScreenView& view, const glm::dvec2& pixel);

    // What the next click may hit (PickOptions::meshes, volumes, onlyMesh).
    PickOptions options() const;
    // The points placed so far, world mm, in order.
    const std::vector<glm::dvec3>& pending() const { return pending_; }
    ObjectId mesh() const { return mesh_; }
    // The next click's instruction: "click the point on the patient (a volume)".
    std::string prompt(const Scene& scene) const;
    // Why the last click placed nothing; empty after one that placed a point.
    const std::string& message() const { return message_; }

private:
    PickTool tool_ = PickTool::Off;
    ObjectId mesh_ = kNoObjectId;
    std::vector<glm::dvec3> pending_;
    std::string message_;
    std::optional<LandmarkReplacing> replacing_;
    ObjectId returnMesh_ = kNoObjectId;  // the landmark tool's mesh before re-placing

    PickOutcome replace(const Scene& scene, const ScreenView& view, const glm::dvec2& pixel);
    void endReplacing();
};

// The first of "PREFIX1", "PREFIX2", ... that `taken` does not hold.
std::string firstFreeName(const std::string& prefix, const std::vector<std::string>& taken);

// A left press that becomes a click on release, unless the cursor went more
// than kSlopPixels away first (then it is a drag: the camera orbits).
class ClickOrDrag {
public:
    static constexpr double kSlopPixels = 4.0;
    void press(const glm::dvec2& at) { pressedAt_ = at; }
    bool held() const { return pressedAt_.has_value(); }
    const glm::dvec2& pressedAt() const { return *pressedAt_; }
    // While held: true once, when the cursor first leaves the slop (the press is then a drag).
    bool becameDrag(const glm::dvec2& at);
    // The release: true when the press was a click.
    bool release();
    void cancel() { pressedAt_.reset(); }

private:
    std::optional<glm::dvec2> pressedAt_;
};

}  // namespace dovetail
