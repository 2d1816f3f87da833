#include "app/renderer_update.h"

#include "scene/scene_objects.h"

namespace dovetail {
namespace {

std::vector<size_t> pointCounts(const Scene& scene) {
    std::vector<size_t> counts;
    for (const Volume& volume : scene.volumes) counts.push_back(volume.transfer.points.size());
    return counts;
}

}  // namespace

bool RendererUpdate::apply(SlabRenderer& renderer, Document& document) {
    const Scene& scene = document.scene();
    bool upload = !uploaded_, transfer = false;
    for (const auto& [id, change] : document.changes().objects()) {
        // Visibility: the renderer draws what it was given, so a shown or
        // hidden object is uploaded again, whatever it reads per frame.
        if (contains(change, Change::Geometry) || contains(change, Change::Visibility)) upload = true;
        // A volume's opacity scale is a transfer-function uniform's business.
        bool volume = findVolume(scene, id) != nullptr;
        if (contains(change, Change::TransferFunction) || (volume && contains(change, Change::Appearance)))
            transfer = true;
    }
    if (transfer && pointCounts(scene) != pointCounts_) upload = true;
    if (upload) {
        renderer.setScene(scene);
        pointCounts_ = pointCounts(scene);
        uploaded_ = true;
    } else if (transfer) {
        renderer.updateTransferFunctions(scene);
    }
    document.clearChanges();
    return upload;
}

}  // namespace dovetail
