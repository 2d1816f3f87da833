#include "ui/scalpel_path_editing.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "scene/scene_objects.h"

namespace dovetail {

ScalpelPath pathFromBlade(const Mesh& blade, double length) {
    ScalpelPath path;
    path.mesh = blade.id;
    path.entry = glm::dvec3(blade.transform[3]);
    const glm::dvec3 handle = glm::dvec3(blade.transform[0]);
    const double scale = glm::length(handle);
    path.target = path.entry - length * (scale > 0 ? handle / scale : glm::dvec3(0, 0, 1));
    return path;
}

namespace {

ScalpelPath clampedDepth(ScalpelPath path) {
    path.depth = std::clamp(path.depth, 0.0, pathLength(path));
    return path;
}

}  // namespace

ScalpelPath withEntry(ScalpelPath path, const glm::dvec3& entry) {
    path.entry = entry;
    return clampedDepth(path);
}

ScalpelPath withTarget(ScalpelPath path, const glm::dvec3& target) {
    path.target = target;
    return clampedDepth(path);
}

struct PathProfileWorker::Job {
    std::string key;
    Scene scene;  // the blade and the structure only
    ScalpelPath path;
};

namespace {

void appendNumbers(std::string& key, std::initializer_list<double> numbers) {
    char text[32];
    for (double number : numbers) {
        std::snprintf(text, sizeof text, "%.17g ", number);
        key += text;
    }
}

}  // namespace

PathProfileWorker::PathProfileWorker() : cache_(std::make_shared<ClearanceCache>()) {}

PathProfileWorker::~PathProfileWorker() {
    if (running_.valid()) running_.wait();
}

namespace {

// What the profile depends on: the path less its depth, the blade's
// triangles and the structure's voxels and placement (not the blade's pose).
std::string setupKey(const Scene& scene, const ScalpelPath& path) {
    std::string key;
    appendNumbers(key, {double(path.mesh), path.entry.x, path.entry.y, path.entry.z, path.target.x, path.target.y,
                        path.target.z, path.margin, double(path.profileSamples), double(path.structure.object),
                        path.structure.threshold.value_or(-1e300)});
    if (const Mesh* blade = findMesh(scene, path.mesh)) appendNumbers(key, {double(blade->positions.size())});
    auto appendPlacement = [&](const glm::dmat4& transform) {
        for (int c = 0; c < 4; ++c)
            appendNumbers(key, {transform[c].x, transform[c].y, transform[c].z, transform[c].w});
    };
    if (path.structure.isVolume()) {
        if (const Volume* volume = findVolume(scene, path.structure.object)) {
            appendPlacement(volume->transform);
            appendNumbers(key, {double(volume->voxels.count())});
        }
    } else if (const Mesh* structure = findMesh(scene, path.structure.object)) {
        appendPlacement(structure->transform);
        appendNumbers(key, {double(structure->positions.size())});
    }
    return key;
}

}  // namespace

void PathProfileWorker::request(const Scene& scene, const ScalpelPath& path) {
    // Asked every frame: the key first, the copies only for a new set-up.
    std::string key = setupKey(scene, path);
    if (key == wanted_) return;
    wanted_ = key;
    // (A finished profile is kept only while nothing runs: the running one replaces it.)
    if (doneKey_ == key && !running_.valid()) return;
    if (running_.valid() && runningKey_ == key) {
        waiting_.reset();
        return;
    }
    auto job = std::make_unique<Job>();
    job->key = std::move(key);
    job->path = path;
    job->path.depth = 0.0;
    if (const Mesh* blade = findMesh(scene, path.mesh)) job->scene.meshes.push_back(*blade);
    if (path.structure.isVolume()) {
        if (const Volume* volume = findVolume(scene, path.structure.object)) job->scene.volumes.push_back(*volume);
    } else if (const Mesh* structure = findMesh(scene, path.structure.object)) {
        job->scene.meshes.push_back(*structure);
    }
    if (running_.valid()) waiting_ = std::move(job);
    else start(std::move(job));
}

void PathProfileWorker::start(std::unique_ptr<Job> job) {
    runningKey_ = job->key;
    std::shared_ptr<ClearanceCache> cache = cache_;
    running_ = std::async(std::launch::async, [job = std::shared_ptr<Job>(std::move(job)), cache]() {
        Result result;
        const auto started = std::chrono::steady_clock::now();
        try {
            if (job->path.structure.object == kNoObjectId) throw std::invalid_argument("the path has no structure");
            result.profile = clearanceProfile(job->scene, job->path, *cache);
        } catch (const std::exception& error) {
            result.error = error.what();
        }
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return result;
    });
}

void PathProfileWorker::poll() {
    if (!running_.valid() || running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    Result result = running_.get();
    doneKey_ = runningKey_;
    done_ = std::move(result.profile);
    error_ = result.error;
    lastSeconds_ = result.seconds;
    if (waiting_) start(std::move(waiting_));
}

}  // namespace dovetail
