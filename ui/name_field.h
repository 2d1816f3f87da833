#pragma once
// A plan item's name in a small text field of a panel (ImGui).
#include <string>

namespace dovetail {

// Applies on Enter: true when a new name was typed (`name` then holds it).
bool nameField(std::string& name);

}  // namespace dovetail
