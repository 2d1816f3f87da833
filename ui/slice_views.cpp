#include "ui/slice_views.h"

#include <algorithm>
#include <cmath>

#include "planning/path_view.h"
#include "render/image_texture.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

constexpr float kGap = 2.0f;  // ImGui units between the views
const ImU32 kCursorColour = IM_COL32(255, 220, 60, 220);
const ImU32 kLabelColour = IM_COL32(230, 230, 230, 255);
const ImU32 kTipColour = IM_COL32(80, 255, 120, 255);
const glm::vec3 kStructureTint(1.0f, 0.15f, 0.1f);
constexpr double kPathField = 60.0;  // mm across the view along the path: the blade's surroundings

// The volume the slices show: the first visible one, else the first.
const Volume* shownVolume(const Scene& scene) {
    for (const Volume& volume : scene.volumes)
        if (volume.visible) return &volume;
    return scene.volumes.empty() ? nullptr : &scene.volumes.front();
}

// The letters at the image's edges (left, right, top, bottom) under the
// radiological convention of planning/slice_image.h.
std::array<const char*, 4> edgeLetters(SliceOrientation orientation) {
    switch (orientation) {
        case SliceOrientation::Axial: return {"R", "L", "A", "P"};
        case SliceOrientation::Coronal: return {"R", "L", "S", "I"};
        case SliceOrientation::Sagittal: return {"A", "P", "S", "I"};
    }
    return {"", "", "", ""};
}

void appendMatrix(std::vector<double>& key, const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) key.push_back(m[c][r]);
}

}  // namespace

SliceViews::SliceViews() {
    views_[0].orientation = SliceOrientation::Axial;
    views_[1].orientation = SliceOrientation::Coronal;
    views_[2].orientation = SliceOrientation::Sagittal;
    views_[3].alongPath = true;
}

void SliceViews::setPath(const ScalpelPath* path) {
    if (path) path_ = *path;
    else path_.reset();
    shown_ = path ? 4 : 3;
}

SliceViews::~SliceViews() = default;

void SliceViews::reset() {
    haveCursor_ = false;
    for (View& view : views_) view.drawnFor.clear();
}

ImVec2 SliceViews::View::toScreen(const glm::dvec3& world, double pixelsPerUnit) const {
    glm::dvec2 pixel = frame.pixel(world);
    return ImVec2(origin.x + float(pixel.x / pixelsPerUnit), origin.y + float(pixel.y / pixelsPerUnit));
}

void SliceViews::layout(const Scene& scene, const ImVec2& origin, const ImVec2& size, double pixelsPerUnit) {
    pixelsPerUnit_ = pixelsPerUnit;
    const Volume* volume = shownVolume(scene);
    const glm::dvec3 centre = volume ? volumeCentre(*volume) : glm::dvec3(0.0);
    const glm::dmat4 patientToWorld = volume ? volume->transform : glm::dmat4(1.0);
    if (!haveCursor_) {
        cursor_ = centre;
        haveCursor_ = true;
    }
    const float side = std::max(1.0f, std::min(size.x, (size.y - float(shown_ - 1) * kGap) / float(shown_)));
    for (size_t i = 0; i < shown_; ++i) {
        View& view = views_[i];
        view.origin = ImVec2(origin.x, origin.y + float(i) * (side + kGap));
        view.size = ImVec2(side, side);
        const int pixels = std::max(1, int(std::lround(side * pixelsPerUnit)));
        if (view.alongPath) {
            view.frame = pathSliceFrame(*path_, patientToWorld, kPathField, pixels, pixels);
        } else {
            const SliceAxes axes = patientSliceAxes(view.orientation, patientToWorld);
            view.frame = sliceFrame(axes, cursor_, centre, volume ? volumeField(*volume, axes) : 200.0, pixels, pixels);
        }
        // Remade only when what they show changed: the cursor, the volume,
        // the meshes' poses and visibility, the view's size.
        std::vector<double> key = {cursor_.x, cursor_.y, cursor_.z, double(pixels)};
        if (volume) {
            key.insert(key.end(), {double(volume->id), volume->windowCenter, volume->windowWidth});
            appendMatrix(key, volume->transform);
        }
        for (const Mesh& mesh : scene.meshes) {
            key.insert(key.end(), {double(mesh.id), double(mesh.visible), double(mesh.positions.size())});
            appendMatrix(key, mesh.transform);
        }
        const Volume* structure = nullptr;
        if (view.alongPath) {
            key.insert(key.end(), {path_->entry.x, path_->entry.y, path_->entry.z, path_->target.x, path_->target.y,
                                   path_->target.z, path_->depth, double(path_->structure.object),
                                   path_->structure.threshold.value_or(-1.0)});
            if (path_->structure.isVolume()) structure = findVolume(scene, path_->structure.object);
            if (structure) appendMatrix(key, structure->transform);
        }
        if (key == view.drawnFor) continue;
        view.drawnFor = key;
        if (!view.texture) view.texture = std::make_unique<ImageTexture>();
        Image image = volume ? sliceImage(*volume, view.frame, defaultWindow(*volume))
                             : Image(view.frame.width, view.frame.height);
        if (structure) tintStructure(image, *structure, view.frame, *path_->structure.threshold, kStructureTint, 0.7f);
        view.texture->upload(image);
        view.outlines.clear();
        for (const Mesh& mesh : scene.meshes) {
            if (!mesh.visible) continue;
            std::vector<glm::dvec3> world(mesh.positions.size());
            for (size_t k = 0; k < world.size(); ++k)
                world[k] = glm::dvec3(mesh.transform * glm::dvec4(mesh.positions[k], 1.0));
            const ImU32 colour = ImGui::ColorConvertFloat4ToU32(ImVec4(mesh.color.r, mesh.color.g, mesh.color.b, 1.0f));
            for (CrossSectionLoop& loop : crossSection(world, view.frame.plane()))
                view.outlines.emplace_back(colour, std::move(loop));
        }
    }
}

bool SliceViews::press(const ImVec2& at) {
    for (size_t i = 0; i < shown_; ++i) {
        const View& view = views_[i];
        if (at.x < view.origin.x || at.y < view.origin.y || at.x >= view.origin.x + view.size.x ||
            at.y >= view.origin.y + view.size.y)
            continue;
        const glm::dvec2 pixel((at.x - view.origin.x) * pixelsPerUnit_, (at.y - view.origin.y) * pixelsPerUnit_);
        cursor_ = view.frame.world(pixel);  // on this view's plane: its own slice stays, the others move
        return true;
    }
    return false;
}

void SliceViews::draw(ImDrawList* draw) const {
    for (size_t i = 0; i < shown_; ++i) {
        const View& view = views_[i];
        const ImVec2 end(view.origin.x + view.size.x, view.origin.y + view.size.y);
        draw->PushClipRect(view.origin, end, true);
        draw->AddRectFilled(view.origin, end, IM_COL32(0, 0, 0, 255));
        if (view.texture && view.texture->id())
            draw->AddImage(reinterpret_cast<ImTextureID>(view.texture->id()), view.origin, end);
        std::vector<ImVec2> points;
        for (const auto& [colour, loop] : view.outlines) {
            points.clear();
            for (const glm::dvec3& p : loop.points) points.push_back(view.toScreen(p, pixelsPerUnit_));
            draw->AddPolyline(points.data(), int(points.size()), colour, loop.closed ? ImDrawFlags_Closed : 0, 1.5f);
        }
        const ImVec2 at = view.toScreen(cursor_, pixelsPerUnit_);
        draw->AddLine(ImVec2(view.origin.x, at.y), ImVec2(end.x, at.y), kCursorColour);
        draw->AddLine(ImVec2(at.x, view.origin.y), ImVec2(at.x, end.y), kCursorColour);
        if (view.alongPath) {
            // The tip at the view's centre; the plane is the tip's, so the blade shows as a point.
            const ImVec2 tip = view.toScreen(pathPoint(*path_, path_->depth), pixelsPerUnit_);
            draw->AddCircle(tip, 5.0f, kTipColour, 12, 1.5f);
            draw->AddText(ImVec2(view.origin.x + 3, end.y - 16), kLabelColour, "along the path");
            draw->PopClipRect();
            continue;
        }
        const std::array<const char*, 4> letters = edgeLetters(view.orientation);
        const float middleX = 0.5f * (view.origin.x + end.x), middleY = 0.5f * (view.origin.y + end.y);
        draw->AddText(ImVec2(view.origin.x + 3, middleY - 7), kLabelColour, letters[0]);
        draw->AddText(ImVec2(end.x - 10, middleY - 7), kLabelColour, letters[1]);
        draw->AddText(ImVec2(middleX - 3, view.origin.y + 2), kLabelColour, letters[2]);
        draw->AddText(ImVec2(middleX - 3, end.y - 16), kLabelColour, letters[3]);
        draw->AddText(ImVec2(view.origin.x + 3, end.y - 16), kLabelColour, sliceOrientationName(view.orientation));
        draw->PopClipRect();
    }
}

ImVec4 SliceViews::drawCursor(ImDrawList* draw, const ScreenView& view, const ImageArea& area) const {
    PixelPoint projected = view.project(cursor_);
    if (!(projected.depth > 0.0)) return ImVec4(0, 0, 0, 0);  // behind the eye
    const ImVec2 at = area.fromPixel(projected.pixel);
    constexpr float radius = 7.0f;
    draw->AddCircle(at, radius, kCursorColour, 16, 1.5f);
    draw->AddLine(ImVec2(at.x - radius - 3, at.y), ImVec2(at.x + radius + 3, at.y), kCursorColour);
    draw->AddLine(ImVec2(at.x, at.y - radius - 3), ImVec2(at.x, at.y + radius + 3), kCursorColour);
    return ImVec4(at.x - radius - 4, at.y - radius - 4, at.x + radius + 4, at.y + radius + 4);
}

nlohmann::json SliceViews::stateJson(double pixelsPerUnit) const {
    nlohmann::json state;
    state["cursor"] = {cursor_.x, cursor_.y, cursor_.z};
    for (size_t i = 0; i < shown_; ++i) {
        const View& view = views_[i];
        const ImVec2 at = view.toScreen(cursor_, pixelsPerUnit_);
        nlohmann::json outlines = nlohmann::json::array();
        for (const auto& [colour, loop] : view.outlines) outlines.push_back({{"points", loop.points.size()}, {"closed", loop.closed}});
        state["views"][view.alongPath ? "along_path" : sliceOrientationName(view.orientation)] = {
            {"rect", {view.origin.x * pixelsPerUnit, view.origin.y * pixelsPerUnit, view.size.x * pixelsPerUnit,
                      view.size.y * pixelsPerUnit}},
            {"cursor", {at.x * pixelsPerUnit, at.y * pixelsPerUnit}},
            {"millimetres_per_pixel", view.frame.millimetresPerPixel},
            {"outlines", outlines}};
    }
    return state;
}

}  // namespace dovetail
