#pragma once
// Saving the plan: a scene written back as a scene file (docs/scene-format.md,
// "Plans") with every pose, colour, transfer function, visibility, id, the
// camera and the render settings, and each volume's and mesh's source as the
// scene file referenced it. Reading the plan back gives an equal Scene.
#include <string>

#include "scene/scene.h"

namespace dovetail {

// Writes `scene` to `path`, whole or not at all (whole_file.h). Relative file
// names are rewritten to resolve from the plan's folder. Throws InputError
// naming the plan and the field: a volume built in memory (it has no file or
// procedural description to reference), or a failed write.
void savePlanFile(const Scene& scene, const std::string& path);

// The text savePlanFile writes for a plan in `planDirectory`; `label` names
// the plan in errors.
std::string planText(const Scene& scene, const std::string& planDirectory, const std::string& label);

// How a plan in `planDirectory` (empty: the working folder) names `file`: as
// written when the plan stays in the folder the name was relative to, or when
// the name is absolute; otherwise relative to the plan's folder. Folders are
// compared and walked as the system resolves them (symbolic links followed),
// but the last name is kept, so a link to the data stays the link.
std::string sourceFileNameFrom(const SourceFile& file, const std::string& planDirectory);

}  // namespace dovetail
