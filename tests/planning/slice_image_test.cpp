// Slice views checked on anatomy (the InVesalius head CT and the ch2 MRI:
// where the nose and the vertex appear in each image) and on phantoms whose
// marker voxel sits at a known patient position, so the display convention
// (radiological: patient left on the image right in the axial and coronal
// views, anterior up in the axial, anterior on the left in the sagittal) is
// checked against the patient, not against the code's own formulas.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "io/volume_file.h"
#include "planning/slice_image.h"

using namespace dovetail;
namespace fs = std::filesystem;

namespace {

const fs::path kCranium = fs::path(DOVETAIL_SOURCE) / "sample_data/generated/Cranium.inv3";
const fs::path kCh2 = fs::path(DOVETAIL_SOURCE) / "sample_data/generated/ch2.nii.gz";

#define REQUIRE_DATA(path) \
    if (!fs::exists(path)) GTEST_SKIP() << path << " is missing (./run links it into sample_data/generated)"

// Pixels whose sample is above `threshold`: the window's edge at the threshold.
struct TissueMask {
    int width = 0, height = 0;
    std::vector<bool> tissue;
    bool at(int x, int y) const { return tissue[size_t(y) * width + x]; }
};

TissueMask tissueMask(const Volume& volume, const SliceFrame& frame, double threshold) {
    SliceShading edge;
    edge.windowCenter = threshold;
    edge.windowWidth = 1e-6;
    Image image = sliceImage(volume, frame, edge);
    TissueMask mask{image.width, image.height, std::vector<bool>(image.pixels.size())};
    for (size_t i = 0; i < image.pixels.size(); ++i) mask.tissue[i] = image.pixels[i].a > 0 && image.pixels[i].r > 0.5f;
    return mask;
}

// Along the image's rows (`alongRows`) or columns: the extent, in mm, of the
// tissue within `depth` mm of its first line and of its last line, and how
// many tissue pixels those bands hold.
struct Ends {
    bool found = false;
    double firstExtent = 0, lastExtent = 0;
    size_t firstCount = 0, lastCount = 0;
};

Ends tissueEnds(const TissueMask& mask, double millimetresPerPixel, bool alongRows, double depth) {
    const int lines = alongRows ? mask.height : mask.width, across = alongRows ? mask.width : mask.height;
    auto tissue = [&](int line, int i) { return alongRows ? mask.at(i, line) : mask.at(line, i); };
    int first = -1, last = -1;
    for (int line = 0; line < lines; ++line)
        for (int i = 0; i < across; ++i)
            if (tissue(line, i)) {
                if (first < 0) first = line;
                last = line;
            }
    Ends ends;
    if (first < 0) return ends;
    ends.found = true;
    const int band = int(std::lround(depth / millimetresPerPixel));
    auto measure = [&](int from, int to, double& extent, size_t& count) {
        int low = across, high = -1;
        for (int line = std::max(from, 0); line <= std::min(to, lines - 1); ++line)
            for (int i = 0; i < across; ++i)
                if (tissue(line, i)) {
                    low = std::min(low, i);
                    high = std::max(high, i);
                    ++count;
                }
        extent = high >= low ? (high - low + 1) * millimetresPerPixel : 0.0;
    };
    measure(first, first + band, ends.firstExtent, ends.firstCount);
    measure(last - band, last, ends.lastExtent, ends.lastCount);
    return ends;
}

// As tests/io/anatomy_test.cpp: 10 mm inside its tip the nose is under 35 mm
// wide (an adult nose is about 35 mm at its base, narrower above); 10 mm
// inside the back of the head the skull (radius 80 mm or more) is
// 2 sqrt(2 * 80 * 10 - 10^2) = 77 mm wide, over 60, a head rest wider still.
constexpr double kDepth = 10.0, kNoseWidth = 35.0, kBackWidth = 60.0;

struct NoseCount {
    int first = 0, last = 0;  // slices with the nose at the image's first (top or left) end, at its last
    std::optional<glm::dvec3> tip;  // a nose at the first end: its world point
};

// The middle of the first line of tissue along the rows.
glm::dvec2 firstTissuePixel(const TissueMask& mask) {
    for (int y = 0; y < mask.height; ++y) {
        int low = mask.width, high = -1;
        for (int x = 0; x < mask.width; ++x)
            if (mask.at(x, y)) low = std::min(low, x), high = std::max(high, x);
        if (high >= 0) return {0.5 * (low + high) + 0.5, y + 0.5};
    }
    return {-1, -1};
}

// Slices of `orientation` through points stepped along the view's normal.
NoseCount countNoses(const Volume& volume, SliceOrientation orientation, double threshold, bool alongRows,
                     double from, double to, double step) {
    const SliceAxes axes = patientSliceAxes(orientation, volume.transform);
    const glm::dvec3 centre = volumeCentre(volume);
    NoseCount count;
    for (double offset = from; offset <= to; offset += step) {
        SliceFrame frame = sliceFrame(axes, centre + offset * axes.normal(), centre, volumeDiagonal(volume), 256, 256);
        Ends ends = tissueEnds(tissueMask(volume, frame, threshold), frame.millimetresPerPixel, alongRows, kDepth);
        if (!ends.found) continue;
        bool noseFirst = ends.firstExtent < kNoseWidth && ends.lastExtent > kBackWidth;
        if (noseFirst && !count.tip && alongRows)
            count.tip = frame.world(firstTissuePixel(tissueMask(volume, frame, threshold)));
        count.first += noseFirst;
        count.last += ends.lastExtent < kNoseWidth && ends.firstExtent > kBackWidth;
    }
    return count;
}

// The vertex, the rounded top of the skull, holds under half the tissue of
// the band at the bottom of a sagittal or coronal slice through the head's
// centre, where the field of view cuts through the face, jaw or neck.
void expectVertexAtTheTop(const Volume& volume, SliceOrientation orientation, double threshold) {
    const SliceAxes axes = patientSliceAxes(orientation, volume.transform);
    const glm::dvec3 centre = volumeCentre(volume);
    SliceFrame frame = sliceFrame(axes, centre, centre, volumeDiagonal(volume), 256, 256);
    Ends rows = tissueEnds(tissueMask(volume, frame, threshold), frame.millimetresPerPixel, true, kDepth);
    ASSERT_TRUE(rows.found);
    EXPECT_LT(2 * rows.firstCount, rows.lastCount)
        << sliceOrientationName(orientation) << ": the narrow end of the head is not at the image's top";
}

void expectFaceWhereTheConventionPutsIt(const Volume& volume, double threshold) {
    // Axial slices every 3 mm through the whole head: the nose at the top.
    const double half = 0.5 * volumeDiagonal(volume);
    NoseCount axial = countNoses(volume, SliceOrientation::Axial, threshold, true, -half, half, 3.0);
    EXPECT_GT(axial.first, 0) << "no axial slice with the nose at the top";
    EXPECT_EQ(axial.last, 0) << "axial slices with the nose at the bottom: anterior and posterior swapped";
    // The sagittal slice through the nose found there: the nose is the
    // tissue farthest left in its row (within the 10 mm band), left of the
    // centre. (ch2's field ends at the nose, so its profile alone cannot be
    // told from the back of the head.)
    ASSERT_TRUE(axial.tip.has_value());
    const glm::dvec3 centre = volumeCentre(volume);
    SliceFrame sagittal = sliceFrame(patientSliceAxes(SliceOrientation::Sagittal, volume.transform), *axial.tip, centre,
                                     volumeDiagonal(volume), 256, 256);
    glm::dvec2 tip = sagittal.pixel(*axial.tip);
    TissueMask mask = tissueMask(volume, sagittal, threshold);
    int row = std::clamp(int(tip.y), 0, mask.height - 1), leftmost = -1, rightmost = -1;
    for (int x = 0; x < mask.width; ++x)
        if (mask.at(x, row)) {
            if (leftmost < 0) leftmost = x;
            rightmost = x;
        }
    EXPECT_LT(tip.x, 0.5 * sagittal.width) << "sagittal: the nose is right of the centre";
    EXPECT_LE(std::abs(tip.x - leftmost) * sagittal.millimetresPerPixel, kDepth)
        << "sagittal: the nose is not at the left end of the tissue (leftmost " << leftmost << ", rightmost "
        << rightmost << ", nose " << tip.x << ")";
    expectVertexAtTheTop(volume, SliceOrientation::Sagittal, threshold);
    expectVertexAtTheTop(volume, SliceOrientation::Coronal, threshold);
}

}  // namespace

// Air is -1000 HU, skin and soft tissue above -300 (tests/io/anatomy_test.cpp).
TEST(SliceAnatomy, HeadCtShowsTheFaceAndVertexWhereTheConventionPutsThem) {
    REQUIRE_DATA(kCranium);
    Volume ct = readVolumeFile(kCranium.string()).volume;
    expectFaceWhereTheConventionPutsIt(ct, -300.0);
}

// ch2's air is under 20 of 254, its skin over 50 (tests/io/anatomy_test.cpp).
TEST(SliceAnatomy, Ch2MriShowsTheFaceAndVertexWhereTheConventionPutsThem) {
    REQUIRE_DATA(kCh2);
    Volume mri = readVolumeFile(kCh2.string()).volume;
    expectFaceWhereTheConventionPutsIt(mri, 40.0);
}

namespace {

// A 1 mm phantom, zero but for one voxel of 100 at `marker` (an index). The
// index axes need not be the patient's: `indexToPatient` places them.
Volume phantom(const glm::ivec3& dims, const glm::ivec3& marker, const glm::dmat4& indexToPatient) {
    Volume volume;
    volume.dims = dims;
    volume.voxels.allocate(ScalarType::UInt8, size_t(dims.x) * dims.y * dims.z);
    volume.voxels.set<uint8_t>((size_t(marker.z) * dims.y + marker.y) * dims.x + marker.x, 100);
    volume.indexToLocal = indexToPatient;
    return volume;
}

std::optional<glm::ivec2> brightestPixel(const Image& image) {
    float best = 0.0f;
    std::optional<glm::ivec2> at;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y).r > best) best = image.at(x, y).r, at = glm::ivec2(x, y);
    return at;
}

}  // namespace

// A volume acquired sagittally (index x runs right to left... here: index x
// along -z, y along +x, z along -y in LPS), placed in the scene turned 90
// degrees about the world's z: its patient planes follow the patient, and the
// marker 6 mm to the patient's left, 4 mm anterior and 5 mm superior of the
// slice's centre appears where the convention says, pixel centres 1 mm apart.
TEST(SliceImage, MarkerAtAKnownPatientPositionAppearsAtTheExpectedPixel) {
    glm::dmat4 indexToPatient(0.0);
    indexToPatient[0] = {0, 0, -1, 0};  // columns: where each index axis goes
    indexToPatient[1] = {1, 0, 0, 0};
    indexToPatient[2] = {0, -1, 0, 0};
    indexToPatient[3] = {-20, 30, 40, 1};
    const glm::ivec3 dims(40, 44, 48);
    // The slice centre (patient) at index c; the marker at left +6, anterior +4 (y - 4), superior +5 (z + 5).
    const glm::ivec3 c(20, 22, 24);
    const glm::dvec3 centrePatient = glm::dvec3(indexToPatient * glm::dvec4(glm::dvec3(c), 1.0));
    const glm::dvec3 markerPatient = centrePatient + glm::dvec3(6, -4, 5);
    const glm::dvec3 markerIndex = glm::dvec3(glm::inverse(indexToPatient) * glm::dvec4(markerPatient, 1.0));
    Volume volume = phantom(dims, glm::ivec3(glm::round(markerIndex)), indexToPatient);
    volume.transform = glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0, 0, 1));
    auto world = [&](const glm::dvec3& patient) { return glm::dvec3(volume.transform * glm::dvec4(patient, 1.0)); };
    const glm::dvec3 centre = world(centrePatient), marker = world(markerPatient);

    // 65 x 65 pixels of 1 mm: the centre point is the centre of pixel 32,
    // and pixel 32 + k holds the point k mm along (a voxel centre: the
    // marker's full value there, none in the neighbours 1 mm away).
    SliceShading shading{SliceShading::Mode::Window, 50.0, 100.0};
    auto markerPixel = [&](SliceOrientation orientation) {
        SliceFrame frame = sliceFrame(patientSliceAxes(orientation, volume.transform), marker, centre, 65, 65, 65);
        EXPECT_DOUBLE_EQ(frame.millimetresPerPixel, 1.0);
        Image image = sliceImage(volume, frame, shading);
        std::optional<glm::ivec2> at = brightestPixel(image);
        EXPECT_TRUE(at.has_value()) << sliceOrientationName(orientation);
        if (at) {
            EXPECT_FLOAT_EQ(image.at(at->x, at->y).r, 1.0f);  // the plane passes through the voxel's centre
        }
        return at.value_or(glm::ivec2(-1));
    };
    // Axial: left (+6 mm) to the right of the centre, anterior (4 mm) up.
    EXPECT_EQ(markerPixel(SliceOrientation::Axial), glm::ivec2(32 + 6, 32 - 4));
    // Coronal: left to the right, superior (5 mm) up.
    EXPECT_EQ(markerPixel(SliceOrientation::Coronal), glm::ivec2(32 + 6, 32 - 5));
    // Sagittal: anterior (4 mm) to the left, superior up.
    EXPECT_EQ(markerPixel(SliceOrientation::Sagittal), glm::ivec2(32 - 4, 32 - 5));
}

// The view perpendicular to a path: its normal is the path, superior up as
// far as the plane allows; along the head-to-foot axis it is the axial view.
TEST(SliceImage, ObliqueViewLooksAlongItsNormalWithSuperiorUp) {
    const glm::dmat4 identity(1.0);
    SliceAxes alongAxis = obliqueSliceAxes({0, 0, 3}, identity);
    SliceAxes axial = patientSliceAxes(SliceOrientation::Axial, identity);
    EXPECT_NEAR(glm::length(alongAxis.right - axial.right), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(alongAxis.down - axial.down), 0.0, 1e-12);
    // A path from the front and above (45 degrees): the image's up is
    // superior tilted toward the back, perpendicular to the path.
    const glm::dvec3 path = glm::normalize(glm::dvec3(0, 1, -1));
    SliceAxes oblique = obliqueSliceAxes(path, identity);
    EXPECT_NEAR(glm::length(oblique.normal() - path), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(oblique.right, oblique.down), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(-oblique.down - glm::normalize(glm::dvec3(0, 1, 1))), 0.0, 1e-12);
    EXPECT_NEAR(oblique.right.x, 1.0, 1e-12);  // the patient's left still on the image right
    // Pixels and world points map both ways.
    SliceFrame frame = sliceFrame(oblique, {3, 4, 5}, {0, 0, 0}, 100.0, 80, 50);
    double depth = 1.0;
    glm::dvec2 back = frame.pixel(frame.world({12.25, 40.5}), &depth);
    EXPECT_NEAR(back.x, 12.25, 1e-12);
    EXPECT_NEAR(back.y, 40.5, 1e-12);
    EXPECT_NEAR(depth, 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(frame.centre - glm::dvec3(3, 4, 5), path), 0.0, 1e-12);  // the plane passes the point
}

// A 40 x 44 x 48 mm box: the axial view's field is its 44 mm along y, the
// sagittal's its 48 mm along z; the diagonal holds it in any plane.
TEST(SliceImage, FieldsHoldTheVolumesBox) {
    Volume volume = phantom({40, 44, 48}, {0, 0, 0}, glm::dmat4(1.0));
    EXPECT_NEAR(volumeField(volume, patientSliceAxes(SliceOrientation::Axial, volume.transform)), 44.0, 1e-12);
    EXPECT_NEAR(volumeField(volume, patientSliceAxes(SliceOrientation::Sagittal, volume.transform)), 48.0, 1e-12);
    EXPECT_NEAR(volumeDiagonal(volume), std::sqrt(40.0 * 40 + 44 * 44 + 48 * 48), 1e-12);
}

// With the transfer function a voxel shows its colour as a layer of unit
// distance does over black: rgb times opacity; outside the volume alpha is 0.
TEST(SliceImage, TransferFunctionShowsColourTimesOpacity) {
    Volume volume = phantom({3, 3, 3}, {1, 1, 1}, glm::dmat4(1.0));
    volume.transfer.points = {{0.0, {0.0, 0.0, 0.0, 0.0}}, {100.0, {1.0, 0.5, 0.25, 0.8}}};
    SliceFrame frame = sliceFrame(patientSliceAxes(SliceOrientation::Axial, volume.transform), {1, 1, 1}, {1, 1, 1},
                                  5.0, 5, 5);
    Image image = sliceImage(volume, frame, SliceShading{SliceShading::Mode::TransferFunction});
    const glm::vec4 centre = image.at(2, 2);
    EXPECT_FLOAT_EQ(centre.r, 0.8f);
    EXPECT_FLOAT_EQ(centre.g, 0.4f);
    EXPECT_FLOAT_EQ(centre.b, 0.2f);
    EXPECT_EQ(centre.a, 1.0f);
    EXPECT_EQ(image.at(0, 0).a, 0.0f);  // 2 mm from the centre voxel along x and y: beyond the bounds (1.5 mm)
}

// A volume of one value (a procedural box) has no range to window: it shows
// mid-grey, not black.
TEST(SliceImage, ConstantVolumeShowsMidGrey) {
    Volume volume = phantom({4, 4, 4}, {0, 0, 0}, glm::dmat4(1.0));
    for (size_t i = 0; i < volume.voxels.count(); ++i) volume.voxels.set<uint8_t>(i, 7);
    SliceFrame frame = sliceFrame(patientSliceAxes(SliceOrientation::Axial, volume.transform), {1.5, 1.5, 1.5},
                                  {1.5, 1.5, 1.5}, 4.0, 4, 4);
    Image image = sliceImage(volume, frame, defaultWindow(volume));
    EXPECT_FLOAT_EQ(image.at(1, 1).r, 0.5f);
}
