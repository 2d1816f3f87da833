#pragma once
// What the viewer's panels share: the document they edit through commands,
// the selection and handle settings, and where errors and warnings go.
#include <memory>
#include <string>
#include <vector>

#include "edit/document.h"
#include "ui/handle_settings.h"

namespace dovetail {

// Messages for the user: errors open a modal (the program goes on), warnings
// (the readers' and the viewer's own) are listed in the panel.
struct ViewerMessages {
    std::vector<std::string> errors;    // shown one at a time, oldest first
    std::vector<std::string> warnings;
    void error(std::string message) { errors.push_back(std::move(message)); }
};

struct ViewerContext {
    ViewerContext(Document& document, ViewerMessages& messages) : document(document), messages(messages) {}
    Document& document;
    ViewerMessages& messages;
    ObjectId selectedMesh = kNoObjectId;
    HandleSettings handles;
    bool showHandles = true;
    bool showMarker = true;

    // Executes through the document; a command the document refuses (its
    // check names why) becomes an error message instead of ending the program.
    bool execute(std::unique_ptr<Command> command);
};

// Opens a gesture when the last ImGui item was grabbed (a slider, a colour
// drag) and closes it on release, so holding it is one undo step.
void followItemGesture(Document& document);

}  // namespace dovetail
