// Patient orientation checked on anatomy, not on the readers' own numbers:
// in LPS patient coordinates (x to the patient's left, y to the back, z up)
// the nose points to -y and the top of the head to +z. The head CT of
// InVesalius (Cranium.inv3, invesalius-examples) and the ch2 T1 MRI
// (mricron-data) must both show it; ./run installs both.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "io/volume_file.h"

using namespace dovetail;
namespace fs = std::filesystem;

namespace {

const fs::path kCranium = "/usr/share/doc/invesalius-examples/examples/Cranium.inv3";
const fs::path kCh2 = "/usr/share/mricron/templates/ch2.nii.gz";

#define REQUIRE_DATA(path) \
    if (!fs::exists(path)) GTEST_SKIP() << path << " is not installed (./run installs it)"

// One axial section (6 mm of world z) of the tissue: how wide (along x) the
// tissue is within 10 mm of its most anterior point and of its most posterior.
struct SectionEnds {
    double anteriorWidth = 0, posteriorWidth = 0;
};

constexpr double kSection = 6.0, kDepth = 10.0;

template <typename Visit>
void forEachTissueVoxel(const Volume& volume, double threshold, Visit visit) {
    const glm::dmat4 toWorld = volume.indexToWorld();
    for (int z = 0; z < volume.dims.z; ++z)
        for (int y = 0; y < volume.dims.y; ++y)
            for (int x = 0; x < volume.dims.x; ++x)
                if (volume.voxel(x, y, z) > threshold) visit(glm::dvec3(toWorld * glm::dvec4(x, y, z, 1.0)));
}

std::map<long, SectionEnds> sectionEnds(const Volume& volume, double threshold) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::map<long, glm::dvec2> yRange;  // per section: most anterior (min y), most posterior (max y)
    forEachTissueVoxel(volume, threshold, [&](const glm::dvec3& p) {
        auto [entry, added] = yRange.try_emplace(std::lround(std::floor(p.z / kSection)), glm::dvec2(inf, -inf));
        entry->second = {std::min(entry->second.x, p.y), std::max(entry->second.y, p.y)};
    });
    std::map<long, glm::dvec4> xRanges;  // anterior x min, max; posterior x min, max
    forEachTissueVoxel(volume, threshold, [&](const glm::dvec3& p) {
        long section = std::lround(std::floor(p.z / kSection));
        auto [entry, added] = xRanges.try_emplace(section, glm::dvec4(inf, -inf, inf, -inf));
        glm::dvec4& r = entry->second;
        if (p.y <= yRange[section].x + kDepth) r = {std::min(r.x, p.x), std::max(r.y, p.x), r.z, r.w};
        if (p.y >= yRange[section].y - kDepth) r = {r.x, r.y, std::min(r.z, p.x), std::max(r.w, p.x)};
    });
    std::map<long, SectionEnds> ends;
    for (const auto& [section, r] : xRanges) ends[section] = {r.y - r.x, r.w - r.z};
    return ends;
}

// The nose: some axial section of the head is under 35 mm wide 10 mm behind
// its front (an adult nose is about 35 mm wide at the base, narrower above)
// and over 60 mm wide 10 mm inside its back (a skull of radius 80 mm or more
// is 2 sqrt(2 * 80 * 10 - 10^2) = 77 mm wide there; a head rest is wider
// still). No section may show it the other way round (the face behind).
void expectNoseAnterior(const Volume& volume, double threshold, const std::string& name) {
    std::map<long, SectionEnds> ends = sectionEnds(volume, threshold);
    int noseSections = 0, mirroredSections = 0;
    for (const auto& [section, e] : ends) {
        noseSections += e.anteriorWidth < 35 && e.posteriorWidth > 60;
        mirroredSections += e.posteriorWidth < 35 && e.anteriorWidth > 60;
    }
    EXPECT_GT(noseSections, 0) << name << ": no section with a nose in front (-y)";
    EXPECT_EQ(mirroredSections, 0) << name << ": sections with a nose behind (+y): anterior and posterior swapped";
}

// The top of the head: the highest 10 mm of tissue is the skull's rounded
// vertex, under half the tissue of the lowest 10 mm, where the field of view
// cuts through the face or neck.
void expectVertexSuperior(const Volume& volume, double threshold, const std::string& name) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    forEachTissueVoxel(volume, threshold, [&](const glm::dvec3& p) {
        low = std::min(low, p.z);
        high = std::max(high, p.z);
    });
    size_t top = 0, bottom = 0;
    forEachTissueVoxel(volume, threshold, [&](const glm::dvec3& p) {
        top += p.z >= high - kDepth;
        bottom += p.z <= low + kDepth;
    });
    EXPECT_LT(2 * top, bottom) << name << ": the narrow end of the head (the vertex) is not at +z";
}

}  // namespace

// Air is -1000 HU, fat -100, skin and soft tissue above: -300 HU separates
// the head (and its head rest) from the air around it.
TEST(Anatomy, InvesaliusHeadCtHasItsFaceAnteriorAndItsVertexSuperior) {
    REQUIRE_DATA(kCranium);
    Volume ct = readVolumeFile(kCranium.string()).volume;
    expectNoseAnterior(ct, -300.0, "Cranium.inv3");
    expectVertexSuperior(ct, -300.0, "Cranium.inv3");
}

// ch2's air, outside the head, is under 20 of 254 and its skin over 50: 40
// separates them (the result holds for thresholds from 25 to 85).
TEST(Anatomy, Ch2MriHasItsFaceAnteriorAndItsVertexSuperior) {
    REQUIRE_DATA(kCh2);
    Volume mri = readVolumeFile(kCh2.string()).volume;
    expectNoseAnterior(mri, 40.0, "ch2.nii.gz");
    expectVertexSuperior(mri, 40.0, "ch2.nii.gz");
}
