#include "ui/session_panel.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "io/scene_values.h"
#include "io/session_file.h"
#include "ui/session_recording.h"

namespace dovetail {
namespace {

namespace fs = std::filesystem;

void setField(std::array<char, 1024>& field, const std::string& text) {
    std::strncpy(field.data(), text.c_str(), field.size() - 1);
    field.back() = '\0';
}

// Beside `file`: its stem and `suffix`.
std::string besides(const std::string& file, const std::string& suffix) {
    fs::path path(file);
    return (path.parent_path() / (path.stem().string() + suffix)).string();
}

}  // namespace

SessionPanel::SessionPanel(Document& document, std::string scenePath)
    : document_(document), scenePath_(std::move(scenePath)) {
    setField(pathField_, besides(scenePath_, ".session.jsonl"));
}

void SessionPanel::startReplay(const std::string& sessionPath, ViewerMessages& messages) {
    try {
        SessionFile session = readSessionFile(sessionPath);
        for (const std::string& warning : session.warnings) messages.warnings.push_back(warning);
        timeline_ = std::make_unique<ReplayTimeline>(document_, std::move(session), scenePath_);
        setField(pathField_, besides(sessionPath, ".continued.jsonl"));
    } catch (const std::exception& error) {
        messages.error(std::string("Cannot replay the session: ") + error.what());
    }
}

void SessionPanel::recordFromStart(const std::string& sessionPath, ViewerMessages& messages) {
    setField(pathField_, sessionPath);
    try {
        recorder_ = std::make_unique<SessionRecorder>(document_, sessionPath, scenePath_);
    } catch (const std::exception& error) {
        messages.error(std::string("Cannot record the session: ") + error.what());
    }
}

void SessionPanel::record(ViewerMessages& messages) {
    try {
        recorder_ = startSessionRecording(document_, pathField_.data(), scenePath_, timeline_.get());
    } catch (const std::exception& error) {
        messages.error(std::string("Cannot record the session: ") + error.what());
    }
}

void SessionPanel::stop() {
    if (!recorder_) return;
    lastRecorded_ = recorder_->path();
    recorder_.reset();
}

void SessionPanel::advance() {
    const Clock::time_point now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - lastAdvance_).count();
    lastAdvance_ = now;
    if (timeline_) timeline_->advance(seconds);
}

void SessionPanel::keys(const FrameInput& input) {
    if (!timeline_) return;
    if (input.pressed(GLFW_KEY_SPACE)) {
        if (timeline_->playing()) timeline_->pause();
        else timeline_->play();
        lastAdvance_ = Clock::now();  // the time before the press is not played
    }
    for (int i = input.presses(GLFW_KEY_PERIOD); i > 0; --i) timeline_->stepForward();
    for (int i = input.presses(GLFW_KEY_COMMA); i > 0; --i) timeline_->stepBack();
    for (int i = input.presses(GLFW_KEY_RIGHT_BRACKET); i > 0; --i) timeline_->setSpeed(timeline_->speed() * 2.0);
    for (int i = input.presses(GLFW_KEY_LEFT_BRACKET); i > 0; --i) timeline_->setSpeed(timeline_->speed() / 2.0);
}

void SessionPanel::draw(ViewerMessages& messages) {
    buttons_ = nlohmann::json::object();
    if (!ImGui::CollapsingHeader("Session", ImGuiTreeNodeFlags_DefaultOpen)) return;
    auto remember = [this](const char* name) {
        ImVec2 low = ImGui::GetItemRectMin(), high = ImGui::GetItemRectMax();
        buttons_[name] = {low.x, low.y, high.x, high.y};
    };
    if (timeline_) {
        ReplayTimeline& timeline = *timeline_;
        if (ImGui::Button(timeline.playing() ? "Pause" : "Play")) {
            if (timeline.playing()) timeline.pause();
            else timeline.play();
            lastAdvance_ = Clock::now();
        }
        remember("play");
        ImGui::SameLine();
        if (ImGui::Button("<")) timeline.stepBack();
        remember("previous");
        ImGui::SameLine();
        if (ImGui::Button(">")) timeline.stepForward();
        remember("next");
        ImGui::SameLine();
        ImGui::Text("event %zu / %zu", timeline.applied(), timeline.eventCount());
        // The scrub bar: the state at the slider's time, as replay shows it.
        float time = static_cast<float>(timeline.time());
        if (ImGui::SliderFloat("time (s)", &time, 0.0f, static_cast<float>(timeline.duration()), "%.2f"))
            timeline.seek(time);
        remember("time");
        float speed = static_cast<float>(timeline.speed());
        if (ImGui::SliderFloat("speed", &speed, float(ReplayTimeline::kSlowest), float(ReplayTimeline::kFastest),
                               "%.2fx", ImGuiSliderFlags_Logarithmic))
            timeline.setSpeed(speed);
        if (timeline.takenOver())
            ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "taken over at %.2f s: your edits (Play goes back)",
                               timeline.time());
    }
    ImGui::InputText("file", pathField_.data(), pathField_.size());
    remember("path");
    if (!recorder_) {
        if (ImGui::Button("Record")) record(messages);
        remember("record");
        if (!lastRecorded_.empty()) {
            ImGui::SameLine();
            ImGui::TextDisabled("recorded %s", lastRecorded_.c_str());
        }
    } else {
        const bool stopping = ImGui::Button("Stop");
        remember("stop");
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "recording: %zu events", recorder_->eventsWritten());
        if (stopping) stop();
    }
}

nlohmann::json SessionPanel::state(double pixelsPerUnit) const {
    nlohmann::json state;
    if (timeline_) {
        state["replay"] = {{"time", timeline_->time()},          {"duration", timeline_->duration()},
                           {"applied", timeline_->applied()},    {"events", timeline_->eventCount()},
                           {"playing", timeline_->playing()},    {"speed", timeline_->speed()},
                           {"taken_over", timeline_->takenOver()}};
    }
    state["recording"] = recorder_ ? recorder_->path() : "";
    state["last_recorded"] = lastRecorded_;
    state["path_field"] = pathField_.data();
    for (const Mesh& mesh : document_.scene().meshes)
        state["meshes"].push_back({{"name", mesh.name}, {"transform", transformJson(mesh.transform)}});
    for (const auto& [name, box] : buttons_.items()) {
        nlohmann::json scaled = nlohmann::json::array();
        for (const auto& value : box) scaled.push_back(value.get<double>() * pixelsPerUnit);
        state["buttons"][name] = scaled;
    }
    return state;
}

}  // namespace dovetail
