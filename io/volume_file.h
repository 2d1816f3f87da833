#pragma once
// Volume files to the in-memory Volume: voxels in their native type, the
// index-to-world affine in millimetres (DICOM patient coordinates, LPS),
// modality, rescale applied (CT in Hounsfield units), window and level.
// The reader is chosen by content, not by extension:
//   a folder of DICOM files (a series), a folder of images (a stack),
//   one DICOM file, NIfTI-1 (.nii, .nii.gz), an InVesalius 3 project (.inv3),
//   a multi-page TIFF, or a raw file's JSON sidecar.
// Throws InputError naming the file and the field.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/volume.h"

namespace dovetail {

struct VolumeReadOptions {
    // DICOM: a SeriesInstanceUID or an index into the list, then "/K" for its
    // K-th orientation where the series holds several ("4/1").
    std::string series;
    std::optional<glm::dvec3> spacing;   // image stacks: mm between pixel and slice centres
};

// Slices of one ImageOrientationPatient within a series: each orientation is
// a volume of its own (scouts at 90 degrees, radial projections are never stacked).
struct DicomOrientationSummary {
    std::string label;                      // "axial", "coronal", "sagittal" (the normal's main axis) or "unknown"
    glm::dvec3 row{1, 0, 0}, column{0, 1, 0};  // the IOP's direction cosines
    size_t files = 0;
};

struct DicomSeriesSummary {
    std::string uid, description, modality;
    size_t files = 0;
    std::vector<DicomOrientationSummary> orientations;  // in the order of the files' names
};

struct VolumeReadResult {
    Volume volume;
    std::string format;                        // "dicom", "nifti", ...
    std::vector<std::string> warnings;         // what was found and what was done about it
    std::vector<DicomSeriesSummary> series;    // DICOM folders: every series found
    // DICOM series: the farthest any slice's ImagePositionPatient lies from
    // the least-squares grid of the volume, in mm (0 for one slice).
    double sliceGridDeviation = 0.0;
};

// The largest volume a reader accepts before allocating: 2^30 voxels.
constexpr double kMaxFileVoxels = 1073741824.0;

VolumeReadResult readVolumeFile(const std::string& path, const VolumeReadOptions& options = {});

// The readers, for tests and for readVolumeFile.
VolumeReadResult readRawVolume(const std::string& sidecarPath);
VolumeReadResult readNiftiVolume(const std::string& path);
VolumeReadResult readDicomVolume(const std::string& path, const VolumeReadOptions& options);
VolumeReadResult readImageStack(const std::string& path, const VolumeReadOptions& options);
VolumeReadResult readInvesaliusProject(const std::string& path);

// Fails unless dims are positive and their product at most kMaxFileVoxels.
void checkDimensions(const std::string& path, const std::string& field, const glm::dvec3& dims);

}  // namespace dovetail
