#include "app/plan_check_clearance.h"

#include <algorithm>
#include <cstdio>

namespace dovetail {
namespace {

std::string number(double value) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.4f", value);
    return text;
}

std::string point(const glm::dvec3& p) { return "(" + number(p.x) + ", " + number(p.y) + ", " + number(p.z) + ")"; }

nlohmann::json pointJson(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

std::string structureText(const std::string& name, const ClearanceStructure& what) {
    if (what.isVolume()) return "volume '" + name + "' at >= " + number(*what.threshold);
    return "mesh '" + name + "'";
}

nlohmann::json structureJson(const std::string& name, const ClearanceStructure& what) {
    if (what.isVolume()) return {{"volume", name}, {"threshold", *what.threshold}};
    return {{"mesh", name}};
}

}  // namespace

std::string clearanceReportText(const ClearanceReport& report) {
    const ClearanceResult& r = report.result;
    std::string text = "clearance of mesh '" + report.mesh + "' to " + structureText(report.structure, report.what);
    if (!r.found) return text + ": the structure is empty (nothing to measure to)\n";
    text += ": minimum " + number(r.minimum) + " mm\n";
    text += "  nearest points: on the mesh " + point(r.meshPoint) + ", on the structure " + point(r.structurePoint) + "\n";
    text += "  vertices: red (< " + number(report.bands.redBelow) + " mm) " + std::to_string(r.bandCounts[0]) +
            ", amber (< " + number(report.bands.amberBelow) + " mm) " + std::to_string(r.bandCounts[1]) +
            ", green " + std::to_string(r.bandCounts[2]) + "\n";
    // A distance is never negative: where the samples touch the structure the bound is 0, not 0 less a radius.
    text += "  bounds: the surface's minimum is at least " + number(std::max(0.0, r.minimum - r.samplingBound)) +
            " mm (sampling); distances exceed the true ones by at most " + number(r.structureBound) + " mm\n";
    return text;
}

nlohmann::json clearanceReportJson(const ClearanceReport& report) {
    const ClearanceResult& r = report.result;
    nlohmann::json j;
    j["mesh"] = report.mesh;
    j["structure"] = structureJson(report.structure, report.what);
    j["bands"] = {{"red_below", report.bands.redBelow}, {"amber_below", report.bands.amberBelow}};
    j["found"] = r.found;
    if (!r.found) return j;
    j["minimum_mm"] = r.minimum;
    j["mesh_point"] = pointJson(r.meshPoint);
    j["structure_point"] = pointJson(r.structurePoint);
    j["vertices"] = {{"red", r.bandCounts[0]}, {"amber", r.bandCounts[1]}, {"green", r.bandCounts[2]}};
    j["sampling_bound_mm"] = r.samplingBound;
    j["structure_bound_mm"] = r.structureBound;
    return j;
}

std::string pathReportText(const PathReport& report) {
    const ScalpelPath& path = report.path;
    std::string text = "scalpel path of mesh '" + report.mesh + "': entry " + point(path.entry) + ", target " +
                       point(path.target) + ", depth " + number(path.depth) + " mm, margin " + number(path.margin) +
                       " mm\n";
    if (report.structure.empty()) return text + "  no structure: no clearance profile\n";
    text += "  profile to " + structureText(report.structure, path.structure) + " (depth mm: distance mm):";
    if (report.profile.samples.empty()) return text + " the structure is empty\n";
    for (const ProfileSample& sample : report.profile.samples)
        text += " " + number(sample.depth) + ": " + number(sample.distance) + ",";
    text.back() = '\n';
    if (report.profile.firstDepthUnderMargin)
        text += "  first under the margin at depth " + number(*report.profile.firstDepthUnderMargin) + " mm\n";
    else
        text += "  never under the margin\n";
    return text;
}

nlohmann::json pathReportJson(const PathReport& report) {
    const ScalpelPath& path = report.path;
    nlohmann::json j;
    j["mesh"] = report.mesh;
    j["entry"] = pointJson(path.entry);
    j["target"] = pointJson(path.target);
    j["depth_mm"] = path.depth;
    j["margin_mm"] = path.margin;
    if (report.structure.empty()) return j;
    j["structure"] = structureJson(report.structure, path.structure);
    nlohmann::json profile = nlohmann::json::array();
    for (const ProfileSample& sample : report.profile.samples)
        profile.push_back({{"depth_mm", sample.depth},
                           {"distance_mm", sample.distance},
                           {"blade_point", pointJson(sample.bladePoint)},
                           {"structure_point", pointJson(sample.structurePoint)}});
    j["profile"] = profile;
    j["first_depth_under_margin_mm"] =
        report.profile.firstDepthUnderMargin ? nlohmann::json(*report.profile.firstDepthUnderMargin) : nlohmann::json();
    j["sampling_bound_mm"] = report.profile.samplingBound;
    j["structure_bound_mm"] = report.profile.structureBound;
    return j;
}

}  // namespace dovetail
