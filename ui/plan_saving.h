#pragma once
// Saving the document as a plan and what the window title says about it,
// without ImGui (tests/ui/viewer_logic_test.cpp).
#include <string>

#include "edit/document.h"

namespace dovetail {

// "Dovetail - plan.json*": the file, and a '*' while there are unsaved edits.
std::string windowTitle(const std::string& path, bool modified);

// Writes the plan (io/plan_file.h) and marks the document saved. Returns the
// error (naming the file and the field), empty on success; on failure the
// file is left as it was and the document stays modified.
std::string saveDocument(Document& document, const std::string& path);

}  // namespace dovetail
