#pragma once
// The transfer-function editor of one volume: the opacity curve (square-root
// scale, ui/transfer_editing.h) over the volume's histogram, its colours in a
// strip below; points dragged (one undo step per drag), added by a
// double-click, deleted by a right-click or a button; the selected point's
// scalar, opacity and colour typed. Every edit is a SetVolumeTransferFunction.
#include <map>

#include "ui/input_queue.h"
#include "ui/transfer_editing.h"
#include "ui/viewer_context.h"
#include "ui/volume_histogram.h"

namespace dovetail {

class TransferFunctionEditor {
public:
    // Presses, releases and double-clicks come from `input` (every event, in
    // order: ImGui 1.86 would miss a click that starts and ends between frames).
    void draw(ViewerContext& context, const Volume& volume, const FrameInput& input);
    // A point is held: the viewer renders at interactive quality.
    bool dragging() const { return dragging_ >= 0; }
    // The canvases drawn this frame, by volume (ImGui units), for the window tests.
    const std::map<ObjectId, TransferCanvas>& canvases() const { return canvases_; }
    void clearCanvases() { canvases_.clear(); }

private:
    const VolumeHistogram& histogram(const Volume& volume);
    void canvas(ViewerContext& context, const Volume& volume, const FrameInput& input);
    void selectedPoint(ViewerContext& context, const Volume& volume);

    std::map<ObjectId, VolumeHistogram> histograms_;  // computed once per volume
    std::map<ObjectId, int> selected_;
    std::map<ObjectId, TransferCanvas> canvases_;
    ObjectId dragVolume_ = kNoObjectId;
    int dragging_ = -1;
    double gap_ = 0.0;
    double lastPressSeconds_ = -1.0;  // the last left press on a canvas, for double-clicks
    glm::dvec2 lastPressAt_{0.0};  // the canvas's smallest scalar step between points
};

}  // namespace dovetail
