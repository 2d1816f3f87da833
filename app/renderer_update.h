#pragma once
// The one place where a SlabRenderer learns what the Document's edits changed.
// The renderer reads the camera, render settings, poses and colours anew each
// frame; what it uploads (volumes, meshes, transfer functions) it must be
// told. When the renderer updates incrementally, this is where it swaps in.
#include <vector>

#include "edit/document.h"
#include "render/slab_renderer.h"

namespace dovetail {

class RendererUpdate {
public:
    // Brings `renderer` up to date with `document`'s scene, the first call
    // uploading the scene, and clears the document's change report.
    // Returns whether the whole scene was uploaded again.
    bool apply(SlabRenderer& renderer, Document& document);

private:
    bool uploaded_ = false;
    // The transfer functions' point counts at the last upload: the shaders
    // are built for them (a change of count needs setScene).
    std::vector<size_t> pointCounts_;
};

}  // namespace dovetail
