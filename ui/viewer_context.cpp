#include "ui/viewer_context.h"

#include <stdexcept>

#include <imgui.h>

namespace dovetail {

bool ViewerContext::execute(std::unique_ptr<Command> command) {
    try {
        return document.execute(std::move(command));
    } catch (const std::invalid_argument& error) {
        messages.error(error.what());
        return false;
    }
}

void followItemGesture(Document& document) {
    if (ImGui::IsItemActivated() && !document.gestureOpen()) document.beginGesture();
    if (ImGui::IsItemDeactivated() && document.gestureOpen()) document.endGesture();
}

}  // namespace dovetail
