#include "render/renderer_update.h"

namespace dovetail {

void RendererUpdate::apply(SlabRenderer& renderer, const Scene& scene, const ChangeReport& changes) {
    if (uploaded_) {
        renderer.update(scene, changes);
        return;
    }
    renderer.setScene(scene);
    uploaded_ = true;
}

}  // namespace dovetail
