#include "app/stats_output.h"

#include <nlohmann/json.hpp>

#include "io/whole_file.h"

namespace dovetail {

std::string statsJson(const FrameStats& stats) {
    nlohmann::json j;
    j["frame_ms"] = stats.frameMs();
    j["bucketing_ms"] = stats.bucketingMs;
    j["upload_ms"] = stats.uploadMs;
    j["drawing_ms"] = stats.drawingMs;
    j["slices"] = stats.slices;
    j["translucent_triangles"] = stats.translucentTriangles;
    j["opaque_triangles"] = stats.opaqueTriangles;
    j["triangles_drawn"] = stats.trianglesDrawn;
    j["drawn_ratio"] = stats.drawnRatio();
    j["triangles_after_split"] = stats.trianglesAfterSplit;
    j["bsp_build_ms"] = stats.bspBuildMs;
    j["bsp_trees_built"] = stats.bspTreesBuilt;
    j["bsp_groups"] = stats.bspGroups;
    j["bsp_traversal_ms"] = stats.bspTraversalMs;
    j["slabs_sorted"] = stats.slabsSorted;
    j["fragment_overflow"] = stats.fragmentOverflow;
    // The per-pixel lists: the budget asked and used, the resolve's layers,
    // and what was done when they overflowed.
    j["fragment_budget"] = stats.fragmentBudgetAsked;
    j["fragment_budget_used"] = stats.fragmentBudgetUsed;
    j["fragment_layers"] = stats.fragmentLayersUsed;
    j["fragment_lists_redrawn"] = stats.fragmentListsRedrawn;
    j["fragment_fallback"] = stats.fragmentFallbackToBsp ? "bsp" : "none";
    j["largest_unsorted_bound"] = stats.largestUnsortedBound;
    // Early termination, and what the frame shaded and skipped (counted by a second drawing).
    j["early_termination_passes"] = stats.terminationPasses;
    j["proxy_boxes"] = stats.proxyBoxes;
    j["slice_triangles"] = stats.sliceTriangles;
    if (stats.fragmentsCounted) {
        j["slice_fragments_shaded"] = stats.sliceFragmentsShaded;
        j["slice_fragments_skipped"] = stats.sliceFragmentsSkipped;
        j["polygon_fragments_shaded"] = stats.polygonFragmentsShaded;
        j["polygon_fragments_skipped"] = stats.polygonFragmentsSkipped;
        j["fragments_skipped_share"] = stats.skippedShare();
        // Empty-space skipping: the slices' fragments in the bound, and those it spared.
        j["slice_fragments_in_bound"] = stats.sliceFragmentsInBound;
        j["slice_fragments_empty_skipped"] = stats.sliceFragmentsOutsideProxy;
        j["empty_space_skipped_share"] = stats.emptySpaceSkippedShare();
    }
    j["gl_renderer"] = stats.renderer;
    return j.dump(2) + "\n";
}

void writeTextFile(const std::string& path, const std::string& text) { writeWholeFile(path, text); }

}  // namespace dovetail
