#include "app/plan_check_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>

#include "app/command_line.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "planning/landmark_fit.h"
#include "planning/measurements.h"
#include "scene/scene_objects.h"

namespace dovetail {

const char* const kPlanCheckUsage =
    "dovetail plan-check PLAN.json [--json]\n"
    "  The planning figures of a saved plan, section by section:\n"
    "    registrations  per mesh with landmark pairs: the rigid fit's FRE (RMS), each pair's\n"
    "                   residual, the expected TRE at the mesh's centre (Fitzpatrick, West and\n"
    "                   Maurer 1998), and the residuals at the pose the plan holds\n"
    "    measurements   each distance (mm) and angle (degrees)\n"
    "  --json: the same as one JSON object, a key per section.\n";

namespace {

using Json = nlohmann::ordered_json;

// One section of the report: its text lines and its JSON value.
struct PlanCheckSection {
    std::string text;
    Json json;
};

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

// Registrations: every mesh that has landmark pairs, in mesh order.
PlanCheckSection registrationSection(const Scene& scene) {
    PlanCheckSection section{"registrations:\n", Json::array()};
    std::set<ObjectId> withPairs;
    for (const LandmarkPair& pair : scene.plan.landmarks) withPairs.insert(pair.mesh);
    if (withPairs.empty()) section.text += "  none (no landmark pairs)\n";
    for (const Mesh& mesh : scene.meshes) {
        if (!withPairs.count(mesh.id)) continue;
        Json entry{{"mesh", mesh.name}};
        section.text += "  mesh '" + mesh.name + "':\n";
        std::vector<double> current = residualsAtCurrentPose(scene, mesh.id);
        try {
            LandmarkFit fit = fitMeshLandmarks(scene, mesh.id, RegistrationKind::Rigid);
            section.text += "    rigid fit: FRE " + format("%.3f", fit.result.fre) + " mm over " +
                            std::to_string(fit.names.size()) + " pairs; expected TRE at the mesh's centre " +
                            format("%.3f", fit.treAtMeshCentre) + " mm\n";
            Json pairs = Json::array();
            for (size_t k = 0; k < fit.names.size(); ++k) {
                section.text += "    " + fit.names[k] + ": residual " + format("%.3f", fit.result.residuals[k]) +
                                " mm (at the plan's pose " + format("%.3f", current[k]) + " mm)\n";
                pairs.push_back({{"name", fit.names[k]},
                                 {"residual_mm", fit.result.residuals[k]},
                                 {"residual_at_pose_mm", current[k]}});
            }
            entry["fre_mm"] = fit.result.fre;
            entry["tre_at_mesh_centre_mm"] = fit.treAtMeshCentre;
            entry["mesh_centre"] = {fit.meshCentre.x, fit.meshCentre.y, fit.meshCentre.z};
            entry["pairs"] = pairs;
        } catch (const RegistrationError& error) {
            section.text += "    not registrable: " + std::string(error.what()) + "\n";
            entry["refused"] = error.what();
        }
        double sum = 0.0;
        for (double r : current) sum += r * r;
        double rms = std::sqrt(sum / double(current.size()));
        section.text += "    RMS at the plan's pose: " + format("%.3f", rms) + " mm\n";
        entry["rms_at_pose_mm"] = rms;
        section.json.push_back(entry);
    }
    return section;
}

PlanCheckSection measurementSection(const Scene& scene) {
    PlanCheckSection section{"measurements:\n", Json::array()};
    if (scene.plan.measurements.empty()) section.text += "  none\n";
    for (const Measurement& measurement : scene.plan.measurements) {
        section.text += "  " + measurementText(measurement) + "\n";
        double value = measurementValue(measurement);
        section.json.push_back({{"name", measurement.name},
                                {"kind", measurement.isAngle() ? "angle" : "distance"},
                                {"value", std::isnan(value) ? Json(nullptr) : Json(value)},
                                {"unit", measurementUnit(measurement)}});
    }
    return section;
}

// The sections in print order, each a function of the plan. The clearance
// and scalpel-path sections belong here too, one function each.
struct NamedSection {
    const char* key;
    PlanCheckSection (*build)(const Scene&);
};
const NamedSection kSections[] = {
    {"registrations", registrationSection},
    {"measurements", measurementSection},
};

}  // namespace

int runPlanCheckCommand(const std::vector<std::string>& arguments) {
    try {
        CommandLine line = CommandLine::parse(arguments, {}, {"--json"});
        if (line.positionals.size() != 1) throw UsageError("expected one plan file");
        Scene scene = loadSceneFile(line.positionals[0]);
        Json report{{"plan", line.positionals[0]}};
        std::string text;
        for (const NamedSection& named : kSections) {
            PlanCheckSection section = named.build(scene);
            text += section.text;
            report[named.key] = section.json;
        }
        if (line.has("--json")) std::printf("%s\n", report.dump(2).c_str());
        else std::printf("%s", text.c_str());
    } catch (const UsageError& error) {
        std::cerr << "dovetail plan-check: " << error.what() << "\n\n" << kPlanCheckUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail plan-check: " << error.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace dovetail
