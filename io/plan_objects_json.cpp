#include "io/plan_objects_json.h"

#include <cmath>
#include <set>

#include "io/scene_values.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

// The scene reader's bound on world coordinates (scene_file.cpp): far beyond
// any patient, and within float range for the GL path.
constexpr double kMaxPlanCoordinate = 1e12;

nlohmann::json pointsJson(const std::vector<glm::dvec3>& points) {
    nlohmann::json list = nlohmann::json::array();
    for (const glm::dvec3& p : points) list.push_back(vectorJson(p));
    return list;
}

// `key`: the list's name, for the message about a repeated name.
template <typename Read>
void readNamedList(const JsonFields& list, const char* key, Read read) {
    std::set<std::string> names;
    for (size_t i = 0; i < list.arraySize(); ++i) {
        JsonFields item = list.element(i);
        if (!item.value().is_object()) item.fail("expected an object");
        if (!item.has("name")) item.fail("expected a \"name\"");
        std::string name = item.child("name").string();
        if (name.empty()) item.child("name").fail("expected a name that is not empty");
        if (!names.insert(name).second) item.child("name").fail("the name '" + name + "' is already used in " + key);
        read(item, name);
    }
}

using Ordered = nlohmann::ordered_json;

// The name first, as the plan writes objects.
Ordered named(const std::string& name, const nlohmann::json& form) {
    Ordered item{{"name", name}};
    for (const auto& [key, value] : form.items()) item[key] = Ordered(value);
    return item;
}

}  // namespace

void readPlanPoint(const JsonFields& node, glm::dvec3& point) {
    point = node.vec3();
    for (int a = 0; a < 3; ++a)
        if (!(std::abs(point[a]) <= kMaxPlanCoordinate)) node.element(a).fail("expected a coordinate within 1e12 mm");
}

nlohmann::json landmarkJson(const Scene& scene, const LandmarkPair& pair) {
    const Mesh* mesh = findMesh(scene, pair.mesh);
    return {{"mesh", mesh ? mesh->name : std::string()}, {"fixed", vectorJson(pair.fixed)},
            {"moving", vectorJson(pair.moving)}};
}

LandmarkPair readLandmark(const JsonFields& node, const Scene& scene, const std::string& name) {
    node.expectObject({"name", "mesh", "fixed", "moving", "at"});
    for (const char* key : {"mesh", "fixed", "moving"})
        if (!node.has(key)) node.fail(std::string("expected \"") + key + "\"");
    LandmarkPair pair;
    pair.name = name;
    JsonFields meshName = node.child("mesh");
    std::vector<size_t> found = meshesNamed(scene, meshName.string());
    if (found.size() != 1)
        meshName.fail(found.empty() ? "no mesh named '" + meshName.string() + "'"
                                    : std::to_string(found.size()) + " meshes are named '" + meshName.string() +
                                          "': a landmark's mesh must have a unique name");
    pair.mesh = scene.meshes[found.front()].id;
    readPlanPoint(node.child("fixed"), pair.fixed);
    readPlanPoint(node.child("moving"), pair.moving);
    return pair;
}

nlohmann::json measurementJson(const Measurement& measurement) { return {{"points", pointsJson(measurement.points)}}; }

Measurement readMeasurement(const JsonFields& node, const std::string& name) {
    node.expectObject({"name", "points", "at"});
    if (!node.has("points")) node.fail("expected \"points\"");
    Measurement measurement;
    measurement.name = name;
    measurement.points = readMeasurementPoints(node.child("points"));
    return measurement;
}

std::vector<glm::dvec3> readMeasurementPoints(const JsonFields& points) {
    size_t count = points.arraySize();
    if (count != 2 && count != 3) points.fail("expected 2 points (a distance) or 3 (an angle at the middle one)");
    std::vector<glm::dvec3> read(count);
    for (size_t k = 0; k < count; ++k) readPlanPoint(points.element(k), read[k]);
    return read;
}

std::vector<LandmarkPair> readLandmarks(const JsonFields& list, const Scene& scene) {
    std::vector<LandmarkPair> pairs;
    readNamedList(list, "landmarks", [&](const JsonFields& item, const std::string& name) {
        pairs.push_back(readLandmark(item, scene, name));
    });
    return pairs;
}

nlohmann::ordered_json landmarksJson(const Scene& scene, const std::vector<LandmarkPair>& pairs) {
    Ordered list = Ordered::array();
    for (const LandmarkPair& pair : pairs) list.push_back(named(pair.name, landmarkJson(scene, pair)));
    return list;
}

std::vector<Measurement> readMeasurements(const JsonFields& list) {
    std::vector<Measurement> measurements;
    readNamedList(list, "measurements", [&](const JsonFields& item, const std::string& name) {
        measurements.push_back(readMeasurement(item, name));
    });
    return measurements;
}

nlohmann::ordered_json measurementsJson(const std::vector<Measurement>& measurements) {
    Ordered list = Ordered::array();
    for (const Measurement& measurement : measurements)
        list.push_back(named(measurement.name, measurementJson(measurement)));
    return list;
}

void readPlanObjects(const JsonFields& root, Scene& scene) {
    if (root.has("landmarks")) scene.plan.landmarks = readLandmarks(root.child("landmarks"), scene);
    if (root.has("measurements")) scene.plan.measurements = readMeasurements(root.child("measurements"));
}

void writePlanObjects(const Scene& scene, nlohmann::ordered_json& root) {
    if (!scene.plan.landmarks.empty()) root["landmarks"] = landmarksJson(scene, scene.plan.landmarks);
    if (!scene.plan.measurements.empty()) root["measurements"] = measurementsJson(scene.plan.measurements);
}

}  // namespace dovetail
