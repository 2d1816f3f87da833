#include "io/scene_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/json_fields.h"
#include "io/mesh_file.h"
#include "io/plan_objects_json.h"
#include "io/scene_values.h"
#include "io/planning_setups_file.h"
#include "io/volume_file.h"
#include "scene/procedural.h"
#include "scene/scene_objects.h"
#include "scene/transform.h"

namespace dovetail {
namespace {

// A volume's voxels are held in RAM once as float: cap what a scene may ask for.
constexpr double kMaxVoxels = 1024.0 * 1024.0 * 512.0;

// Every world position (the camera, volume corners, mesh vertices) lies within
// this many mm of the origin: beyond it a double no longer resolves a
// micrometre (1e12 * 2^-52 = 2.2e-4 mm), and nothing the GPU gets in float
// comes near overflowing.
constexpr double kMaxWorldCoordinate = 1e12;

// Perspective fields of view, degrees. To see a scene of depth E whole the eye
// stands E / (2 tan(fov/2)) away, where float eye depths (2^-24 relative) blur
// by 2^-24 E / (2 tan(fov/2)); with 16384 slices a slab is E / 2^14 deep, and
// the blur stays within 1/16 of a slab only for 2 tan(fov/2) >= 2^-6: fov >= 0.9.
// Beyond 170 the central 90 degrees fill less than a tenth of the image
// (tan 45 / tan 85 = 0.087), and at 180 the projection is undefined.
constexpr double kMinFovDegrees = 1.0;
constexpr double kMaxFovDegrees = 170.0;

// An orthographic view at least this share of the scene's reach from the view
// axis: float eye coordinates carry 2^-24 of that reach, within one pixel of a
// view 16384 pixels high only for height >= 16384 * 2^-24 * reach = reach / 1024.
constexpr double kMinOrthoHeightPerReach = 1.0 / 1024.0;

// up at least this far from the view direction (the sine of the angle): the
// image's roll moves by (error in up) / sine, so up written to six digits
// (1e-6) turns the image by at most 1e-3 rad.
constexpr double kMinUpSine = 1e-3;

// The GPU evaluates transfer functions and samples voxels in float.
constexpr double kFloatMax = std::numeric_limits<float>::max();
// Layers from a nanometre to a kilometre thick: the extinction
// -ln(1e-7) / unit_distance then stays within [1.6e-5, 1.6e7] per mm, and its
// products with any path within the world bound and sums over volumes stay
// far inside float range.
constexpr double kMinUnitDistance = 1e-6, kMaxUnitDistance = 1e6;

std::string formatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.3g", value);
    return text;
}

bool withinWorld(const glm::dvec3& p) {
    return std::abs(p.x) <= kMaxWorldCoordinate && std::abs(p.y) <= kMaxWorldCoordinate &&
           std::abs(p.z) <= kMaxWorldCoordinate;
}

double floatNumber(const JsonFields& node) {
    double value = node.number();
    if (std::abs(value) > kFloatMax) node.fail("expected a number within float range (" + formatNumber(kFloatMax) + ")");
    return value;
}

struct SceneReader {
    std::string label;
    std::filesystem::path baseDirectory;

    std::string resolve(const std::string& name) const {
        std::filesystem::path p(name);
        return p.is_absolute() ? p.string() : (baseDirectory / p).string();
    }

    // Kept with the object so that a plan written elsewhere still finds the file.
    SourceFile sourceFile(const std::string& name) const {
        std::filesystem::path folder = baseDirectory.empty() ? std::filesystem::current_path()
                                                             : std::filesystem::absolute(baseDirectory);
        return {name, folder.string()};
    }

    glm::dmat4 transform(const JsonFields& node) const {
        const nlohmann::json& value = node.value();
        if (value.is_array()) {
            double m[16];
            if (value.size() == 16) {
                for (int i = 0; i < 16; ++i) m[i] = node.element(i).number();
            } else if (value.size() == 4) {
                for (int row = 0; row < 4; ++row) {
                    JsonFields r = node.element(row);
                    if (r.arraySize() != 4) r.fail("expected 4 numbers");
                    for (int column = 0; column < 4; ++column)
                        m[row * 4 + column] = r.element(column).number();
                }
            } else {
                node.fail("expected a 4x4 row-major matrix (16 numbers or 4 rows of 4)");
            }
            glm::dmat4 result = matrixFromRowMajor(m);
            if (std::abs(glm::determinant(result)) < 1e-300) node.fail("matrix is singular");
            return result;
        }
        node.expectObject({"translate", "rotate_deg", "scale"});
        glm::dvec3 scale = node.vec3Or("scale", glm::dvec3(1.0));
        if (scale.x == 0 || scale.y == 0 || scale.z == 0) node.child("scale").fail("scale of 0");
        return composeTransform(node.vec3Or("translate", glm::dvec3(0.0)),
                                node.vec3Or("rotate_deg", glm::dvec3(0.0)), scale);
    }

    TransferFunction transferFunction(const JsonFields& node) const {
        node.expectObject({"points", "unit_distance"});
        TransferFunction function;
        if (node.has("unit_distance")) {
            JsonFields distance = node.child("unit_distance");
            function.unitDistance = distance.number();
            if (!(function.unitDistance >= kMinUnitDistance && function.unitDistance <= kMaxUnitDistance))
                distance.fail("expected a number from " + formatNumber(kMinUnitDistance) + " to " +
                              formatNumber(kMaxUnitDistance) + " (mm)");
        }
        JsonFields points = node.child("points");
        size_t count = points.arraySize();
        if (count == 0) points.fail("expected at least one point");
        if (count > static_cast<size_t>(kMaxTransferPoints))
            points.fail("expected at most " + std::to_string(kMaxTransferPoints) + " points");
        for (size_t i = 0; i < count; ++i) {
            JsonFields p = points.element(i);
            if (!p.value().is_array() || p.value().size() != 5)
                p.fail("expected 5 numbers [scalar, r, g, b, a]");
            TransferPoint point;
            point.scalar = floatNumber(p.element(0));
            for (int c = 0; c < 4; ++c) {
                double v = p.element(c + 1).number();
                if (v < 0 || v > 1) p.element(c + 1).fail("expected a number from 0 to 1");
                point.rgba[c] = v;
            }
            if (!function.points.empty() && point.scalar <= function.points.back().scalar)
                p.element(0).fail("scalars must increase from point to point");
            if (!function.points.empty() && point.scalar - function.points.back().scalar < 1.0 / kFloatMax)
                p.element(0).fail(formatNumber(point.scalar - function.points.back().scalar) +
                                  " from the scalar before it (expected at least " + formatNumber(1.0 / kFloatMax) +
                                  ": the GPU takes 1 / the gap in float)");
            function.points.push_back(point);
        }
        return function;
    }

    void proceduralVolume(const JsonFields& node, Volume& volume) const {
        node.expectObject({"kind", "dims", "spacing", "value", "seed", "radius", "thickness",
                           "feature_size"});
        ProceduralVolume d;
        JsonFields kind = node.child("kind");
        std::string name = kind.string();
        if (name == "box") d.shape = VolumeShape::Box;
        else if (name == "sphere") d.shape = VolumeShape::Sphere;
        else if (name == "shell") d.shape = VolumeShape::Shell;
        else if (name == "noise") d.shape = VolumeShape::Noise;
        else kind.fail("unknown kind '" + name + "' (expected box, sphere, shell or noise)");
        JsonFields dims = node.child("dims");
        if (dims.arraySize() != 3) dims.fail("expected 3 integers");
        for (int i = 0; i < 3; ++i) d.dims[i] = dims.element(i).integer(1, 4096);
        if (double(d.dims.x) * d.dims.y * d.dims.z > kMaxVoxels)
            dims.fail("too many voxels (at most 2^29)");
        d.spacing = node.vec3Or("spacing", glm::dvec3(1.0));
        for (int i = 0; i < 3; ++i)
            if (!(d.spacing[i] > 0)) node.child("spacing").element(i).fail("expected a number greater than 0");
        if (node.has("value")) d.value = floatNumber(node.child("value"));
        if (node.has("seed")) d.seed = static_cast<uint64_t>(node.child("seed").integer(0, 2147483647));
        if (node.has("radius")) d.radius = node.child("radius").positiveNumber();
        if (node.has("thickness")) d.thickness = node.child("thickness").positiveNumber();
        if (node.has("feature_size")) {
            // Lattice cells are indexed by int: 4096 voxels / 0.001 = 4.1e6 cells stays far inside it.
            JsonFields size = node.child("feature_size");
            d.featureSize = size.number();
            if (!(d.featureSize >= 1e-3)) size.fail("expected at least 0.001 (voxels)");
        }
        generateVolume(d, volume);
        volume.source.kind = VolumeSource::Kind::Procedural;
        volume.source.procedural = d;
    }

    // A SeriesInstanceUID, or an index into the series `dovetail info` lists
    // (an integer, or its digits as a string): the reader takes both as text.
    static std::string series(const JsonFields& node) {
        const nlohmann::json& value = node.value();
        if (value.is_string()) return value.get<std::string>();
        if (value.is_number_unsigned()) return std::to_string(value.get<uint64_t>());
        node.fail("expected a SeriesInstanceUID (a string) or an index (an integer from 0)");
    }

    // `warnings` gains what the volume's reader found, each line naming the volume.
    Volume volume(const JsonFields& node, size_t index, std::vector<std::string>& warnings) const {
        node.expectObject({"name", "id", "file", "procedural", "transform", "transfer_function", "series", "spacing",
                           "visible", "opacity_scale", "shading"});
        Volume volume;
        if (node.has("file") == node.has("procedural"))
            node.fail("expected exactly one of 'file' or 'procedural'");
        if (node.has("file")) {
            VolumeReadOptions options;
            if (node.has("series")) options.series = series(node.child("series"));
            if (node.has("spacing")) {
                glm::dvec3 s = node.child("spacing").vec3();
                for (int a = 0; a < 3; ++a)
                    if (!(s[a] > 0)) node.child("spacing").element(a).fail("expected a number greater than 0");
                options.spacing = s;
            }
            std::string file = node.child("file").string();
            VolumeReadResult read;
            try {
                read = readVolumeFile(resolve(file), options);
            } catch (const InputError& error) {
                // The reader names the data file and its field; the scene's file and path say which object.
                node.child("file").fail(error.what());
            }
            for (const std::string& warning : read.warnings)
                warnings.push_back(node.path() + " (" + file + "): " + warning);
            volume = std::move(read.volume);
            volume.source = {VolumeSource::Kind::File, sourceFile(node.child("file").string()), options.series,
                             options.spacing, {}};
        } else {
            if (node.has("series") || node.has("spacing"))
                node.fail("'series' and 'spacing' belong to volumes read from a file");
            proceduralVolume(node.child("procedural"), volume);
        }
        if (node.has("name")) volume.name = node.child("name").string();
        else if (volume.name.empty()) volume.name = "volume" + std::to_string(index);
        if (node.has("transform")) volume.transform = transform(node.child("transform"));
        for (const glm::dvec3& corner : volume.worldCorners())
            if (!withinWorld(corner))
                node.fail("a corner lies more than " + formatNumber(kMaxWorldCoordinate) +
                          " mm from the origin (after its transform)");
        if (volume.voxels.type() == ScalarType::Float32 || volume.voxels.type() == ScalarType::Float64) {
            glm::dvec2 range = volume.scalarRange();
            if (!(std::isfinite(range.x) && std::isfinite(range.y) && range.y - range.x <= kFloatMax))
                node.child(node.has("file") ? "file" : "procedural")
                    .fail("voxel values beyond float range (" + formatNumber(range.x) + " to " +
                          formatNumber(range.y) + ")");
        }
        volume.transfer = transferFunction(node.child("transfer_function"));
        if (node.has("id")) volume.id = static_cast<ObjectId>(node.child("id").integer(1, kMaxObjectId));
        if (node.has("visible")) volume.visible = node.child("visible").boolean();
        if (node.has("opacity_scale")) volume.opacityScale = readOpacityScale(node.child("opacity_scale"));
        if (node.has("shading")) volume.shading = readVolumeShading(node.child("shading"), volume.shading);
        return volume;
    }

    void proceduralMesh(const JsonFields& node, Mesh& mesh) const {
        node.expectObject({"kind", "size", "radius", "tube_radius", "height", "segments", "rings"});
        ProceduralMesh d;
        JsonFields kind = node.child("kind");
        std::string name = kind.string();
        if (name == "quad") d.shape = MeshShape::Quad;
        else if (name == "box") d.shape = MeshShape::Box;
        else if (name == "sphere") d.shape = MeshShape::Sphere;
        else if (name == "cylinder") d.shape = MeshShape::Cylinder;
        else if (name == "torus") d.shape = MeshShape::Torus;
        else kind.fail("unknown kind '" + name + "' (expected quad, box, sphere, cylinder or torus)");
        if (node.has("size")) {
            JsonFields size = node.child("size");
            size_t n = size.arraySize();
            if (n != 2 && n != 3) size.fail("expected 2 or 3 numbers");
            for (size_t i = 0; i < n; ++i) d.size[i] = size.element(i).positiveNumber();
        }
        if (node.has("radius")) d.radius = node.child("radius").positiveNumber();
        if (node.has("tube_radius")) d.tubeRadius = node.child("tube_radius").positiveNumber();
        if (node.has("height")) d.height = node.child("height").positiveNumber();
        if (node.has("segments")) d.segments = node.child("segments").integer(3, 4096);
        if (node.has("rings")) d.rings = node.child("rings").integer(2, 4096);
        generateMesh(d, mesh);
        mesh.source.kind = MeshSource::Kind::Procedural;
        mesh.source.procedural = d;
    }

    void triangles(const JsonFields& node, Mesh& mesh) const {
        size_t count = node.arraySize();
        if (count % 3 != 0) node.fail("expected a multiple of 3 vertices (three per triangle)");
        for (size_t i = 0; i < count; ++i) {
            JsonFields vertex = node.element(i);
            const nlohmann::json& v = vertex.value();
            if (!v.is_array() || v.size() != 3) vertex.fail("expected 3 numbers");
            glm::dvec3 p;
            for (int c = 0; c < 3; ++c) {
                if (!v[c].is_number()) vertex.fail("expected 3 numbers");
                p[c] = v[c].get<double>();
                if (!std::isfinite(p[c]))
                    vertex.fail("triangle " + std::to_string(i / 3) + " of mesh '" + mesh.name +
                                "' has a non-finite vertex");
            }
            mesh.positions.push_back(p);
        }
    }

    Mesh mesh(const JsonFields& node, size_t index) const {
        node.expectObject({"name", "id", "file", "triangles", "procedural", "transform", "color", "lit", "units",
                           "visible"});
        Mesh mesh;
        mesh.name = node.has("name") ? node.child("name").string() : "mesh" + std::to_string(index);
        int sources = node.has("file") + node.has("triangles") + node.has("procedural");
        if (sources != 1) node.fail("expected exactly one of 'file', 'triangles' or 'procedural'");
        if (node.has("units") && !node.has("file")) node.child("units").fail("only meshes read from a file have units");
        if (node.has("file")) {
            std::string fileName = node.child("file").string();
            double scale = defaultUnitScale(fileName);
            if (node.has("units")) {
                JsonFields units = node.child("units");
                std::string u = units.string();
                if (u == "mm") scale = 1.0;
                else if (u == "cm") scale = 10.0;
                else if (u == "m") scale = 1000.0;
                else units.fail("unknown unit '" + u + "' (expected mm, cm or m)");
            }
            std::string name = mesh.name;
            try {
                mesh = readMeshFile(resolve(fileName), scale);
            } catch (const InputError& error) {
                node.child("file").fail(error.what());
            }
            mesh.name = name;
            mesh.source.kind = MeshSource::Kind::File;
            mesh.source.file = sourceFile(fileName);
            if (node.has("units")) mesh.source.units = node.child("units").string();
        } else if (node.has("triangles")) {
            triangles(node.child("triangles"), mesh);
            mesh.source.kind = MeshSource::Kind::Triangles;
        } else {
            proceduralMesh(node.child("procedural"), mesh);
        }
        if (node.has("transform")) mesh.transform = transform(node.child("transform"));
        if (node.has("color")) mesh.color = readColor(node.child("color"));
        if (node.has("lit")) mesh.lit = node.child("lit").boolean();
        if (node.has("visible")) mesh.visible = node.child("visible").boolean();
        if (node.has("id")) mesh.id = static_cast<ObjectId>(node.child("id").integer(1, kMaxObjectId));
        std::vector<glm::dvec3> world(mesh.positions.size());
        auto triangle = [&](size_t vertex) {
            return "triangle " + std::to_string(vertex / 3) + " of mesh '" + mesh.name + "'";
        };
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            world[i] = glm::dvec3(mesh.transform * glm::dvec4(mesh.positions[i], 1.0));
            if (!std::isfinite(world[i].x) || !std::isfinite(world[i].y) || !std::isfinite(world[i].z))
                node.fail(triangle(i) + " has a non-finite vertex (after its transform)");
        }
        // The GPU gets the vertices in the mesh's frame and the transform, both in float.
        for (size_t i = 0; i < mesh.positions.size(); ++i)
            for (auto [p, frame] : {std::pair{world[i], "after its transform"}, {mesh.positions[i], "in its own frame"}})
                if (!withinWorld(p))
                    node.fail(triangle(i) + " has a vertex more than " + formatNumber(kMaxWorldCoordinate) +
                              " mm from the origin (" + frame + ")");
        // Also when unlit: a later edit may light it, and its normals must be
        // those a plan saved lit would be read with.
        if (mesh.normals.empty()) computeSmoothNormals(mesh);
        return mesh;
    }

    glm::dvec3 position(const JsonFields& node) const {
        glm::dvec3 p = node.vec3();
        for (int i = 0; i < 3; ++i)
            if (std::abs(p[i]) > kMaxWorldCoordinate)
                node.element(i).fail("expected a coordinate within " + formatNumber(kMaxWorldCoordinate) +
                                     " mm of the origin");
        return p;
    }

    // The farthest any volume corner or mesh vertex lies from the view axis.
    static double reachFromViewAxis(const Scene& scene, const Camera& camera) {
        glm::dvec3 forward = camera.viewDirection();
        double reach = 0.0;
        auto include = [&](const glm::dvec3& p) {
            glm::dvec3 offset = p - camera.eye;
            reach = std::max(reach, glm::length(offset - glm::dot(offset, forward) * forward));
        };
        for (const Volume& volume : scene.volumes)
            for (const glm::dvec3& corner : volume.worldCorners()) include(corner);
        for (const Mesh& mesh : scene.meshes)
            for (const glm::dvec3& p : mesh.positions) include(glm::dvec3(mesh.transform * glm::dvec4(p, 1.0)));
        return reach;
    }

    // After the volumes and meshes: an orthographic view is checked against them.
    Camera camera(const JsonFields& node, const Scene& scene) const {
        node.expectObject({"eye", "center", "up", "projection", "fov_deg", "ortho_height"});
        Camera camera;
        camera.eye = position(node.child("eye"));
        camera.center = position(node.child("center"));
        if (node.has("up")) camera.up = node.child("up").vec3();
        if (glm::length(camera.center - camera.eye) <= 0) node.child("center").fail("equals the eye");
        if (glm::length(camera.up) <= 0) node.child("up").fail("is a zero vector");
        if (glm::length(glm::cross(camera.viewDirection(), glm::normalize(camera.up))) < kMinUpSine)
            JsonFields(node.value(), node.path() + ".up", label)
                .fail("parallel to the view direction (expected an angle of at least " + formatNumber(kMinUpSine) +
                      " rad)");
        // Without `projection` the one of fov_deg and ortho_height given says which;
        // with it (plans keep both) it says.
        bool projectionGiven = node.has("projection");
        if (projectionGiven) {
            JsonFields projection = node.child("projection");
            if (projection.string() == "orthographic") camera.projection = Projection::Orthographic;
            else if (projection.string() != "perspective")
                projection.fail("unknown projection '" + projection.string() + "' (expected perspective or orthographic)");
        } else if (node.has("fov_deg") && node.has("ortho_height")) {
            node.fail("expected one of 'fov_deg' or 'ortho_height', not both (unless 'projection' is given)");
        }
        if (node.has("ortho_height")) {
            JsonFields height = node.child("ortho_height");
            if (!projectionGiven) camera.projection = Projection::Orthographic;
            camera.orthoHeight = height.positiveNumber();
            double least = kMinOrthoHeightPerReach * reachFromViewAxis(scene, camera);
            if (camera.projection == Projection::Orthographic && camera.orthoHeight < least)
                height.fail("expected at least " + formatNumber(least) + " mm (1/1024 of the " +
                            formatNumber(least / kMinOrthoHeightPerReach) +
                            " mm the scene reaches from the view axis: float eye coordinates place no finer view)");
            if (camera.orthoHeight > kMaxWorldCoordinate)
                height.fail("expected at most " + formatNumber(kMaxWorldCoordinate) + " mm");
        }
        if (node.has("fov_deg")) {
            JsonFields fov = node.child("fov_deg");
            camera.fovDegrees = fov.number();
            if (!(camera.fovDegrees >= kMinFovDegrees && camera.fovDegrees <= kMaxFovDegrees))
                fov.fail("expected degrees from " + formatNumber(kMinFovDegrees) + " to " +
                         formatNumber(kMaxFovDegrees));
        }
        return camera;
    }

    RenderSettings render(const JsonFields& node, RenderSettings settings = {}) const {
        node.expectObject({"width", "height", "slices", "msaa", "intra_slab_order", "attenuation_correction",
                           "adaptive_tolerance", "slab_assignment", "fragment_budget", "preintegration",
                           "preintegration_substeps", "early_termination", "empty_space_skipping"});
        if (node.has("slab_assignment")) {
            JsonFields field = node.child("slab_assignment");
            if (!parseSlabAssignment(field.string(), settings.slabAssignment))
                field.fail("unknown assignment '" + field.string() + "' (expected buckets, naive, active-list or cpu-clip)");
        }
        if (node.has("fragment_budget")) settings.fragmentBudget = node.child("fragment_budget").integer(1, 64);
        if (node.has("adaptive_tolerance")) {
            settings.adaptiveTolerance = node.child("adaptive_tolerance").number();
            if (settings.adaptiveTolerance < 0) node.child("adaptive_tolerance").fail("expected a number of at least 0");
        }
        if (node.has("width")) settings.width = node.child("width").integer(1, kMaxImageSide);
        if (node.has("height")) settings.height = node.child("height").integer(1, kMaxImageSide);
        if (node.has("slices")) settings.slices = node.child("slices").integer(1, kMaxSlices);
        if (node.has("msaa")) {
            JsonFields msaa = node.child("msaa");
            settings.msaa = msaa.integer(1, 16);
            if (settings.msaa & (settings.msaa - 1)) msaa.fail("expected 1, 2, 4, 8 or 16");
        }
        if (node.has("attenuation_correction"))
            settings.attenuationCorrection = node.child("attenuation_correction").boolean();
        if (node.has("preintegration")) settings.preintegration = node.child("preintegration").boolean();
        if (node.has("preintegration_substeps"))
            settings.preintegrationSubsteps = node.child("preintegration_substeps").integer(1, kMaxPreintegrationSubsteps);
        if (node.has("early_termination")) settings.earlyTermination = node.child("early_termination").boolean();
        if (node.has("empty_space_skipping"))
            settings.emptySpaceSkipping = node.child("empty_space_skipping").boolean();
        if (node.has("intra_slab_order")) {
            JsonFields order = node.child("intra_slab_order");
            if (!parseIntraSlabOrder(order.string(), settings.intraSlabOrder))
                order.fail("unknown order '" + order.string() + "' (expected none, bsp, adaptive or per-pixel)");
        }
        std::string conflict = settingsConflict(settings);
        if (!conflict.empty()) node.fail(conflict);
        return settings;
    }

    Scene scene(const JsonFields& root) const {
        root.expectObject({"volumes", "meshes", "camera", "background", "render", "landmarks", "measurements",
                           "clearances", "scalpel_paths"});
        Scene scene;
        if (root.has("volumes")) {
            JsonFields list = root.child("volumes");
            if (list.arraySize() > kMaxVolumes)
                list.fail("expected at most " + std::to_string(kMaxVolumes) + " volumes (every renderer's limit), got " +
                          std::to_string(list.arraySize()));
            for (size_t i = 0; i < list.arraySize(); ++i) scene.volumes.push_back(volume(list.element(i), i, scene.warnings));
        }
        if (root.has("meshes")) {
            JsonFields list = root.child("meshes");
            for (size_t i = 0; i < list.arraySize(); ++i) scene.meshes.push_back(mesh(list.element(i), i));
        }
        scene.camera = camera(root.child("camera"), scene);
        if (root.has("background")) {
            JsonFields background = root.child("background");
            scene.background = background.vec3();
            for (int i = 0; i < 3; ++i)
                if (scene.background[i] < 0 || scene.background[i] > 1)
                    background.element(i).fail("expected a number from 0 to 1");
        }
        if (root.has("render")) scene.render = render(root.child("render"));
        objectIds(root, scene);
        readPlanningSetups(root, scene);
        readPlanObjects(root, scene);  // after the ids: landmarks refer to meshes
        return scene;
    }

    // The ids the file gives, unique across volumes and meshes; the others after them.
    void objectIds(const JsonFields& root, Scene& scene) const {
        std::map<ObjectId, std::string> owners;
        auto claim = [&](ObjectId id, const char* list, size_t index) {
            if (id == kNoObjectId) return;
            std::string owner = std::string(list) + "[" + std::to_string(index) + "]";
            auto [existing, fresh] = owners.emplace(id, owner);
            if (!fresh)
                root.child(list).element(index).child("id").fail("id " + std::to_string(id) +
                                                                 " is already used by " + existing->second);
        };
        for (size_t i = 0; i < scene.volumes.size(); ++i) claim(scene.volumes[i].id, "volumes", i);
        for (size_t i = 0; i < scene.meshes.size(); ++i) claim(scene.meshes[i].id, "meshes", i);
        assignObjectIds(scene);
    }
};

}  // namespace

Scene parseSceneText(const std::string& text, const std::string& label,
                     const std::string& baseDirectory) {
    nlohmann::json root = parseJsonText(text, label);
    SceneReader reader{label, baseDirectory};
    return reader.scene(JsonFields(root, "", label));
}

glm::dmat4 readTransform(const JsonFields& node) { return SceneReader{}.transform(node); }
TransferFunction readTransferFunction(const JsonFields& node) { return SceneReader{}.transferFunction(node); }
// Without a scene to measure against, the orthographic reach check is left to the caller.
Camera readCamera(const JsonFields& node) { return SceneReader{}.camera(node, Scene{}); }
RenderSettings readRenderSettings(const JsonFields& node, const RenderSettings& base) {
    return SceneReader{}.render(node, base);
}

Scene loadSceneFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the scene file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parseSceneText(buffer.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace dovetail
