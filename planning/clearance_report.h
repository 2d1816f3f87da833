#pragma once
// The plan's clearance and scalpel-path figures as plain data, by object
// name: what `dovetail plan-check` and `dovetail clearance` print
// (app/plan_check_clearance.h prints them).
#include <string>
#include <vector>

#include "planning/clearance.h"
#include "planning/scalpel_path.h"
#include "scene/scene.h"

namespace dovetail {

struct ClearanceReport {
    std::string mesh;
    std::string structure;  // the volume's or the mesh's name
    ClearanceStructure what;
    ClearanceBands bands;
    ClearanceResult result;
};

struct PathReport {
    std::string mesh;
    std::string structure;  // empty: the path has no structure, so no profile
    ScalpelPath path;
    PathProfile profile;
};

// Throw std::invalid_argument naming an object the set-up refers to and the
// scene lacks (by id), or a volume the distance transform cannot measure.
ClearanceReport clearanceReport(const Scene& scene, const ClearanceSetup& setup, ClearanceCache& cache);
PathReport pathReport(const Scene& scene, const ScalpelPath& path, ClearanceCache& cache);

// Every clearance and path the scene holds, in its order.
std::vector<ClearanceReport> clearanceReports(const Scene& scene, ClearanceCache& cache);
std::vector<PathReport> pathReports(const Scene& scene, ClearanceCache& cache);

}  // namespace dovetail
