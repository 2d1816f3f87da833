#pragma once
// The one place where a SlabRenderer learns what edits changed, for every
// front end (the viewer, dovetail replay): the first call uploads the scene,
// each later one hands the change report to SlabRenderer::update, which
// redoes only what the report asks for.
#include "edit/change_report.h"
#include "render/slab_renderer.h"
#include "scene/scene.h"

namespace dovetail {

class RendererUpdate {
public:
    // Brings `renderer` up to date with `scene` after `changes` (the edits
    // since the last call). The caller clears its report after.
    void apply(SlabRenderer& renderer, const Scene& scene, const ChangeReport& changes);
    // A new scene: the next apply uploads it whole.
    void restart() { uploaded_ = false; }

private:
    bool uploaded_ = false;
};

}  // namespace dovetail
