// Volume readers on real test data from Debian packages (python3-pydicom,
// python3-nibabel; ./run installs them) and on files the tests write. Expected
// values are what the data's own headers say (read with nibabel and pydicom).
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "io/input_error.h"
#include "io/volume_file.h"

using namespace dovetail;
namespace fs = std::filesystem;

namespace {

const fs::path kPydicom = "/usr/lib/python3/dist-packages/pydicom/data/test_files";
const fs::path kNibabel = "/usr/lib/python3/dist-packages/nibabel/tests/data";

#define REQUIRE_DATA(path) \
    if (!fs::exists(path)) GTEST_SKIP() << path << " is not installed (./run installs it)"

glm::dvec3 spacingOf(const Volume& v) {
    return {glm::length(glm::dvec3(v.indexToLocal[0])), glm::length(glm::dvec3(v.indexToLocal[1])),
            glm::length(glm::dvec3(v.indexToLocal[2]))};
}

void expectNearVector(const glm::dvec3& got, const glm::dvec3& expected, double tolerance) {
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(got[a], expected[a], tolerance) << "axis " << a;
}

fs::path scratch(const std::string& name) {
    fs::path folder = fs::temp_directory_path() / ("dovetail_io_" + std::to_string(::getpid())) / name;
    fs::create_directories(folder);
    return folder;
}

}  // namespace

TEST(Dicom, CtSmallInHounsfieldUnitsWithItsGeometry) {
    REQUIRE_DATA(kPydicom / "CT_small.dcm");
    VolumeReadResult r = readVolumeFile((kPydicom / "CT_small.dcm").string());
    const Volume& v = r.volume;
    EXPECT_EQ(r.format, "dicom");
    EXPECT_EQ(v.dims, glm::ivec3(128, 128, 1));
    EXPECT_EQ(v.voxels.type(), ScalarType::Int16);  // rescaled, still int16
    EXPECT_EQ(v.modality, "CT");
    expectNearVector(spacingOf(v), {0.661468, 0.661468, 5.0}, 1e-6);   // PixelSpacing, SliceThickness
    expectNearVector(glm::dvec3(v.indexToLocal[3]), {-158.135803, -179.035797, -75.699997}, 1e-6);  // IPP
    // RescaleIntercept -1024 applied: stored 128 is -896 HU, the smallest value.
    EXPECT_NEAR(v.scalarRange().x, -896.0, 1e-9);
}

TEST(Dicom, EveryLosslessTransferSyntaxDecodesToTheSameVoxels) {
    REQUIRE_DATA(kPydicom / "MR_small.dcm");
    Volume reference = readVolumeFile((kPydicom / "MR_small.dcm").string()).volume;
    for (const char* name : {"MR_small_implicit.dcm", "MR_small_bigendian.dcm", "MR_small_expb.dcm",
                             "MR_small_RLE.dcm", "MR_small_jpeg_ls_lossless.dcm", "MR_small_jp2klossless.dcm"}) {
        Volume v = readVolumeFile((kPydicom / name).string()).volume;
        ASSERT_EQ(v.dims, reference.dims) << name;
        ASSERT_EQ(v.voxels.byteCount(), reference.voxels.byteCount()) << name;
        EXPECT_EQ(std::memcmp(v.voxels.bytes(), reference.voxels.bytes(), v.voxels.byteCount()), 0) << name;
        expectNearVector(spacingOf(v), spacingOf(reference), 1e-9);
    }
}

TEST(Dicom, DeflatedAndJpegSyntaxesDecode) {
    REQUIRE_DATA(kPydicom / "image_dfl.dcm");
    for (const char* name : {"image_dfl.dcm", "JPEG-lossy.dcm", "JPGExtended.dcm", "JPEG2000.dcm"}) {
        VolumeReadResult r = readVolumeFile((kPydicom / name).string());
        EXPECT_GT(r.volume.voxels.count(), 0u) << name;
        EXPECT_GT(r.volume.scalarRange().y, r.volume.scalarRange().x) << name;
    }
}

TEST(Dicom, TruncatedPixelDataIsRejected) {
    REQUIRE_DATA(kPydicom / "MR_truncated.dcm");
    try {
        readVolumeFile((kPydicom / "MR_truncated.dcm").string());
        FAIL() << "accepted a truncated file";
    } catch (const InputError& error) {
        EXPECT_EQ(error.field(), "PixelData");
        EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos);
    }
}

TEST(Dicom, SeveralSeriesAreListedAndChosenByIndexOrUid) {
    REQUIRE_DATA(kPydicom / "dicomdirtests");
    std::string folder = (kPydicom / "dicomdirtests").string();
    try {
        readVolumeFile(folder);
        FAIL() << "read a folder of 13 series without a choice";
    } catch (const InputError& error) {
        EXPECT_EQ(error.field(), "series");
        EXPECT_NE(std::string(error.what()).find("[12]"), std::string::npos);
    }
    VolumeReadOptions options;
    options.series = "5";  // CT "SmartScore - Gated 0.5 sec", 5 slices
    VolumeReadResult byIndex = readVolumeFile(folder, options);
    EXPECT_EQ(byIndex.series.size(), 13u);
    EXPECT_EQ(byIndex.volume.dims.z, 5);
    options.series = byIndex.series[5].uid;
    VolumeReadResult byUid = readVolumeFile(folder, options);
    EXPECT_EQ(byUid.volume.dims, byIndex.volume.dims);
    // Sorted by position along the normal: the slice step points along it.
    glm::dvec3 step(byUid.volume.indexToLocal[2]);
    glm::dvec3 normal = glm::cross(glm::dvec3(byUid.volume.indexToLocal[0]), glm::dvec3(byUid.volume.indexToLocal[1]));
    EXPECT_GT(glm::dot(step, normal), 0.0);
    // The malformed DICOMDIR-nooffset (GDCM aborts on it) is left out, not fatal.
    bool reported = false;
    for (const std::string& w : byUid.warnings) reported = reported || w.find("DICOMDIR-nooffset") != std::string::npos;
    EXPECT_TRUE(reported);
}

TEST(Dicom, SeriesSortedByPositionNotByFileName) {
    REQUIRE_DATA(kPydicom / "dicomdirtests");
    // Copy a 4-slice CT series (Routine Brain) under names that reverse its order.
    fs::path folder = scratch("shuffled");
    int n = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kPydicom / "dicomdirtests"))
        if (entry.is_regular_file() && entry.path().string().find("77654033/CT2") != std::string::npos)
            fs::copy_file(entry.path(), folder / ("z" + std::to_string(97 - 13 * n++) + ".dcm"),
                          fs::copy_options::overwrite_existing);
    if (n == 0) GTEST_SKIP() << "series layout differs";
    VolumeReadResult shuffled = readVolumeFile(folder.string());
    ASSERT_EQ(shuffled.series.size(), 1u);
    VolumeReadOptions options;
    options.series = shuffled.series[0].uid;
    VolumeReadResult original = readVolumeFile((kPydicom / "dicomdirtests").string(), options);
    ASSERT_EQ(shuffled.volume.dims, original.volume.dims);
    EXPECT_EQ(shuffled.volume.dims.z, 4);
    EXPECT_EQ(std::memcmp(shuffled.volume.voxels.bytes(), original.volume.voxels.bytes(), original.volume.voxels.byteCount()), 0);
    expectNearVector(glm::dvec3(shuffled.volume.indexToLocal[3]), glm::dvec3(original.volume.indexToLocal[3]), 1e-9);
}

TEST(Nifti, AffineFromSformInPatientCoordinates) {
    REQUIRE_DATA(kNibabel / "anatomical.nii");
    VolumeReadResult r = readVolumeFile((kNibabel / "anatomical.nii").string());
    const Volume& v = r.volume;
    EXPECT_EQ(r.format, "nifti");
    EXPECT_EQ(v.dims, glm::ivec3(33, 41, 25));
    EXPECT_EQ(v.voxels.type(), ScalarType::Int16);  // big-endian on disk, native here
    // nibabel: affine [[-2,0,0,32],[0,2,0,-40],[0,0,2,-16]] in RAS; LPS negates x and y.
    expectNearVector(glm::dvec3(v.indexToLocal[0]), {2, 0, 0}, 1e-9);
    expectNearVector(glm::dvec3(v.indexToLocal[1]), {0, -2, 0}, 1e-9);
    expectNearVector(glm::dvec3(v.indexToLocal[2]), {0, 0, 2}, 1e-9);
    expectNearVector(glm::dvec3(v.indexToLocal[3]), {-32, 40, -16}, 1e-9);
}

TEST(Nifti, CompressedFourDimensionalTakesTheFirstVolume) {
    REQUIRE_DATA(kNibabel / "example4d.nii.gz");
    VolumeReadResult r = readVolumeFile((kNibabel / "example4d.nii.gz").string());
    EXPECT_EQ(r.volume.dims, glm::ivec3(128, 96, 24));
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings[0].find("first volume"), std::string::npos);
    expectNearVector(spacingOf(r.volume), {2.0, 2.0, 2.2}, 1e-5);  // pixdim
    EXPECT_NEAR(r.volume.indexToLocal[3].x, -117.855103, 1e-4);  // RAS 117.855 becomes LPS -117.855
}

// NIfTI-2 (64-bit dims, double affine): nibabel's example, 32x20x12x2 int16,
// sform (code 1) [[-2, 6.7e-19, 9.1e-18, 117.8551025391],
// [-6.7e-19, 1.973711490631, -0.3555282354355, -35.72294235229],
// [8.3e-18, 0.323207616806, 2.171081781387, -7.248798370361]] in RAS.
TEST(Nifti, Nifti2IsReadWithItsAffine) {
    REQUIRE_DATA(kNibabel / "example_nifti2.nii.gz");
    VolumeReadResult r = readVolumeFile((kNibabel / "example_nifti2.nii.gz").string());
    EXPECT_EQ(r.format, "nifti");
    EXPECT_EQ(r.volume.dims, glm::ivec3(32, 20, 12));
    EXPECT_EQ(r.volume.voxels.type(), ScalarType::Int16);
    EXPECT_EQ(r.volume.voxel(1, 2, 3), 367);  // nibabel: data[1, 2, 3, 0]
    EXPECT_EQ(r.volume.voxel(31, 19, 11), 484);
    // LPS negates the first two rows; nibabel prints the double sform to 1e-12.
    expectNearVector(glm::dvec3(r.volume.indexToLocal[0]), {2, 6.714715653594e-19, 8.255480888961e-18}, 1e-9);
    expectNearVector(glm::dvec3(r.volume.indexToLocal[1]), {-6.714715653594e-19, -1.973711490631, 0.323207616806}, 1e-9);
    expectNearVector(glm::dvec3(r.volume.indexToLocal[2]), {-9.081024511082e-18, 0.3555282354355, 2.171081781387}, 1e-9);
    expectNearVector(glm::dvec3(r.volume.indexToLocal[3]), {-117.8551025391, 35.72294235229, -7.248798370361}, 1e-9);
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings[0].find("first volume of 2"), std::string::npos);
    // Uncompressed, it is told by its own magic ("n+2" after the header size).
    fs::path plain = scratch("nifti2") / "example_nifti2.nii";
    std::string command = "gzip -dc " + (kNibabel / "example_nifti2.nii.gz").string() + " > " + plain.string();
    ASSERT_EQ(std::system(command.c_str()), 0);
    VolumeReadResult uncompressed = readVolumeFile(plain.string());
    EXPECT_EQ(uncompressed.volume.dims, r.volume.dims);
    EXPECT_EQ(uncompressed.volume.indexToLocal, r.volume.indexToLocal);
}

TEST(VolumeFile, MghIsNamedNotCalledACorruptNifti) {
    REQUIRE_DATA(kNibabel / "test.mgz");
    try {
        readVolumeFile((kNibabel / "test.mgz").string());
        FAIL() << "read an MGH file";
    } catch (const InputError& error) {
        std::string message = error.what();
        EXPECT_NE(message.find("FreeSurfer MGH"), std::string::npos) << message;
        EXPECT_NE(message.find("not supported"), std::string::npos) << message;
        EXPECT_EQ(message.find("NIfTI-1 file"), std::string::npos) << message;
    }
}

TEST(RawVolume, SidecarDescribesTypeSpacingAndByteOrder) {
    fs::path folder = scratch("raw");
    std::vector<uint8_t> bytes;
    for (int i = 0; i < 2 * 3 * 4; ++i) {
        int16_t v = static_cast<int16_t>(i * 100 - 1000);
        bytes.push_back(static_cast<uint8_t>(v >> 8));  // big endian
        bytes.push_back(static_cast<uint8_t>(v & 0xff));
    }
    std::ofstream(folder / "ct.raw", std::ios::binary).write(reinterpret_cast<char*>(bytes.data()), bytes.size());
    std::ofstream(folder / "ct.json") << R"({"raw": "ct.raw", "dims": [2, 3, 4], "type": "int16",
        "spacing": [0.5, 0.6, 2.5], "endianness": "big", "modality": "CT"})";
    VolumeReadResult r = readVolumeFile((folder / "ct.json").string());
    EXPECT_EQ(r.format, "raw");
    EXPECT_EQ(r.volume.voxels.type(), ScalarType::Int16);
    EXPECT_EQ(r.volume.voxel(1, 2, 3), 23 * 100 - 1000);
    expectNearVector(spacingOf(r.volume), {0.5, 0.6, 2.5}, 1e-12);
    std::ofstream(folder / "short.json") << R"({"raw": "ct.raw", "dims": [20, 3, 4], "type": "int16"})";
    EXPECT_THROW(readVolumeFile((folder / "short.json").string()), InputError);
    std::ofstream(folder / "absurd.json") << R"({"raw": "ct.raw", "dims": [1000000, 1000000, 1000000], "type": "int16"})";
    try {
        readVolumeFile((folder / "absurd.json").string());
        FAIL();
    } catch (const InputError& error) {
        EXPECT_EQ(error.field(), "dims");
    }
}

TEST(ImageStack, NaturalNameOrderAndSixteenBits) {
    fs::path folder = scratch("stack");
    for (int k : {1, 2, 10}) {
        cv::Mat slice(4, 5, CV_16U, cv::Scalar(k * 1000));
        cv::imwrite((folder / ("slice" + std::to_string(k) + ".png")).string(), slice);
    }
    VolumeReadOptions options;
    options.spacing = glm::dvec3(0.8, 0.8, 3.0);
    VolumeReadResult r = readVolumeFile(folder.string(), options);
    EXPECT_EQ(r.format, "image stack");
    EXPECT_EQ(r.volume.dims, glm::ivec3(5, 4, 3));
    EXPECT_EQ(r.volume.voxels.type(), ScalarType::UInt16);
    EXPECT_EQ(r.volume.voxel(0, 0, 1), 2000);   // slice2 before slice10
    EXPECT_EQ(r.volume.voxel(0, 0, 2), 10000);
    expectNearVector(spacingOf(r.volume), {0.8, 0.8, 3.0}, 1e-12);
}

TEST(Invesalius, ProjectMatrixShapeAndSpacing) {
    fs::path folder = scratch("inv3");
    fs::path project = folder / "project";
    fs::create_directories(project);
    std::ofstream(project / "main.plist") << R"(<?xml version="1.0" encoding="UTF-8"?>
<plist version="1.0"><dict>
<key>matrix</key><dict><key>dtype</key><string>int16</string><key>filename</key><string>matrix.dat</string>
<key>shape</key><array><integer>3</integer><integer>2</integer><integer>4</integer></array></dict>
<key>modality</key><string>CT</string>
<key>spacing</key><array><real>0.5</real><real>0.5</real><real>1.5</real></array>
<key>window_level</key><real>40.0</real><key>window_width</key><real>400.0</real>
</dict></plist>)";
    std::vector<int16_t> matrix(3 * 2 * 4);
    for (size_t i = 0; i < matrix.size(); ++i) matrix[i] = static_cast<int16_t>(i - 10);
    std::ofstream(project / "matrix.dat", std::ios::binary).write(reinterpret_cast<char*>(matrix.data()), matrix.size() * 2);
    std::string command = "tar czf " + (folder / "p.inv3").string() + " -C " + folder.string() + " project";
    ASSERT_EQ(std::system(command.c_str()), 0);
    VolumeReadResult r = readVolumeFile((folder / "p.inv3").string());
    EXPECT_EQ(r.format, "invesalius");
    EXPECT_EQ(r.volume.dims, glm::ivec3(4, 2, 3));  // numpy shape (z, y, x)
    EXPECT_EQ(r.volume.voxel(3, 1, 2), (2 * 2 + 1) * 4 + 3 - 10);
    EXPECT_EQ(r.volume.modality, "CT");
    EXPECT_DOUBLE_EQ(r.volume.windowWidth, 400.0);
    expectNearVector(spacingOf(r.volume), {0.5, 0.5, 1.5}, 1e-12);
    // The project keeps no position: its box stays [0, dims * spacing] (scenes place it there).
    auto corners = r.volume.worldCorners();
    glm::dvec3 low(1e300), high(-1e300);
    for (const glm::dvec3& c : corners) {
        low = glm::min(low, c);
        high = glm::max(high, c);
    }
    expectNearVector(low, {0, 0, 0}, 1e-12);
    expectNearVector(high, {2.0, 1.0, 4.5}, 1e-12);
}

TEST(Invesalius, CraniumExampleLoads) {
    fs::path cranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
    REQUIRE_DATA(cranium);
    VolumeReadResult r = readVolumeFile(cranium.string());
    EXPECT_EQ(r.volume.dims, glm::ivec3(256, 256, 108));
    EXPECT_EQ(r.volume.voxels.type(), ScalarType::Int16);
    // main.plist: scalar_range [-1024, 3033]; air is -1024 HU.
    EXPECT_NEAR(r.volume.scalarRange().x, -1024, 1e-9);
    EXPECT_LE(r.volume.scalarRange().y, 3033);
    EXPECT_GT(r.volume.scalarRange().y, 1000);  // bone
}

TEST(VolumeFile, UnknownContentIsNamed) {
    fs::path folder = scratch("unknown");
    std::ofstream(folder / "notes.txt") << "not a volume";
    try {
        readVolumeFile((folder / "notes.txt").string());
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("notes.txt"), std::string::npos);
    }
    EXPECT_THROW(readVolumeFile((folder / "missing.nii").string()), InputError);
}

namespace {
// A 2 x 2 x 2 uint8 NIfTI-1 file with an sform (1 mm, code 1), little-endian,
// each header field at its nifti1.h offset; `damage` edits the header first.
void writeSmallNifti(const fs::path& path, const std::function<void(std::string&)>& damage) {
    std::string header(352, '\0');  // 348 bytes and the 4-byte extension flag
    auto put16 = [&](size_t at, int16_t value) { std::memcpy(&header[at], &value, 2); };
    auto putFloat = [&](size_t at, float value) { std::memcpy(&header[at], &value, 4); };
    int32_t size = 348;
    std::memcpy(&header[0], &size, 4);
    const int16_t dims[8] = {3, 2, 2, 2, 1, 1, 1, 1};
    for (int k = 0; k < 8; ++k) put16(40 + 2 * k, dims[k]);
    put16(70, 2);  // DT_UINT8
    put16(72, 8);  // bitpix
    for (int k = 0; k < 8; ++k) putFloat(76 + 4 * k, 1.0f);
    putFloat(108, 352.0f);  // vox_offset
    put16(254, 1);          // sform_code
    for (int row = 0; row < 3; ++row) putFloat(280 + 16 * row + 4 * row, 1.0f);
    std::memcpy(&header[344], "n+1\0", 4);
    damage(header);
    std::ofstream(path, std::ios::binary) << header << std::string(8, '\x07');
}

std::string niftiError(const fs::path& path) {
    try {
        readVolumeFile(path.string());
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}
}  // namespace

// What niftilib refuses with a bare "corrupt header" (or takes as written,
// NaN included) is named by its header field.
TEST(Nifti, BadHeaderFieldsAreNamed) {
    fs::path folder = scratch("nifti_header");
    fs::path file = folder / "small.nii";
    writeSmallNifti(file, [](std::string&) {});
    ASSERT_EQ(readVolumeFile(file.string()).volume.dims, glm::ivec3(2, 2, 2));  // undamaged, it reads
    auto put16 = [](size_t at, int16_t value) {
        return [=](std::string& header) { std::memcpy(&header[at], &value, 2); };
    };
    const std::pair<std::function<void(std::string&)>, std::string> cases[] = {
        {[](std::string& h) { int32_t s = 123; std::memcpy(&h[0], &s, 4); },
         "sizeof_hdr: is 123, expected 348 (NIfTI-1) or 540 (NIfTI-2)"},
        {[](std::string& h) { std::memcpy(&h[344], "xyz\0", 4); }, "magic: "},
        {put16(40, 9), "dim[0]: is 9, expected 1 to 7"},
        {put16(40, 0), "dim[0]: is 0, expected 1 to 7"},
        {put16(44, 0), "dim[2]: is 0, expected at least 1"},
        {put16(46, -3), "dim[3]: is -3, expected at least 1"},
        {put16(70, 77), "datatype: unknown code 77"},
        {[](std::string& h) { float nan = std::nanf(""); std::memcpy(&h[296 + 12], &nan, 4); },
         "srow_y: not a finite number"},
        // 200 bytes of header and the 8 of data.
        {[](std::string& h) { h.resize(200); }, "header: truncated: 208 bytes, a NIfTI-1 header is 348"},
    };
    for (const auto& [damage, expected] : cases) {
        writeSmallNifti(file, damage);
        std::string message = niftiError(file);
        EXPECT_EQ(message.rfind(file.string() + ": " + expected, 0), 0u) << "expected " << expected << "\ngot " << message;
    }
    // A big-endian header is read in its own byte order (nibabel's anatomical.nii is one).
    REQUIRE_DATA(kNibabel / "anatomical.nii");
    std::ifstream in(kNibabel / "anatomical.nii", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes[42] = 0, bytes[43] = 0;  // dim[1] = 0, big-endian
    fs::path bigEndian = folder / "anatomical_damaged.nii";
    std::ofstream(bigEndian, std::ios::binary) << bytes;
    std::string message = niftiError(bigEndian);
    EXPECT_EQ(message.rfind(bigEndian.string() + ": dim[1]: is 0, expected at least 1", 0), 0u) << message;
}
