#include "ui/file_actions.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/plan_saving.h"

namespace dovetail {
namespace {

constexpr const char* kUnsavedTitle = "Unsaved changes";
constexpr const char* kSaveAsTitle = "Save plan as";
constexpr const char* kOpenTitle = "Open scene or plan";
constexpr const char* kErrorTitle = "Error";

}  // namespace

bool FileActions::save(Document& document, ViewerMessages& messages) {
    std::string error = saveDocument(document, path_);
    if (error.empty()) return true;
    messages.error("Could not save: " + error);
    return false;
}

void FileActions::requestQuit(GLFWwindow* window, Document* document) {
    if (document && document->isModified()) {
        askClose_ = true;
        glfwSetWindowShouldClose(window, GLFW_FALSE);
    } else {
        quit_ = true;
    }
}

void FileActions::menus(Document* document, ViewerMessages& messages) {
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open...")) {
            typedPath_ = path_;
            askOpen_ = true;
        }
        if (ImGui::MenuItem("Save", "Ctrl+S", false, document != nullptr)) save(*document, messages);
        if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S", false, document != nullptr)) {
            typedPath_ = path_;
            askSaveAs_ = true;
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(glfwGetCurrentContext(), document);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        std::string undo = document && document->canUndo() ? "Undo " + document->undoName() : "Undo";
        std::string redo = document && document->canRedo() ? "Redo " + document->redoName() : "Redo";
        if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, document && document->canUndo())) document->undo();
        if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, document && document->canRedo())) document->redo();
        ImGui::EndMenu();
    }
}

void FileActions::keys(Document* document, ViewerMessages& messages, const FrameInput& input) {
    if (ImGui::GetIO().WantTextInput || ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) return;
    const int ctrl = GLFW_MOD_CONTROL, ctrlShift = GLFW_MOD_CONTROL | GLFW_MOD_SHIFT;
    if (input.pressed(GLFW_KEY_Q, ctrl)) requestQuit(glfwGetCurrentContext(), document);
    if (!document) return;
    // A drag in progress owns the history until it ends.
    if (document->gestureOpen()) return;
    if (input.pressed(GLFW_KEY_S, ctrl)) save(*document, messages);
    if (input.pressed(GLFW_KEY_S, ctrlShift)) {
        typedPath_ = path_;
        askSaveAs_ = true;
    }
    for (int i = input.presses(GLFW_KEY_Z, ctrl); i > 0; --i) document->undo();
    for (int i = input.presses(GLFW_KEY_Z, ctrlShift) + input.presses(GLFW_KEY_Y, ctrl); i > 0; --i) document->redo();
}

void FileActions::closeRequested(GLFWwindow* window, Document* document) { requestQuit(window, document); }

std::string FileActions::takeOpenRequest() { return std::exchange(openRequest_, std::string()); }

void FileActions::modals(Document* document, ViewerMessages& messages, const FrameInput& input) {
    if (askClose_) ImGui::OpenPopup(kUnsavedTitle);
    if (askSaveAs_) ImGui::OpenPopup(kSaveAsTitle);
    if (askOpen_) ImGui::OpenPopup(kOpenTitle);
    askClose_ = askSaveAs_ = askOpen_ = false;
    const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);

    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    asking_ = false;
    if (ImGui::BeginPopupModal(kUnsavedTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        asking_ = true;
        ImGui::Text("%s has unsaved changes.", path_.c_str());
        ImGui::Text("Save them before closing?");
        if (ImGui::Button("Save", ImVec2(90, 0)) || input.pressed(GLFW_KEY_ENTER)) {
            ImGui::CloseCurrentPopup();
            if (document && save(*document, messages)) quit_ = true;
        }
        ImGui::SameLine();
        if (ImGui::Button("Discard", ImVec2(90, 0))) {
            ImGui::CloseCurrentPopup();
            quit_ = true;
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(90, 0)) || input.pressed(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    for (const char* title : {kSaveAsTitle, kOpenTitle}) {
        ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
        if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) continue;
        const bool saving = title == kSaveAsTitle;
        ImGui::Text(saving ? "Write the plan to (a .json path):" : "Open a scene or plan (.json):");
        if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
        ImGui::SetNextItemWidth(420);
        // Enter from the queue too: ImGui 1.86 misses a key pressed and released within one frame.
        bool entered = ImGui::InputText("##path", &typedPath_, ImGuiInputTextFlags_EnterReturnsTrue) ||
                       input.pressed(GLFW_KEY_ENTER) || input.pressed(GLFW_KEY_KP_ENTER);
        if (ImGui::Button(saving ? "Save" : "Open", ImVec2(90, 0)) || entered) {
            ImGui::CloseCurrentPopup();
            if (saving && document) {
                std::string previous = path_;
                path_ = typedPath_;
                if (!save(*document, messages)) path_ = previous;
            } else if (!saving) {
                openRequest_ = typedPath_;
            }
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(90, 0)) || input.pressed(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    if (!messages.errors.empty() && !ImGui::IsPopupOpen(kErrorTitle)) ImGui::OpenPopup(kErrorTitle);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal(kErrorTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        if (!messages.errors.empty()) {
            ImGui::PushTextWrapPos(520);
            ImGui::TextUnformatted(messages.errors.front().c_str());
            ImGui::PopTextWrapPos();
        }
        if (ImGui::Button("OK", ImVec2(90, 0)) || input.pressed(GLFW_KEY_ENTER)) {
            if (!messages.errors.empty()) messages.errors.erase(messages.errors.begin());
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

}  // namespace dovetail
