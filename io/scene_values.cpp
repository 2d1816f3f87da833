#include "io/scene_values.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace dovetail {
namespace {

// The shortest decimal that reads back as `value` (to_chars' guarantee),
// unless reading it as a double and rounding that to float could differ (a
// double rounding): then the float's exact value.
double shortestDecimal(float value) {
    char text[32];
    auto end = std::to_chars(text, text + sizeof(text) - 1, value).ptr;
    *end = '\0';
    double shortest = std::strtod(text, nullptr);
    return static_cast<float>(shortest) == value ? shortest : static_cast<double>(value);
}

}  // namespace

glm::vec4 readColor(const JsonFields& node) {
    glm::dvec4 c = node.vec4();
    for (int i = 0; i < 4; ++i)
        if (c[i] < 0 || c[i] > 1) node.element(i).fail("expected a number from 0 to 1");
    return glm::vec4(c);
}

double readOpacityScale(const JsonFields& node) {
    double scale = node.number();
    if (scale < 0) node.fail("expected a number of at least 0");
    return scale;
}

VolumeShading readVolumeShading(const JsonFields& node, const VolumeShading& base) {
    node.expectObject({"enabled", "ambient", "diffuse", "specular", "shininess"});
    VolumeShading shading = base;
    shading.enabled = node.has("enabled") ? node.child("enabled").boolean() : true;
    auto within = [&](const char* key, double low, double high, double& value) {
        if (!node.has(key)) return;
        JsonFields field = node.child(key);
        double number = field.number();
        if (!(number >= low && number <= high))
            field.fail("expected a number from " + std::to_string(int(low)) + " to " + std::to_string(int(high)));
        value = number;
    };
    within("ambient", 0, 10, shading.ambient);
    within("diffuse", 0, 10, shading.diffuse);
    within("specular", 0, 10, shading.specular);
    within("shininess", 1, 1000, shading.shininess);
    return shading;
}

nlohmann::json volumeShadingJson(const VolumeShading& shading) {
    return {{"enabled", shading.enabled},
            {"ambient", shading.ambient},
            {"diffuse", shading.diffuse},
            {"specular", shading.specular},
            {"shininess", shading.shininess}};
}

nlohmann::json transformJson(const glm::dmat4& transform) {
    nlohmann::json values = nlohmann::json::array();
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) values.push_back(transform[column][row]);
    return values;
}

nlohmann::json colorJson(const glm::vec4& color) {
    return {shortestDecimal(color.r), shortestDecimal(color.g), shortestDecimal(color.b), shortestDecimal(color.a)};
}

nlohmann::json vectorJson(const glm::dvec3& vector) { return {vector.x, vector.y, vector.z}; }

nlohmann::json transferFunctionJson(const TransferFunction& function) {
    nlohmann::json points = nlohmann::json::array();
    for (const TransferPoint& point : function.points)
        points.push_back({point.scalar, point.rgba.r, point.rgba.g, point.rgba.b, point.rgba.a});
    return {{"points", points}, {"unit_distance", function.unitDistance}};
}

nlohmann::json cameraJson(const Camera& camera) {
    return {{"eye", vectorJson(camera.eye)},
            {"center", vectorJson(camera.center)},
            {"up", vectorJson(camera.up)},
            {"projection", camera.projection == Projection::Orthographic ? "orthographic" : "perspective"},
            {"fov_deg", camera.fovDegrees},
            {"ortho_height", camera.orthoHeight}};
}

nlohmann::json renderSettingsJson(const RenderSettings& settings) {
    return {{"width", settings.width},
            {"height", settings.height},
            {"slices", settings.slices},
            {"msaa", settings.msaa},
            {"intra_slab_order", intraSlabOrderName(settings.intraSlabOrder)},
            {"attenuation_correction", settings.attenuationCorrection},
            {"preintegration", settings.preintegration},
            {"preintegration_substeps", settings.preintegrationSubsteps},
            {"early_termination", settings.earlyTermination},
            {"empty_space_skipping", settings.emptySpaceSkipping},
            {"adaptive_tolerance", settings.adaptiveTolerance},
            {"slab_assignment", slabAssignmentName(settings.slabAssignment)},
            {"fragment_budget", settings.fragmentBudget}};
}

}  // namespace dovetail
