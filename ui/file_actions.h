#pragma once
// The File and Edit menus and their keys: Open, Save (Ctrl+S), Save as (a
// path typed in the panel), Quit (Ctrl+Q and the window's close button),
// Undo (Ctrl+Z) and Redo (Ctrl+Shift+Z, Ctrl+Y). Closing with unsaved edits
// asks first (Save / Discard / Cancel). Errors (a failed save) open a modal.
#include <string>

#include "edit/document.h"
#include "ui/input_queue.h"
#include "ui/viewer_context.h"

struct GLFWwindow;

namespace dovetail {

class FileActions {
public:
    explicit FileActions(std::string planPath) : path_(std::move(planPath)) {}

    const std::string& path() const { return path_; }
    void setPath(std::string path) { path_ = std::move(path); }

    // Inside the panel's menu bar. `document` is null while nothing is loaded.
    void menus(Document* document, ViewerMessages& messages);
    // The keys, when no text field has the keyboard.
    void keys(Document* document, ViewerMessages& messages, const FrameInput& input);
    // The window's close button (or Ctrl+Q): closes at once without unsaved
    // edits, otherwise asks (and keeps the window open meanwhile).
    void closeRequested(GLFWwindow* window, Document* document);
    // The modals: unsaved changes, save as, open, errors.
    void modals(Document* document, ViewerMessages& messages, const FrameInput& input);

    // A path the user asked to open (File: Open), taken once.
    std::string takeOpenRequest();
    bool quitting() const { return quit_; }
    // The unsaved-changes question is on screen.
    bool asking() const { return asking_; }

private:
    bool save(Document& document, ViewerMessages& messages);
    void requestQuit(GLFWwindow* window, Document* document);

    std::string path_;
    std::string typedPath_;
    std::string openRequest_;
    bool askSaveAs_ = false, askOpen_ = false, askClose_ = false;
    bool quitAfterSave_ = false;
    bool quit_ = false;
    bool asking_ = false;
};

}  // namespace dovetail
