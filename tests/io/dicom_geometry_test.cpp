// Where DICOM puts each voxel: every entry of the index-to-patient matrix and
// the spacing per axis, on files nobody here wrote (pydicom's and nibabel's
// test data; ./run installs both), expected values from the files' own
// headers (read with pydicom; nibabel's DICOM wrapper gives the same affine
// with its row and column axes in the other order). Then what must never be
// stacked (slices of several orientations, Siemens mosaics) and the slice
// step of a series whose positions are rounded.
#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "io/input_error.h"
#include "io/volume_file.h"
#include "tests/io/synthetic_dicom.h"

using namespace dovetail;
namespace fs = std::filesystem;

namespace {

const fs::path kPydicom = "/usr/lib/python3/dist-packages/pydicom/data/test_files";
const fs::path kNibabelDicom = "/usr/lib/python3/dist-packages/nibabel/nicom/tests/data";

#define REQUIRE_DATA(path) \
    if (!fs::exists(path)) GTEST_SKIP() << path << " is not installed (./run installs it)"

fs::path scratch(const std::string& name) {
    fs::path folder = fs::temp_directory_path() / ("dovetail_dicom_" + std::to_string(::getpid())) / name;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

// The columns of indexToLocal: the steps of the column index (x), of the row
// index (y) and of the slice index (z), and the centre of voxel 0, in mm.
void expectAffine(const Volume& v, const glm::dvec3& columnStep, const glm::dvec3& rowStep,
                  const glm::dvec3& sliceStep, const glm::dvec3& origin, double tolerance) {
    const glm::dvec3 expected[4] = {columnStep, rowStep, sliceStep, origin};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(v.indexToLocal[c][r], expected[c][r], tolerance) << "column " << c << ", row " << r;
    for (int c = 0; c < 4; ++c) EXPECT_EQ(v.indexToLocal[c][3], c == 3 ? 1.0 : 0.0);
}

std::string errorOf(const std::string& path, const std::string& series) {
    VolumeReadOptions options;
    options.series = series;
    try {
        readVolumeFile(path, options);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

}  // namespace

// 96 rows of 128 columns, oblique (tilted 5.8 degrees about x), no
// SeriesInstanceUID (anonymised away). PixelSpacing 1.125\1.125,
// SliceThickness 5, IOP [1, 2e-16, 0, -2e-16, 0.99488070921592, 0.10105629337167].
TEST(DicomGeometry, ObliqueSliceOfOtherWidthThanHeight) {
    REQUIRE_DATA(kNibabelDicom / "decimal_rescale.dcm");
    VolumeReadResult r = readVolumeFile((kNibabelDicom / "decimal_rescale.dcm").string());
    EXPECT_EQ(r.volume.dims, glm::ivec3(128, 96, 1));  // x: columns, y: rows
    const glm::dvec3 row(1, 2e-16, 0);
    const glm::dvec3 column = glm::normalize(glm::dvec3(-2e-16, 0.99488070921592, 0.10105629337167));
    // The IOP's digits are exact to 1e-14; 1e-9 mm leaves room for rounding only.
    expectAffine(r.volume, 1.125 * row, 1.125 * column, 5.0 * glm::cross(row, column),
                 {-116.06846237183, -97.901815286185, -43.233071336211}, 1e-9);
    // RescaleSlope 2, RescaleIntercept -4096 (a decimal string, "-4096.0").
    EXPECT_EQ(r.volume.modality, "MR");
}

// A MIP turned in plane: IOP [-0.6562269602827, 0.75456356696979, 0, 0, 0, -1],
// PixelSpacing 0.520833\0.520833, no SliceThickness (1 mm assumed for one slice).
TEST(DicomGeometry, SliceTurnedInPlane) {
    REQUIRE_DATA(kNibabelDicom / "slicethickness_empty_string.dcm");
    VolumeReadResult r = readVolumeFile((kNibabelDicom / "slicethickness_empty_string.dcm").string());
    EXPECT_EQ(r.volume.dims, glm::ivec3(384, 384, 1));
    const glm::dvec3 row = glm::normalize(glm::dvec3(-0.6562269602827, 0.75456356696979, 0));
    const glm::dvec3 column(0, 0, -1);
    expectAffine(r.volume, 0.520833 * row, 0.520833 * column, glm::cross(row, column),
                 {65.568803828769, -75.510173652186, -6.4e-05}, 1e-9);
}

// A CT scout with other spacings between rows (0.545455) and between columns
// (0.596847): IOP [0, -1, 0, 0, 0, -1], IPP [0, 265, 50], SliceThickness 650.181824.
TEST(DicomGeometry, PixelSpacingIsRowsThenColumns) {
    fs::path scout = kPydicom / "dicomdirtests/98892001/CT2N/6293";
    REQUIRE_DATA(scout);
    VolumeReadResult r = readVolumeFile(scout.string());
    EXPECT_EQ(r.volume.dims, glm::ivec3(16, 16, 1));
    expectAffine(r.volume, {0, -0.596847, 0}, {0, 0, -0.545455}, {650.181824, 0, 0}, {0, 265, 50}, 1e-9);
}

// The two scouts of that CT, at 90 degrees (sagittal and coronal), are one
// series: listed as two orientations, read one at a time, never stacked.
TEST(DicomOrientations, ScoutsAtNinetyDegreesAreNeverStacked) {
    fs::path source = kPydicom / "dicomdirtests/98892001/CT2N";
    REQUIRE_DATA(source);
    fs::path folder = scratch("scouts");
    for (const char* name : {"6293", "6924"}) fs::copy_file(source / name, folder / name);
    std::string error = errorOf(folder.string(), "");
    EXPECT_NE(error.find("2 orientations"), std::string::npos) << error;
    EXPECT_NE(error.find("\"0/0\" (sagittal"), std::string::npos) << error;
    EXPECT_NE(error.find("\"0/1\" (coronal"), std::string::npos) << error;

    VolumeReadOptions options;
    options.series = "0/1";
    VolumeReadResult coronal = readVolumeFile(folder.string(), options);
    EXPECT_EQ(coronal.volume.dims, glm::ivec3(16, 16, 1));
    // 6924: IOP [1, 0, 0, 0, 0, -1], IPP [-265, 0, 50].
    expectAffine(coronal.volume, {0.596847, 0, 0}, {0, 0, -0.545455}, {0, 650.181824, 0}, {-265, 0, 50}, 1e-9);
    ASSERT_EQ(coronal.series.size(), 1u);
    ASSERT_EQ(coronal.series[0].orientations.size(), 2u);
    EXPECT_EQ(coronal.series[0].orientations[0].label, "sagittal");
    EXPECT_EQ(coronal.series[0].orientations[1].label, "coronal");
    EXPECT_EQ(coronal.series[0].orientations[1].files, 1u);
    options.series = "0/2";
    EXPECT_THROW(readVolumeFile(folder.string(), options), InputError);
}

// The same in the folder of 13 series: series 4 is those scouts, series 12
// seven radial MR projections (each turned about the vertical axis).
TEST(DicomOrientations, RadialProjectionsAreNeverStacked) {
    fs::path folder = kPydicom / "dicomdirtests";
    REQUIRE_DATA(folder);
    std::string scouts = errorOf(folder.string(), "4");
    EXPECT_NE(scouts.find("2 orientations"), std::string::npos) << scouts;
    std::string radial = errorOf(folder.string(), "12");
    EXPECT_NE(radial.find("7 orientations"), std::string::npos) << radial;
    EXPECT_NE(radial.find("\"12/6\""), std::string::npos) << radial;
    VolumeReadOptions options;
    options.series = "12/0";
    VolumeReadResult one = readVolumeFile(folder.string(), options);
    EXPECT_EQ(one.volume.dims, glm::ivec3(16, 16, 1));
    EXPECT_EQ(one.series.size(), 13u);  // the series list keeps its indices
}

// 20 slices of an oblique series, 7 mm apart along the normal, their
// positions written to 0.1 mm as some scanners do: the gaps read 6.93 to
// 7.06 mm and their median 6.97, which puts the last slice 0.50 mm off.
TEST(DicomSpacing, RoundedPositionsAreFittedByLeastSquares) {
    fs::path folder = scratch("rounded");
    const double step = 7.0, pi = std::acos(-1.0);
    const double a = 23.0 * pi / 180.0, b = 11.0 * pi / 180.0;  // turned 23 degrees about x, then 11 about z
    const glm::dvec3 row(std::cos(b), std::sin(b), 0.0);
    const glm::dvec3 column(-std::sin(b) * std::cos(a), std::cos(b) * std::cos(a), std::sin(a));
    const glm::dvec3 normal = glm::cross(row, column), origin(-120.37, -99.95, -40.53);
    const int count = 20;
    for (int k = 0; k < count; ++k) {
        synthetic::SyntheticSlice slice;
        slice.row = row;
        slice.column = column;
        slice.position = origin + double(k) * step * normal;
        slice.positionDecimals = 1;
        slice.instance = k + 1;
        slice.instanceUid = "1.2.826.0.1.3680043.10.543.2." + std::to_string(k + 1);
        synthetic::writeSyntheticDicom((folder / ("slice" + std::to_string(k) + ".dcm")).string(), slice);
    }
    VolumeReadResult r = readVolumeFile(folder.string());
    ASSERT_EQ(r.volume.dims.z, count);
    // Rounding moves each position by at most delta = 0.05 sqrt(3) mm. The
    // least-squares slope then errs by at most delta sum|k - mean| / sum (k - mean)^2
    // = delta * 100 / 665 per slice, and the fitted centre by delta: so no
    // slice of the grid lies farther than delta (1 + 9.5 * 100 / 665) = 0.21 mm
    // from where the slice truly is.
    const double delta = 0.05 * std::sqrt(3.0), slopeBound = delta * 100.0 / 665.0;
    glm::dvec3 fittedStep(r.volume.indexToLocal[2]);
    EXPECT_NEAR(glm::length(fittedStep), step, slopeBound);
    double farthest = 0.0;
    for (int k = 0; k < count; ++k) {
        glm::dvec3 grid(r.volume.indexToLocal * glm::dvec4(0, 0, k, 1));
        double miss = glm::length(grid - (origin + double(k) * step * normal));
        EXPECT_LE(miss, delta * (1.0 + 9.5 * 100.0 / 665.0)) << "slice " << k;
        // The written (rounded) position, as the reader saw it.
        glm::dvec3 written = glm::round((origin + double(k) * step * normal) * 10.0) / 10.0;
        farthest = std::max(farthest, glm::length(grid - written));
    }
    // The largest deviation of a slice from the fitted grid is reported.
    EXPECT_NEAR(r.sliceGridDeviation, farthest, 1e-6);
    EXPECT_GT(r.sliceGridDeviation, 0.0);
}

// Siemens stores a whole EPI volume as tiles of one image (a mosaic): 0.dcm
// holds 48 slices in a 256x256 frame (NumberOfImagesInMosaic, 0019,100A);
// csa_slice_norm.dcm says MOSAIC in its ImageType only.
TEST(DicomMosaic, SiemensMosaicIsRefusedNotReadAsOneSlice) {
    REQUIRE_DATA(kNibabelDicom / "0.dcm");
    std::string tagged = errorOf((kNibabelDicom / "0.dcm").string(), "");
    EXPECT_NE(tagged.find("mosaic"), std::string::npos) << tagged;
    EXPECT_NE(tagged.find("48 images"), std::string::npos) << tagged;
    std::string typed = errorOf((kNibabelDicom / "csa_slice_norm.dcm").string(), "");
    EXPECT_NE(typed.find("mosaic"), std::string::npos) << typed;
    EXPECT_NE(typed.find("ImageType"), std::string::npos) << typed;
}

// A series with a slice missing (CT5N: 5 slices 2.5 mm apart, the middle one
// left out): the gap is reported and the fit still finds the 2.5 mm step,
// the missing slice's index skipped, with the slices on their grid.
TEST(DicomSpacing, MissingSliceKeepsTheStep) {
    fs::path source = kPydicom / "dicomdirtests/98892001/CT5N";
    REQUIRE_DATA(source);
    fs::path folder = scratch("gap");
    for (const char* name : {"2062", "2392", "3023", "3353"}) fs::copy_file(source / name, folder / name);
    VolumeReadResult r = readVolumeFile(folder.string());
    EXPECT_EQ(r.volume.dims.z, 4);
    // IPP z: -1.2375, 1.2625, (3.7625 missing), 6.2625, 8.7625; IOP axial.
    expectAffine(r.volume, {0.488281, 0, 0}, {0, 0.488281, 0}, {0, 0, 2.5}, {-72.199997, -143.0, -1.2375}, 1e-9);
    EXPECT_NEAR(r.sliceGridDeviation, 0.0, 1e-9);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings[0].find("missing slices: a gap of 5 mm after slice 1 (about 1 missing)"), std::string::npos)
        << r.warnings[0];
}
