#include "app/register_command.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/command_line.h"
#include "io/input_error.h"
#include "io/json_fields.h"
#include "planning/registration.h"

namespace dovetail {

const char* const kRegisterUsage =
    "dovetail register --fixed F.json --moving M.json [--similarity] [--target x,y,z] [--json]\n"
    "  F.json and M.json: JSON lists of 3D points in mm, [[x, y, z], ...], in the same order\n"
    "  (pair k is fixed[k] and moving[k]). Prints the 4x4 transform (row-major) that maps the\n"
    "  moving points onto the fixed ones (rigid; with --similarity also a uniform scale), the\n"
    "  fiducial registration error (RMS), each pair's residual, and the expected target\n"
    "  registration error (Fitzpatrick, West and Maurer 1998) at --target, a point of the\n"
    "  moving frame (default: the moving points' centroid).\n";

namespace {

std::vector<glm::dvec3> readPointList(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot be opened");
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json value = parseJsonText(text.str(), path);
    JsonFields fields(value, "", path);
    if (!value.is_array()) fields.fail("expected a list of points [[x, y, z], ...]");
    std::vector<glm::dvec3> points;
    for (size_t k = 0; k < fields.arraySize(); ++k) points.push_back(fields.element(k).vec3());
    return points;
}

std::string row(const glm::dmat4& m, int r) {
    char text[160];
    std::snprintf(text, sizeof text, "%.9g %.9g %.9g %.9g", m[0][r], m[1][r], m[2][r], m[3][r]);
    return text;
}

}  // namespace

int runRegisterCommand(const std::vector<std::string>& arguments) {
    std::string fixedPath, movingPath;
    try {
        CommandLine line = CommandLine::parse(arguments, {"--fixed", "--moving", "--target"}, {"--similarity", "--json"});
        if (!line.positionals.empty()) throw UsageError("unexpected argument '" + line.positionals[0] + "'");
        if (!line.value("--fixed") || !line.value("--moving")) throw UsageError("--fixed and --moving are required");
        fixedPath = *line.value("--fixed");
        movingPath = *line.value("--moving");
        std::optional<glm::dvec3> target;
        if (line.has("--target")) {
            std::optional<std::vector<double>> xyz = line.numbers("--target", 3);
            if (!xyz || xyz->size() != 3) throw UsageError("--target expects three numbers x,y,z");
            target = glm::dvec3((*xyz)[0], (*xyz)[1], (*xyz)[2]);
        }
        std::vector<glm::dvec3> fixed = readPointList(fixedPath), moving = readPointList(movingPath);
        RegistrationKind kind = line.has("--similarity") ? RegistrationKind::Similarity : RegistrationKind::Rigid;
        RegistrationResult result = registerLandmarks(fixed, moving, kind);
        glm::dvec3 at = target.value_or(centroid(moving));
        double tre = expectedTargetError(result, at);
        if (line.has("--json")) {
            nlohmann::json out;
            out["kind"] = kind == RegistrationKind::Similarity ? "similarity" : "rigid";
            out["transform"] = nlohmann::json::array();
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) out["transform"].push_back(result.movingToFixed[c][r]);
            out["scale"] = result.scale;
            out["fre_mm"] = result.fre;
            out["residuals_mm"] = result.residuals;
            out["target"] = {at.x, at.y, at.z};
            out["tre_mm"] = tre;
            std::printf("%s\n", out.dump(2).c_str());
        } else {
            std::printf("transform, moving to fixed (row-major):\n");
            for (int r = 0; r < 4; ++r) std::printf("  %s\n", row(result.movingToFixed, r).c_str());
            if (kind == RegistrationKind::Similarity) std::printf("scale %.9g\n", result.scale);
            std::printf("FRE %.6g mm (RMS of %zu pairs)\nresiduals (mm):", result.fre, result.residuals.size());
            for (double residual : result.residuals) std::printf(" %.6g", residual);
            std::printf("\nexpected TRE at (%.6g, %.6g, %.6g): %.6g mm\n", at.x, at.y, at.z, tre);
        }
    } catch (const UsageError& error) {
        std::cerr << "dovetail register: " << error.what() << "\n\n" << kRegisterUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail register: " << error.what() << "\n";
        return 2;
    } catch (const RegistrationError& error) {
        std::cerr << "dovetail register: " << fixedPath << ", " << movingPath << ": " << error.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace dovetail
