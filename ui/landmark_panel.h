#pragma once
// The landmark panel of the selected mesh (ImGui): its pairs, each point
// editable as numbers or picked again in the view (one side, one click),
// each pair's residual, deletion; the fit's FRE and the
// expected TRE at the mesh's centre, rigid or similarity; Register, one
// undoable command; the fit's refusal in words. The logic is
// ui/landmark_registration.h's.
#include <nlohmann/json.hpp>
#include <imgui.h>

#include "planning/registration.h"
#include "ui/pick_mode.h"
#include "ui/viewer_context.h"

namespace dovetail {

class LandmarkPanel {
public:
    void draw(ViewerContext& context, PickMode& pick);
    // For the window tests: the kind, the fit's figures or refusal, and the
    // buttons' boxes in window pixels [x0, y0, x1, y1].
    nlohmann::json state(const ViewerContext& context, double pixelsPerUnit) const;

private:
    RegistrationKind kind_ = RegistrationKind::Rigid;
    ImVec4 pickButton_{0, 0, 0, 0}, registerButton_{0, 0, 0, 0};
    nlohmann::json rowButtons_ = nlohmann::json::object();  // pair name -> {"patient": box, "mesh": box}
    bool shown_ = false;
};

}  // namespace dovetail
