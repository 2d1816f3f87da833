#include "app/clearance_command.h"

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "app/command_line.h"
#include "app/plan_check_clearance.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "planning/clearance_report.h"
#include "scene/scene_objects.h"

namespace dovetail {

const char* const kClearanceUsage =
    "dovetail clearance SCENE.json --mesh NAME (--volume NAME --threshold T | --to-mesh NAME)\n"
    "                   [--bands RED,AMBER] [--json]\n"
    "  the distance from the mesh's surface to the volume's voxels at or above T\n"
    "  (or to the other mesh's surface): the minimum, its two nearest points, and\n"
    "  the mesh's vertices per band (red under RED mm, amber under AMBER, green\n"
    "  the rest; default 2,5).\n";

namespace {

// The one object of `names` called `name`, or an error naming the option.
template <typename Object>
const Object& named(const std::vector<Object>& objects, const std::vector<size_t>& found, const std::string& name,
                    const std::string& scenePath, const char* option, const char* kind) {
    if (found.size() > 1)
        throw InputError(scenePath, option,
                         std::to_string(found.size()) + " " + kind + "es are named '" + name + "'");
    if (found.empty()) {
        std::string known;
        for (const Object& object : objects) known += (known.empty() ? "'" : ", '") + object.name + "'";
        throw InputError(scenePath, option,
                         std::string("no ") + kind + " named '" + name + "' (the scene has " +
                             (known.empty() ? "none" : known) + ")");
    }
    return objects[found[0]];
}

}  // namespace

int runClearanceCommand(const std::vector<std::string>& arguments) {
    try {
        CommandLine line = CommandLine::parse(arguments, {"--mesh", "--volume", "--threshold", "--to-mesh", "--bands"},
                                              {"--json"});
        if (line.positionals.size() != 1) throw UsageError("expected one scene file");
        if (!line.has("--mesh")) throw UsageError("expected --mesh NAME");
        if (line.has("--volume") == line.has("--to-mesh"))
            throw UsageError("expected one of --volume NAME --threshold T or --to-mesh NAME");
        if (line.has("--volume") != line.has("--threshold"))
            throw UsageError(line.has("--volume") ? "--volume needs --threshold T" : "--threshold goes with --volume");
        std::optional<double> threshold = line.number("--threshold");
        ClearanceBands bands;
        if (line.has("--bands")) {
            std::optional<std::vector<double>> values = line.numbers("--bands", 2);
            if (!values || values->empty() || (*values)[0] < 0 || (*values)[1] < (*values)[0])
                throw UsageError("--bands: expected RED,AMBER in mm with 0 <= RED <= AMBER, got '" +
                                 *line.value("--bands") + "'");
            bands = {(*values)[0], (*values)[1]};
        }

        const std::string& scenePath = line.positionals[0];
        Scene scene = loadSceneFile(scenePath);
        std::string meshName = *line.value("--mesh");
        const Mesh& mesh = named(scene.meshes, meshesNamed(scene, meshName), meshName, scenePath, "--mesh", "mesh");
        if (mesh.positions.empty()) throw InputError(scenePath, "--mesh", "mesh '" + mesh.name + "' has no triangles");
        ClearanceSetup setup;
        setup.mesh = mesh.id;
        setup.bands = bands;
        if (line.has("--volume")) {
            std::string name = *line.value("--volume");
            const Volume& volume = named(scene.volumes, volumesNamed(scene, name), name, scenePath, "--volume", "volume");
            setup.structure = {volume.id, threshold};
        } else {
            std::string name = *line.value("--to-mesh");
            const Mesh& other = named(scene.meshes, meshesNamed(scene, name), name, scenePath, "--to-mesh", "mesh");
            if (other.id == mesh.id) throw UsageError("--to-mesh names the --mesh itself");
            setup.structure = {other.id, std::nullopt};
        }

        ClearanceCache cache;
        ClearanceReport report;
        try {
            report = clearanceReport(scene, setup, cache);
        } catch (const std::invalid_argument& error) {
            throw InputError(scenePath, line.has("--volume") ? "--volume" : "--to-mesh", error.what());
        }
        if (!report.result.found) {
            if (setup.structure.isVolume()) {
                glm::dvec2 range = findVolume(scene, setup.structure.object)->scalarRange();
                char values[96];
                std::snprintf(values, sizeof(values), " (its voxels run from %g to %g)", range.x, range.y);
                throw InputError(scenePath, "--threshold",
                                 "no voxel of volume '" + report.structure + "' is at or above " +
                                     *line.value("--threshold") + values);
            }
            throw InputError(scenePath, "--to-mesh", "mesh '" + report.structure + "' has no triangles");
        }
        if (line.has("--json")) std::printf("%s\n", clearanceReportJson(report).dump(2).c_str());
        else std::printf("%s", clearanceReportText(report).c_str());
    } catch (const UsageError& error) {
        std::cerr << "dovetail clearance: " << error.what() << "\n\n" << kClearanceUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail clearance: " << error.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace dovetail
