#include "ui/name_field.h"

#include <imgui.h>

namespace dovetail {

bool nameField(std::string& name) {
    char text[128] = {};
    name.copy(text, sizeof text - 1);
    ImGui::SetNextItemWidth(100.0f);
    if (!ImGui::InputText("##name", text, sizeof text, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
    if (name == text) return false;
    name = text;
    return true;
}

}  // namespace dovetail
