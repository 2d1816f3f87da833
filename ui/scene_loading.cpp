#include "ui/scene_loading.h"

#include "io/input_error.h"
#include "io/scene_file.h"

namespace dovetail {
namespace {

LoadedScene load(const std::string& path, const std::function<Scene()>& read) {
    LoadedScene loaded;
    loaded.path = path;
    try {
        loaded.scene = read ? read() : loadSceneFile(path);
    } catch (const InputError& error) {
        loaded.error = error.what();
    } catch (const std::exception& error) {  // out of memory, a library's own failure
        loaded.error = path + ": " + error.what();
    }
    return loaded;
}

}  // namespace

void SceneLoading::start(const std::string& path, std::function<Scene()> read) {
    if (future_.valid()) future_.wait();
    path_ = path;
    started_ = std::chrono::steady_clock::now();
    future_ = std::async(std::launch::async, load, path, std::move(read));
}

double SceneLoading::secondsRunning() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::optional<LoadedScene> SceneLoading::take() {
    if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
        return std::nullopt;
    return future_.get();
}

}  // namespace dovetail
