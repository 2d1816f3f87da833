#include "ui/transfer_function_editor.h"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "edit/scene_commands.h"
#include "ui/transfer_editing.h"

namespace dovetail {
namespace {

constexpr float kCanvasHeight = 140.0f;
constexpr float kStripHeight = 10.0f;
constexpr double kPointRadius = 5.0;
constexpr double kGrabRadius = 8.0;
constexpr double kDoubleClickSeconds = 0.4;
constexpr double kDoubleClickPixels = 6.0;

ImU32 colorOf(const glm::dvec4& rgba, float alpha = 1.0f) {
    return ImGui::GetColorU32(ImVec4(float(rgba.r), float(rgba.g), float(rgba.b), alpha));
}

ImVec2 toImVec(const glm::dvec2& p) { return ImVec2(float(p.x), float(p.y)); }

}  // namespace

const VolumeHistogram& TransferFunctionEditor::histogram(const Volume& volume) {
    auto found = histograms_.find(volume.id);
    if (found == histograms_.end()) found = histograms_.emplace(volume.id, computeHistogram(volume)).first;
    return found->second;
}

void TransferFunctionEditor::draw(ViewerContext& context, const Volume& volume, const FrameInput& input) {
    canvas(context, volume, input);
    // The canvas may have changed the function: read the volume anew.
    const Volume* current = findVolume(context.document.scene(), volume.id);
    if (current) selectedPoint(context, *current);
}

void TransferFunctionEditor::canvas(ViewerContext& context, const Volume& volume, const FrameInput& input) {
    const VolumeHistogram& counts = histogram(volume);
    const TransferFunction& function = volume.transfer;
    ImVec2 size(std::max(ImGui::GetContentRegionAvail().x, 100.0f), kCanvasHeight);
    ImGui::InvisibleButton("transfer canvas", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered();
    ImVec2 low = ImGui::GetItemRectMin(), high = ImGui::GetItemRectMax();
    TransferCanvas canvas = canvasFor(function, counts.low, counts.high);
    canvas.origin = {low.x, low.y};
    canvas.size = {size.x, size.y};
    gap_ = canvas.minimumGap();
    canvases_[volume.id] = canvas;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    draw->AddRectFilled(low, high, IM_COL32(20, 20, 24, 255));

    // The histogram, on a log scale (air and background outnumber bone a hundredfold).
    if (!counts.counts.empty()) {
        double top = std::log1p(double(counts.largest()));
        double binWidth = (counts.high - counts.low) / double(counts.counts.size());
        for (size_t bin = 0; bin < counts.counts.size(); ++bin) {
            if (!counts.counts[bin]) continue;
            double share = std::log1p(double(counts.counts[bin])) / top;
            glm::dvec2 left = canvas.toPixel(counts.binLow(bin), 0.0);
            glm::dvec2 right = canvas.toPixel(counts.binLow(bin) + std::max(binWidth, 0.0), 0.0);
            float x1 = std::max(float(right.x), float(left.x) + 1.0f);
            draw->AddRectFilled(ImVec2(float(left.x), high.y - float(share * size.y)), ImVec2(x1, high.y),
                                IM_COL32(70, 70, 80, 255));
        }
    }
    // The curve: the opacity, each piece in the colour the function gives there.
    const int samples = static_cast<int>(size.x / 2);
    for (int i = 0; i < samples; ++i) {
        double s0 = canvas.scalarLow + (canvas.scalarHigh - canvas.scalarLow) * i / samples;
        double s1 = canvas.scalarLow + (canvas.scalarHigh - canvas.scalarLow) * (i + 1) / samples;
        glm::dvec4 a = function.evaluate(s0), b = function.evaluate(s1);
        draw->AddLine(toImVec(canvas.toPixel(s0, a.a)), toImVec(canvas.toPixel(s1, b.a)), colorOf(0.5 * (a + b)), 2.0f);
        ImVec2 stripLow(float(canvas.toPixel(s0, 0).x), high.y + 2.0f);
        ImVec2 stripHigh(float(canvas.toPixel(s1, 0).x) + 1.0f, high.y + 2.0f + kStripHeight);
        draw->AddRectFilled(stripLow, stripHigh, colorOf(a));
    }
    ImGui::Dummy(ImVec2(size.x, kStripHeight + 4.0f));
    int& selected = selected_[volume.id];
    if (selected >= static_cast<int>(function.points.size())) selected = static_cast<int>(function.points.size()) - 1;
    for (size_t i = 0; i < function.points.size(); ++i) {
        const TransferPoint& point = function.points[i];
        ImVec2 centre = toImVec(canvas.toPixel(point.scalar, point.rgba.a));
        draw->AddCircleFilled(centre, float(kPointRadius), colorOf(point.rgba));
        bool chosen = static_cast<int>(i) == selected;
        draw->AddCircle(centre, float(kPointRadius) + 1.0f, chosen ? IM_COL32(255, 220, 60, 255) : IM_COL32(230, 230, 230, 255),
                        0, chosen ? 2.0f : 1.0f);
    }

    Document& document = context.document;
    auto current = [&]() -> const TransferFunction& { return findVolume(document.scene(), volume.id)->transfer; };
    auto inside = [&](const glm::dvec2& p) { return p.x >= low.x && p.y >= low.y && p.x < high.x && p.y < high.y; };
    auto moveTo = [&](const glm::dvec2& p) {
        glm::dvec2 value = canvas.fromPixel(p);
        context.execute(std::make_unique<SetVolumeTransferFunction>(
            volume.id, withPointMoved(current(), size_t(dragging_), value.x, value.y, canvas.minimumGap())));
    };
    const bool popupOpen = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId);
    for (const MouseButtonEvent& event : input.buttons) {
        if (dragging_ >= 0 && dragVolume_ == volume.id) {
            if (!event.pressed && event.button == GLFW_MOUSE_BUTTON_LEFT) {
                moveTo(event.position);
                dragging_ = -1;
                if (document.gestureOpen()) document.endGesture();
            }
            continue;
        }
        if (!event.pressed || popupOpen || !inside(event.position)) continue;
        std::optional<size_t> near = pointNear(current(), canvas, event.position, kGrabRadius);
        if (event.button == GLFW_MOUSE_BUTTON_LEFT) {
            const bool second = event.seconds - lastPressSeconds_ < kDoubleClickSeconds &&
                                glm::length(event.position - lastPressAt_) < kDoubleClickPixels;
            lastPressSeconds_ = second ? -1.0 : event.seconds;
            lastPressAt_ = event.position;
            if (near) {
                selected = static_cast<int>(*near);
                dragging_ = selected;
                dragVolume_ = volume.id;
                if (!document.gestureOpen()) document.beginGesture();
            } else if (second) {
                double scalar = canvas.fromPixel(event.position).x;
                if (auto added = withPointAdded(current(), scalar)) {
                    context.execute(std::make_unique<SetVolumeTransferFunction>(volume.id, *added));
                    for (size_t i = 0; i < added->points.size(); ++i)
                        if (added->points[i].scalar == scalar) selected = static_cast<int>(i);
                }
            }
        } else if (event.button == GLFW_MOUSE_BUTTON_RIGHT && near) {
            if (auto removed = withPointRemoved(current(), *near))
                context.execute(std::make_unique<SetVolumeTransferFunction>(volume.id, *removed));
        }
    }
    // A point still held follows the cursor.
    glm::dvec2 cursor(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y);
    if (dragging_ >= 0 && dragVolume_ == volume.id) {
        moveTo(cursor);
        return;
    }
    if (!hovered) return;
    const TransferFunction& now = current();
    if (std::optional<size_t> near = pointNear(now, canvas, cursor, kGrabRadius)) {
        const TransferPoint& point = now.points[*near];
        ImGui::SetTooltip("%.6g: opacity %.4g per %.3g mm\n(drag; right-click deletes)", point.scalar, point.rgba.a,
                          now.unitDistance);
    } else {
        ImGui::SetTooltip("%.6g (double-click adds a point)", canvas.fromPixel(cursor).x);
    }
}

void TransferFunctionEditor::selectedPoint(ViewerContext& context, const Volume& volume) {
    const TransferFunction& function = volume.transfer;
    int& selected = selected_[volume.id];
    if (selected < 0 || selected >= static_cast<int>(function.points.size())) {
        ImGui::TextDisabled("%zu points: click one to edit it", function.points.size());
        return;
    }
    const TransferPoint& point = function.points[size_t(selected)];
    ImGui::Text("point %d of %zu", selected + 1, function.points.size());
    const ImGuiInputTextFlags flags = ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsScientific;
    double scalar = point.scalar, opacity = point.rgba.a;
    if (ImGui::InputDouble("scalar", &scalar, 0.0, 0.0, "%.6g", flags))
        context.execute(std::make_unique<SetVolumeTransferFunction>(
            volume.id, withPointMoved(function, size_t(selected), scalar, opacity, gap_)));
    if (ImGui::InputDouble("opacity", &opacity, 0.0, 0.0, "%.6g", flags))
        context.execute(std::make_unique<SetVolumeTransferFunction>(
            volume.id, withPointMoved(function, size_t(selected), point.scalar, opacity, gap_)));
    const TransferPoint& now = findVolume(context.document.scene(), volume.id)->transfer.points[size_t(selected)];
    float rgb[3] = {float(now.rgba.r), float(now.rgba.g), float(now.rgba.b)};
    if (ImGui::ColorEdit3("point colour", rgb))
        context.execute(std::make_unique<SetVolumeTransferFunction>(
            volume.id, withPointColor(findVolume(context.document.scene(), volume.id)->transfer, size_t(selected),
                                      glm::dvec3(rgb[0], rgb[1], rgb[2]))));
    followItemGesture(context.document);
    if (ImGui::Button("delete point")) {
        if (auto removed = withPointRemoved(findVolume(context.document.scene(), volume.id)->transfer, size_t(selected)))
            context.execute(std::make_unique<SetVolumeTransferFunction>(volume.id, *removed));
    }
}

}  // namespace dovetail
