#include "planning/clearance_report.h"

#include <stdexcept>

#include "scene/scene_objects.h"

namespace dovetail {
namespace {

const Mesh& meshWithId(const Scene& scene, ObjectId id, const char* role) {
    const Mesh* mesh = findMesh(scene, id);
    if (!mesh) throw std::invalid_argument(std::string(role) + ": no mesh has the id " + std::to_string(id));
    return *mesh;
}

std::string structureName(const Scene& scene, const ClearanceStructure& structure, const char* role) {
    if (!structure.isVolume()) return meshWithId(scene, structure.object, role).name;
    const Volume* volume = findVolume(scene, structure.object);
    if (!volume) throw std::invalid_argument(std::string(role) + ": no volume has the id " + std::to_string(structure.object));
    return volume->name;
}

}  // namespace

ClearanceReport clearanceReport(const Scene& scene, const ClearanceSetup& setup, ClearanceCache& cache) {
    ClearanceReport report;
    const Mesh& mesh = meshWithId(scene, setup.mesh, "clearance");
    report.mesh = mesh.name;
    report.structure = structureName(scene, setup.structure, "clearance");
    report.what = setup.structure;
    report.bands = setup.bands;
    if (setup.structure.isVolume())
        report.result = cache.toVolume(mesh, *findVolume(scene, setup.structure.object), *setup.structure.threshold,
                                       setup.bands);
    else
        report.result = cache.toMesh(mesh, meshWithId(scene, setup.structure.object, "clearance"), setup.bands);
    return report;
}

PathReport pathReport(const Scene& scene, const ScalpelPath& path, ClearanceCache& cache) {
    PathReport report;
    report.mesh = meshWithId(scene, path.mesh, "scalpel path").name;
    report.path = path;
    if (path.structure.object == kNoObjectId) return report;
    report.structure = structureName(scene, path.structure, "scalpel path");
    report.profile = clearanceProfile(scene, path, cache);
    return report;
}

std::vector<ClearanceReport> clearanceReports(const Scene& scene, ClearanceCache& cache) {
    std::vector<ClearanceReport> reports;
    for (const ClearanceSetup& setup : scene.clearances) reports.push_back(clearanceReport(scene, setup, cache));
    return reports;
}

std::vector<PathReport> pathReports(const Scene& scene, ClearanceCache& cache) {
    std::vector<PathReport> reports;
    for (const ScalpelPath& path : scene.scalpelPaths) reports.push_back(pathReport(scene, path, cache));
    return reports;
}

}  // namespace dovetail
