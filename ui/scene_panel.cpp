#include "ui/scene_panel.h"

#include <imgui.h>

#include "edit/scene_commands.h"

namespace dovetail {

void ScenePanel::draw(ViewerContext& context, const FrameStats& stats, const FrameFigures& last,
                      const FrameFigures& lastDrag, const InteractiveQuality& interactive, int imageWidth,
                      int imageHeight) {
    if (!ImGui::CollapsingHeader("Render", ImGuiTreeNodeFlags_DefaultOpen)) return;
    // Each line short enough for the panel's width (about 44 characters).
    ImGui::Text("%.1f ms per frame (%d x %d)", stats.frameMs(), imageWidth, imageHeight);
    const Quality& quality = last.quality;
    if (quality.full)
        ImGui::Text("full quality: %d slices, msaa %d", quality.slices, quality.msaa);
    else
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "drag: %d slices, %.0f%% size, target %.0f ms",
                           quality.slices, 100.0 * quality.resolutionScale, interactive.targetMs());
    // The error model was fitted at full resolution: a lower one errs more.
    if (last.estimatedRmse)
        ImGui::Text("estimated RMSE %.4f%s", *last.estimatedRmse, quality.resolutionScale < 1.0 ? " + resolution" : "");
    // Once there was a drag, always shown: the panel's lines stay where they are.
    if (lastDrag.frameMs > 0.0)
        ImGui::TextDisabled("last drag: %.0f ms, %d slices, %.0f%% size", lastDrag.frameMs, lastDrag.quality.slices,
                            100.0 * lastDrag.quality.resolutionScale);
    if (const TimeModel& time = interactive.model(); time.b > 0.0)
        ImGui::TextDisabled("drag ms ~ %.1f + %.3g x slices x Mpixels", time.a, time.b * 1e6);

    RenderSettings settings = context.document.scene().render;
    if (ImGui::SliderInt("slices", &settings.slices, 8, 1024))
        context.execute(std::make_unique<SetRenderSettings>(settings));
    followItemGesture(context.document);
    settings = context.document.scene().render;
    const char* sampleNames[] = {"1", "2", "4", "8"};
    int sampleIndex = settings.msaa >= 8 ? 3 : settings.msaa >= 4 ? 2 : settings.msaa >= 2 ? 1 : 0;
    if (ImGui::Combo("msaa", &sampleIndex, sampleNames, 4)) {
        settings.msaa = 1 << sampleIndex;
        // The per-pixel lists are per pixel: they need multisampling off.
        if (settings.intraSlabOrder == IntraSlabOrder::PerPixel) settings.msaa = 1;
        context.execute(std::make_unique<SetRenderSettings>(settings));
    }
    settings = context.document.scene().render;
    const char* orderNames[] = {"none", "bsp", "adaptive", "per-pixel"};
    int order = static_cast<int>(settings.intraSlabOrder);
    if (ImGui::Combo("order", &order, orderNames, 4)) {
        settings.intraSlabOrder = static_cast<IntraSlabOrder>(order);
        if (settings.intraSlabOrder == IntraSlabOrder::PerPixel) settings.msaa = 1;
        context.execute(std::make_unique<SetRenderSettings>(settings));
    }
    settings = context.document.scene().render;
    if (ImGui::Checkbox("slab attenuation correction", &settings.attenuationCorrection))
        context.execute(std::make_unique<SetRenderSettings>(settings));
    settings = context.document.scene().render;

    if (stats.bspTreesBuilt) {
        lastBuildMs_ = stats.bspBuildMs;
        lastTreesBuilt_ = stats.bspTreesBuilt;
    }
    if (settings.intraSlabOrder == IntraSlabOrder::Bsp || settings.intraSlabOrder == IntraSlabOrder::Adaptive) {
        ImGui::Text("bsp: %d groups, %zu pieces", stats.bspGroups, stats.trianglesAfterSplit);
        ImGui::Text("last build: %d trees, %.1f ms", lastTreesBuilt_, lastBuildMs_);
    }
    if (settings.intraSlabOrder == IntraSlabOrder::Adaptive)
        ImGui::Text("adaptive: %d slabs sorted, bound left %.4f", stats.slabsSorted, stats.largestUnsortedBound);
    if (settings.intraSlabOrder == IntraSlabOrder::PerPixel && stats.fragmentOverflow)
        ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.3f, 1.0f), "per-pixel: %llu fragments over budget",
                           static_cast<unsigned long long>(stats.fragmentOverflow));
}

}  // namespace dovetail
