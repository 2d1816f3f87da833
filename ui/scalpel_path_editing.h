#pragma once
// The scalpel-path panel's edits without ImGui (ui/scalpel_path_panel.h draws
// them): a new path from where the blade lies, a path with its entry or target
// moved, and the profile computed off the UI thread.
#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "planning/scalpel_path.h"
#include "scene/scene.h"

namespace dovetail {

// A path for `blade` from its pose now: the entry at its tip (the mesh's
// origin), the target `length` mm ahead along its -x (the blade's axis,
// planning/scalpel_path.h), depth 0, no structure.
ScalpelPath pathFromBlade(const Mesh& blade, double length = 50.0);

// The path with its entry (target) moved; the depth kept where the new
// length allows, else at the target. A point on the other end is refused by
// the edit's check (EditScalpelPath), not here.
ScalpelPath withEntry(ScalpelPath path, const glm::dvec3& entry);
ScalpelPath withTarget(ScalpelPath path, const glm::dvec3& target);

// The clearance profile of one path, computed on a thread of its own from a
// copy of the blade and the structure, so the window keeps drawing (the EDT of
// a head-sized volume takes a second or more). One computation at a time; a
// request made meanwhile waits for it, and only the last one made is kept.
class PathProfileWorker {
public:
    PathProfileWorker();
    ~PathProfileWorker();

    // Asks for the profile of `path` (its depth aside) in `scene`, unless the
    // profile held, or the one under way, is already for that set-up.
    void request(const Scene& scene, const ScalpelPath& path);
    // Takes a finished result in and starts the waiting request; call once a frame.
    void poll();
    bool computing() const { return running_.valid(); }
    // The profile of the set-up last requested, once computed (nullptr before).
    const PathProfile* profile() const { return done_ && doneKey_ == wanted_ ? &*done_ : nullptr; }
    // Why the last computation failed (empty when it did not).
    const std::string& error() const { return error_; }
    double lastSeconds() const { return lastSeconds_; }

private:
    struct Job;  // the copies a computation works on
    struct Result {
        std::optional<PathProfile> profile;
        std::string error;
        double seconds = 0.0;
    };
    void start(std::unique_ptr<Job> job);

    std::string wanted_;                  // the set-up last requested, as a key
    std::unique_ptr<Job> waiting_;
    std::future<Result> running_;
    std::string runningKey_;
    std::optional<PathProfile> done_;
    std::string doneKey_, error_;
    double lastSeconds_ = 0.0;
    std::shared_ptr<ClearanceCache> cache_;  // the distance transforms, kept between computations
};

}  // namespace dovetail
