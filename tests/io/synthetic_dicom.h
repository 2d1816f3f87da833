#pragma once
// Small DICOM files written by the tests (through GDCM) for the edge cases no
// public file shows: rounded positions of an oblique series, say. Explicit VR
// little endian, 16-bit signed CT pixels.
#include <string>

#include <glm/glm.hpp>

namespace dovetail::synthetic {

struct SyntheticSlice {
    std::string seriesUid = "1.2.826.0.1.3680043.10.543.1";
    std::string instanceUid = "1.2.826.0.1.3680043.10.543.1.1";
    std::string imageType = "ORIGINAL\\PRIMARY\\AXIAL";
    glm::dvec3 position{0.0}, row{1, 0, 0}, column{0, 1, 0};
    glm::dvec2 pixelSpacing{1.0};  // between rows, between columns (DICOM's order)
    int rows = 4, columns = 4, instance = 1;
    int imagesInMosaic = 0;        // written as Siemens' (0019,100A) when above 0
    int positionDecimals = 6;      // ImagePositionPatient is written rounded to these
    short value = 0;               // every pixel
};

// Writes one slice; fails the calling test (ADD_FAILURE) when GDCM cannot.
void writeSyntheticDicom(const std::string& path, const SyntheticSlice& slice);

}  // namespace dovetail::synthetic
