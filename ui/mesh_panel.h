#pragma once
// The panel's mesh section: which mesh the handles hold; its visibility,
// colour, opacity and lighting; the handles' frame, pivot and snapping; and
// the absolute pose (position in mm, rotation in degrees) in the chosen frame,
// shown and typed in double precision. Every edit is a document command.
#include "ui/viewer_context.h"

namespace dovetail {

void drawMeshPanel(ViewerContext& context);

}  // namespace dovetail
