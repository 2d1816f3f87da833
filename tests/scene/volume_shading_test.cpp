// The shading model (scene/volume_shading.h, scene/shading_normals.h) on its
// own: the stored normals of linear fields, the normal's sign, the weights,
// the terms, the fade-out and the clamp.
#include <gtest/gtest.h>

#include "scene/shading_normals.h"
#include "scene/transfer_presets.h"
#include "scene/volume.h"

using namespace dovetail;

namespace {

// s = 2x - 3y + 0.5z over 8^3 voxels of 1 x 2 x 0.5 mm: the central
// difference is the slope (2, -3, 0.5) per voxel, (2, -1.5, 1) per mm.
Volume linearField() {
    Volume volume;
    volume.dims = glm::ivec3(8);
    volume.voxels.allocate(ScalarType::Float32, 512);
    for (int z = 0; z < 8; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) volume.voxels.set((z * 8 + y) * 8 + x, float(2 * x - 3 * y + 0.5 * z));
    volume.indexToLocal = indexToLocalFromSpacing(glm::dvec3(1.0, 2.0, 0.5));
    volume.transfer.points = {{0.0, glm::dvec4(0.0)}, {10.0, glm::dvec4(1.0)}};
    return volume;
}

const VolumeShading kTerms{true, 0.2, 0.5, 0.25, 8.0};
const glm::dvec3 kRgb(0.8, 0.5, 0.3), kTowardEye(0, 0, 1);

// A stored component is 128 + round(127 v): off by at most half a step, 1/254.
constexpr double kByteRounding = 0.5 / 127.0;

}  // namespace

// The normal is minus the gradient in the local mm axes (not the index axes:
// the anisotropic voxels turn it), of unit length where the gradient is
// strong (|g| = 3.6 per voxel, far above 1e-2 of the span 38.5), weight 1.
TEST(VolumeShadingModel, StoredNormalsAreMinusTheLocalGradient) {
    Volume volume = linearField();
    ShadingNormals normals = shadingNormals(volume);
    ASSERT_EQ(normals.rgba.size(), size_t(4) * 512);
    const glm::dvec3 expected = -glm::normalize(glm::dvec3(2.0, -1.5, 1.0));
    // Between voxel centres: every corner holds the same bytes.
    glm::dvec4 sample = sampleShadingNormal(normals, glm::dvec3(3.3, 4.1, 2.7));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sample[c], expected[c], kByteRounding) << "component " << c;
    EXPECT_DOUBLE_EQ(sample.w, 1.0);
    // At the last voxel centre along x the sample beyond is clamped to it:
    // (s(7) - s(6)) / 2, half the x slope: the normal turns.
    glm::dvec4 edge = sampleShadingNormal(normals, glm::dvec3(7.0, 4, 4));
    const glm::dvec3 edgeExpected = -glm::normalize(glm::dvec3(1.0, -1.5, 1.0));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(edge[c], edgeExpected[c], kByteRounding) << "component " << c;
    // Beyond the outer centres the sample is clamped (as the texture is).
    EXPECT_EQ(sampleShadingNormal(normals, glm::dvec3(9.0, 4, 4)), edge);
    EXPECT_DOUBLE_EQ(gradientFloor(volume), 1e-3 * 38.5);  // the voxels' span: -21 .. 17.5
}

// A scalar rising away from the eye (into dense matter, s = -z with the eye
// up the z axis) stores a normal facing the eye: fully lit.
TEST(VolumeShadingModel, TheNormalFacesOutOfDenseMatter) {
    Volume volume = linearField();
    for (int z = 0; z < 8; ++z)
        for (int i = 0; i < 64; ++i) volume.voxels.set(z * 64 + i, float(-z));
    glm::dvec4 n = sampleShadingNormal(shadingNormals(volume), glm::dvec3(3.5, 3.5, 3.5));
    EXPECT_EQ(glm::dvec3(n), kTowardEye);  // 0 and 1 are exact bytes (128, 255)
    glm::dvec3 lit = shadeEmission(kTerms, kRgb, n.w, glm::dvec3(n), kTowardEye);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(lit[c], kRgb[c] * (0.2 + 0.5) + 0.25);
}

// Weak gradients: the normal is scaled by |g| / saturation (1e-2 of the
// span) and the weight by |g| / floor (1e-3 of it); where the scalar is
// constant, nothing: bytes (128, 128, 128, 0), exactly 0.
TEST(VolumeShadingModel, WeakGradientsWeighLessAndNoneStoresZero) {
    Volume volume = linearField();
    for (int i = 0; i < 512; ++i) volume.voxels.set(i, float((i % 8) * 0.5));  // s = x / 2
    volume.voxels.set(511, 2000.0f);  // far corner: the span is 2000
    glm::dvec4 n = sampleShadingNormal(shadingNormals(volume), glm::dvec3(2.0, 2.0, 2.0));
    EXPECT_NEAR(n.x, -0.5 / 20.0, kByteRounding);  // |g| 0.5 per voxel against a saturation of 20
    EXPECT_NEAR(n.y, 0.0, 1e-12);
    EXPECT_NEAR(n.w, 0.5 / 2.0, 0.5 / 255.0);  // against a floor of 2
    for (int i = 0; i < 512; ++i) volume.voxels.set(i, 7.0f);
    ShadingNormals flat = shadingNormals(volume);
    EXPECT_EQ(sampleShadingNormal(flat, glm::dvec3(1.2, 3.4, 5.6)), glm::dvec4(0.0));
    EXPECT_EQ(flat.rgba[0], 128);
    // No normal: facing 0, the ambient term alone (at full weight).
    glm::dvec3 ambient = shadeEmission(kTerms, kRgb, 1.0, glm::dvec3(0.0), kTowardEye);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(ambient[c], kRgb[c] * 0.2);
}

// One-sided: a normal facing away gets the ambient term only; at 60 degrees
// n.l = 1/2 (diffuse half, specular (1/2)^8), whatever the normal's length.
TEST(VolumeShadingModel, TermsAreOneSidedBlinnPhongWithTheHeadlight) {
    glm::dvec3 away = shadeEmission(kTerms, kRgb, 1.0, -kTowardEye, kTowardEye);
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(away[c], kRgb[c] * 0.2);
    glm::dvec3 tilted = shadeEmission(kTerms, kRgb, 1.0, 0.3 * glm::dvec3(std::sqrt(0.75), 0, 0.5), kTowardEye);
    EXPECT_NEAR(tilted.x, 0.8 * (0.2 + 0.25) + 0.25 / 256.0, 1e-12);
}

TEST(VolumeShadingModel, FadesToUnshadedAtWeightZeroAndClampsAtOne) {
    // Half weight: halfway between rgb and lit.
    glm::dvec3 half = shadeEmission(kTerms, kRgb, 0.5, kTowardEye, kTowardEye);
    EXPECT_NEAR(half.x, 0.5 * (0.8 + 0.8 * 0.7 + 0.25), 1e-12);
    EXPECT_EQ(shadeEmission(kTerms, kRgb, 0.0, kTowardEye, kTowardEye), kRgb);
    VolumeShading bright{true, 1.0, 1.0, 1.0, 1.0};
    EXPECT_EQ(shadeEmission(bright, kRgb, 1.0, kTowardEye, kTowardEye), glm::dvec3(1.0));
}

TEST(VolumeShadingModel, ShadedPresetsSetTheirTransferFunctionAndShading) {
    EXPECT_EQ(transferPreset(TransferPreset::CtBoneShaded, {}), transferPreset(TransferPreset::CtBone, {}));
    EXPECT_EQ(transferPreset(TransferPreset::MrT1HeadShaded, {0, 100}), transferPreset(TransferPreset::MrT1Head, {0, 100}));
    EXPECT_TRUE(presetShading(TransferPreset::CtBoneShaded).enabled);
    EXPECT_TRUE(presetShading(TransferPreset::MrT1HeadShaded).enabled);
    EXPECT_FALSE(presetShading(TransferPreset::CtBone).enabled);
    EXPECT_FALSE(presetShading(TransferPreset::MrT1Head).enabled);
}
