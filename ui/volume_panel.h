#pragma once
// The panel's volume section: per volume, visibility, the opacity scale, shading, the
// transfer-function presets and editor. Every edit is a document command.
#include "ui/input_queue.h"
#include "ui/transfer_function_editor.h"
#include "ui/viewer_context.h"

namespace dovetail {

class VolumePanel {
public:
    void draw(ViewerContext& context, const FrameInput& input);
    bool dragging() const { return editor_.dragging(); }
    const TransferFunctionEditor& editor() const { return editor_; }

private:
    void presets(ViewerContext& context, const Volume& volume);
    // The shading switch and, when on, its terms' sliders.
    void shading(ViewerContext& context, const Volume& volume);
    TransferFunctionEditor editor_;
};

}  // namespace dovetail
