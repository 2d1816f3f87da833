#include "app/make_samples_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>

#include <nlohmann/json.hpp>

#include "app/command_line.h"
#include "app/stats_output.h"
#include "io/input_error.h"
#include "io/stl_file.h"
#include "io/volume_file.h"
#include "io/whole_file.h"
#include "scene/sample_meshes.h"

namespace dovetail {
namespace {

// Tubes along smooth random curves through the middle of the MRI's grid, as
// uint8 (255 on the axis, falling to 0 at the wall), written as raw + sidecar
// with the MRI's own index-to-patient affine: registered by construction.
void writeVessels(const Volume& mri, const std::filesystem::path& folder) {
    const glm::ivec3 dims = mri.dims;
    std::vector<uint8_t> voxels(static_cast<size_t>(dims.x) * dims.y * dims.z, 0);
    glm::dvec3 spacing(glm::length(glm::dvec3(mri.indexToLocal[0])), glm::length(glm::dvec3(mri.indexToLocal[1])),
                       glm::length(glm::dvec3(mri.indexToLocal[2])));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    glm::dvec3 centre = glm::dvec3(dims) * 0.5;
    for (int tube = 0; tube < 7; ++tube) {
        double radius = 1.2 + 1.6 * unit(random);  // mm
        glm::dvec3 a(unit(random), unit(random), unit(random)), phase(unit(random) * 6, unit(random) * 6, unit(random) * 6);
        glm::dvec3 reach = glm::dvec3(dims) * glm::dvec3(0.28, 0.3, 0.25);
        for (double t = 0.0; t <= 1.0; t += 0.0008) {
            glm::dvec3 p = centre + reach * glm::dvec3(std::sin(6.0 * t * (0.6 + a.x) + phase.x),
                                                       std::sin(5.0 * t * (0.6 + a.y) + phase.y),
                                                       std::sin(4.0 * t * (0.6 + a.z) + phase.z));
            glm::ivec3 low = glm::max(glm::ivec3(glm::floor(p - radius / spacing)), glm::ivec3(0));
            glm::ivec3 high = glm::min(glm::ivec3(glm::ceil(p + radius / spacing)), dims - 1);
            for (int z = low.z; z <= high.z; ++z)
                for (int y = low.y; y <= high.y; ++y)
                    for (int x = low.x; x <= high.x; ++x) {
                        double d = glm::length((glm::dvec3(x, y, z) - p) * spacing);
                        if (d >= radius) continue;
                        uint8_t v = static_cast<uint8_t>(255.0 * (1.0 - d / radius));
                        uint8_t& voxel = voxels[(static_cast<size_t>(z) * dims.y + y) * dims.x + x];
                        voxel = std::max(voxel, v);
                    }
        }
    }
    writeWholeFile((folder / "vessels.raw").string(), std::string(voxels.begin(), voxels.end()), "vessels");
    std::vector<double> affine;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) affine.push_back(mri.indexToLocal[column][row]);
    nlohmann::json sidecar = {{"raw", "vessels.raw"}, {"dims", {dims.x, dims.y, dims.z}}, {"type", "uint8"},
                              {"affine", affine}, {"modality", "synthetic angiogram"}};
    writeTextFile((folder / "vessels.json").string(), sidecar.dump(2) + "\n");
}

}  // namespace

int runMakeSamplesCommand(const std::vector<std::string>& arguments) {
    try {
        CommandLine line = CommandLine::parse(arguments, {"--mri"}, {});
        if (line.positionals.size() > 1) throw UsageError("expected at most one folder");
        std::filesystem::path folder = line.positionals.empty() ? "sample_data/generated" : line.positionals[0];
        // The inputs are read and the folder made ready before anything is written.
        std::optional<Volume> mri;
        if (auto path = line.value("--mri")) mri = readVolumeFile(*path).volume;
        std::error_code error;
        std::filesystem::create_directories(folder, error);
        if (error) throw UsageError(folder.string() + ": cannot create the folder (" + error.message() + ")");
        std::string reason = unwritablePathReason((folder / "cranial_plate.stl").string());
        if (!reason.empty()) throw UsageError(folder.string() + ": " + reason);
        struct Written {
            const char* name;
            Mesh mesh;
        };
        for (const Written& w : {Written{"cranial_plate.stl", cranialPlate()}, Written{"scalpel.stl", scalpel()},
                                 Written{"glass_container.stl", glassContainer()}, Written{"liquid.stl", containerLiquid()}}) {
            writeStlFile(w.mesh, (folder / w.name).string());
            std::cout << (folder / w.name).string() << ": " << w.mesh.triangleCount() << " triangles\n";
        }
        if (mri) {
            writeVessels(*mri, folder);
            std::cout << (folder / "vessels.json").string() << ": vessels on the grid of " << *line.value("--mri")
                      << "\n";
        }
    } catch (const UsageError& error) {
        std::cerr << "dovetail make-samples: " << error.what()
                  << "\nusage: dovetail make-samples [FOLDER] [--mri MRI.nii.gz]\n";
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail make-samples: " << error.what() << "\n";
        return 2;
    }
    return 0;
}

}  // namespace dovetail
