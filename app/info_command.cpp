#include "app/info_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/command_line.h"
#include "io/input_error.h"
#include "io/mesh_file.h"
#include "io/volume_file.h"

namespace dovetail {

const char* const kInfoUsage =
    "dovetail info PATH [--series UID|INDEX[/K]] [--spacing SX,SY,SZ]\n"
    "  prints JSON: dims, scalar type, spacing, origin, direction, scalar range,\n"
    "  modality, the DICOM series found (with their orientations: /K chooses one),\n"
    "  warnings; for a mesh file its triangles and bounds.\n";

namespace {

nlohmann::json volumeJson(const VolumeReadResult& result) {
    const Volume& v = result.volume;
    nlohmann::json j;
    j["format"] = result.format;
    j["dims"] = {v.dims.x, v.dims.y, v.dims.z};
    j["scalar_type"] = scalarTypeName(v.voxels.type());
    glm::dvec3 spacing, columns[3];
    for (int a = 0; a < 3; ++a) {
        columns[a] = glm::dvec3(v.indexToLocal[a]);
        spacing[a] = glm::length(columns[a]);
    }
    j["spacing"] = {spacing.x, spacing.y, spacing.z};
    glm::dvec3 origin(v.indexToLocal[3]);
    j["origin"] = {origin.x, origin.y, origin.z};  // the centre of voxel (0, 0, 0)
    nlohmann::json direction = nlohmann::json::array();
    for (int row = 0; row < 3; ++row) {
        nlohmann::json r = nlohmann::json::array();
        for (int a = 0; a < 3; ++a) r.push_back(columns[a][row] / spacing[a]);
        direction.push_back(r);
    }
    j["direction"] = direction;  // rows of the 3x3 matrix whose columns are the index axes in patient space
    glm::dvec2 range = v.scalarRange();
    j["scalar_range"] = {range.x, range.y};
    j["modality"] = v.modality;
    if (v.windowWidth > 0) j["window"] = {{"center", v.windowCenter}, {"width", v.windowWidth}};
    if (!v.name.empty()) j["name"] = v.name;
    nlohmann::json series = nlohmann::json::array();
    for (const DicomSeriesSummary& s : result.series) {
        // Each orientation is a volume of its own, chosen with --series INDEX/K.
        nlohmann::json orientations = nlohmann::json::array();
        for (const DicomOrientationSummary& o : s.orientations)
            orientations.push_back({{"orientation", o.label},
                                    {"row", {o.row.x, o.row.y, o.row.z}},
                                    {"column", {o.column.x, o.column.y, o.column.z}},
                                    {"files", o.files}});
        series.push_back({{"uid", s.uid}, {"description", s.description}, {"modality", s.modality}, {"files", s.files},
                          {"orientations", orientations}});
    }
    if (!result.series.empty()) {
        j["series"] = series;
        // How far the farthest slice's ImagePositionPatient lies from the fitted slice grid.
        j["slice_grid_deviation_mm"] = result.sliceGridDeviation;
    }
    j["warnings"] = result.warnings;
    return j;
}

}  // namespace

int runInfoCommand(const std::vector<std::string>& arguments) {
    try {
        CommandLine line = CommandLine::parse(arguments, {"--series", "--spacing"}, {});
        if (line.positionals.size() != 1) throw UsageError("expected one path");
        const std::string& path = line.positionals[0];
        nlohmann::json j;
        if (isMeshFileName(path)) {
            Mesh mesh = readMeshFile(path, 1.0);
            glm::dvec3 low(1e300), high(-1e300);
            for (const glm::dvec3& p : mesh.positions) {
                low = glm::min(low, p);
                high = glm::max(high, p);
            }
            j = {{"format", "mesh"}, {"triangles", mesh.triangleCount()}, {"bounds_min", {low.x, low.y, low.z}},
                 {"bounds_max", {high.x, high.y, high.z}}};
        } else {
            VolumeReadOptions options;
            options.series = line.value("--series").value_or("");
            if (auto spacing = line.numbers("--spacing", 3)) {
                if (spacing->size() != 3 || !((*spacing)[0] > 0 && (*spacing)[1] > 0 && (*spacing)[2] > 0))
                    throw UsageError("--spacing: expected three positive numbers, SX,SY,SZ");
                options.spacing = glm::dvec3((*spacing)[0], (*spacing)[1], (*spacing)[2]);
            }
            j = volumeJson(readVolumeFile(path, options));
        }
        std::cout << j.dump(2) << "\n";
    } catch (const UsageError& error) {
        std::cerr << "dovetail info: " << error.what() << "\n\n" << kInfoUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail info: " << error.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace dovetail
