// The shading model (scene/volume_shading.h) on its own: the gradient of a
// linear field, the normal's sign, the terms, the fade-out and the clamp.
#include <gtest/gtest.h>

#include "scene/transfer_presets.h"
#include "scene/volume.h"

using namespace dovetail;

namespace {

// s = 2x - 3y + 0.5z over 8^3 voxels: trilinear interpolation reproduces a
// linear field, so the central difference is its slope (within float storage).
Volume linearField() {
    Volume volume;
    volume.dims = glm::ivec3(8);
    volume.voxels.allocate(ScalarType::Float32, 512);
    for (int z = 0; z < 8; ++z)
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) volume.voxels.set((z * 8 + y) * 8 + x, float(2 * x - 3 * y + 0.5 * z));
    volume.transfer.points = {{0.0, glm::dvec4(0.0)}, {10.0, glm::dvec4(1.0)}};
    return volume;
}

const VolumeShading kTerms{true, 0.2, 0.5, 0.25, 8.0};
const glm::dvec3 kRgb(0.8, 0.5, 0.3), kTowardEye(0, 0, 1);

}  // namespace

TEST(VolumeShadingModel, CentralDifferencesGiveALinearFieldsSlope) {
    Volume volume = linearField();
    glm::dvec3 g = indexGradient(volume, glm::dvec3(3.3, 4.1, 2.7));
    EXPECT_NEAR(g.x, 2.0, 1e-6);
    EXPECT_NEAR(g.y, -3.0, 1e-6);
    EXPECT_NEAR(g.z, 0.5, 1e-6);
    // At the last voxel centre the sample beyond is clamped to it: (s(7) - s(6)) / 2, half the slope.
    EXPECT_NEAR(indexGradient(volume, glm::dvec3(7.0, 4, 4)).x, 1.0, 1e-6);
}

// The normal is minus the gradient: a scalar rising away from the eye (into
// dense matter) makes a surface facing the eye, fully lit; rising toward the
// eye, it faces away: ambient only (one-sided).
TEST(VolumeShadingModel, TheNormalIsMinusTheGradient) {
    glm::dvec3 facing = shadeEmission(kTerms, kRgb, 1.0, 1e-3, -kTowardEye, kTowardEye);
    glm::dvec3 away = shadeEmission(kTerms, kRgb, 1.0, 1e-3, kTowardEye, kTowardEye);
    for (int c = 0; c < 3; ++c) {
        EXPECT_DOUBLE_EQ(facing[c], kRgb[c] * (0.2 + 0.5) + 0.25);
        EXPECT_DOUBLE_EQ(away[c], kRgb[c] * 0.2);
    }
    // At 60 degrees: n.l = 1/2, diffuse half, specular (1/2)^8.
    glm::dvec3 tilted = shadeEmission(kTerms, kRgb, 1.0, 1e-3, -glm::dvec3(std::sqrt(0.75), 0, 0.5), kTowardEye);
    EXPECT_NEAR(tilted.x, 0.8 * (0.2 + 0.25) + 0.25 / 256.0, 1e-12);
}

TEST(VolumeShadingModel, FadesToUnshadedWhereTheGradientVanishesAndClampsAtOne) {
    // Half the floor: halfway between rgb and lit.
    glm::dvec3 half = shadeEmission(kTerms, kRgb, 0.5e-3, 1e-3, -kTowardEye, kTowardEye);
    EXPECT_NEAR(half.x, 0.5 * (0.8 + 0.8 * 0.7 + 0.25), 1e-12);
    EXPECT_EQ(shadeEmission(kTerms, kRgb, 0.0, 1e-3, glm::dvec3(0.0), kTowardEye), kRgb);
    VolumeShading bright{true, 1.0, 1.0, 1.0, 1.0};
    EXPECT_EQ(shadeEmission(bright, kRgb, 1.0, 1e-3, -kTowardEye, kTowardEye), glm::dvec3(1.0));
    EXPECT_DOUBLE_EQ(gradientFloor(linearField()), 1e-2);  // 1e-3 of the span 0..10
}

TEST(VolumeShadingModel, ShadedPresetsSetTheirTransferFunctionAndShading) {
    EXPECT_EQ(transferPreset(TransferPreset::CtBoneShaded, {}), transferPreset(TransferPreset::CtBone, {}));
    EXPECT_EQ(transferPreset(TransferPreset::MrT1HeadShaded, {0, 100}), transferPreset(TransferPreset::MrT1Head, {0, 100}));
    EXPECT_TRUE(presetShading(TransferPreset::CtBoneShaded).enabled);
    EXPECT_TRUE(presetShading(TransferPreset::MrT1HeadShaded).enabled);
    EXPECT_FALSE(presetShading(TransferPreset::CtBone).enabled);
    EXPECT_FALSE(presetShading(TransferPreset::MrT1Head).enabled);
}
