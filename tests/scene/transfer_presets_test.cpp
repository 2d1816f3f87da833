// The editor's presets, checked on the tissue they are for (Hounsfield
// landmarks: air -1000, fat -100, water 0, muscle 40, cortical bone 1000).
#include <gtest/gtest.h>

#include <stdexcept>

#include "scene/transfer_presets.h"

namespace dovetail {
namespace {

void expectValid(const TransferFunction& function) {
    ASSERT_FALSE(function.points.empty());
    EXPECT_LE(function.points.size(), size_t(kMaxTransferPoints));
    for (size_t i = 1; i < function.points.size(); ++i)
        EXPECT_GT(function.points[i].scalar, function.points[i - 1].scalar) << "point " << i;
    for (const TransferPoint& point : function.points)
        for (int c = 0; c < 4; ++c) EXPECT_TRUE(point.rgba[c] >= 0.0 && point.rgba[c] <= 1.0);
}

TEST(TransferPresets, CtBoneShowsBoneAndHidesSoftTissueAndAir) {
    TransferFunction bone = transferPreset(TransferPreset::CtBone, {-1024, 3000});
    expectValid(bone);
    EXPECT_EQ(bone.evaluate(-1000).a, 0.0);
    EXPECT_EQ(bone.evaluate(40).a, 0.0);
    EXPECT_GT(bone.evaluate(1000).a, 0.2);
    EXPECT_GT(bone.evaluate(1000).a, bone.evaluate(400).a) << "cortical denser than trabecular";
}

TEST(TransferPresets, CtSoftTissueShowsMuscleFainterThanBoneAndHidesAir) {
    TransferFunction soft = transferPreset(TransferPreset::CtSoftTissue, {-1024, 3000});
    expectValid(soft);
    EXPECT_EQ(soft.evaluate(-1000).a, 0.0);
    EXPECT_GT(soft.evaluate(40).a, 0.0);
    EXPECT_GT(soft.evaluate(40).r, soft.evaluate(40).b) << "muscle is drawn red";
    EXPECT_LT(soft.evaluate(1000).a, transferPreset(TransferPreset::CtBone, {}).evaluate(1000).a);
}

TEST(TransferPresets, CtSkinIsTheAirToTissueStepOnly) {
    TransferFunction skin = transferPreset(TransferPreset::CtSkin, {-1024, 3000});
    expectValid(skin);
    EXPECT_EQ(skin.evaluate(-1000).a, 0.0);
    EXPECT_GT(skin.evaluate(-300).a, 0.3);  // the partial-volume voxels of the skin surface
    EXPECT_EQ(skin.evaluate(40).a, 0.0);     // inside: hidden
    EXPECT_EQ(skin.evaluate(1000).a, 0.0);
}

TEST(TransferPresets, MrT1HeadSpreadsOverTheVolumesRange) {
    TransferFunction low = transferPreset(TransferPreset::MrT1Head, {0, 100});
    TransferFunction high = transferPreset(TransferPreset::MrT1Head, {0, 1000});
    expectValid(low);
    EXPECT_EQ(low.evaluate(0).a, 0.0);  // background
    EXPECT_GT(low.evaluate(100).a, low.evaluate(40).a) << "white matter brighter than grey";
    // The same shares of the range give the same colour.
    EXPECT_EQ(low.evaluate(60), high.evaluate(600));
    EXPECT_THROW(transferPreset(TransferPreset::MrT1Head, {5, 5}), std::invalid_argument);
}

TEST(TransferPresets, FileWindowRampsFromClearToWhiteAcrossTheWindow) {
    TransferFunction window = windowTransfer(40, 400);
    expectValid(window);
    EXPECT_EQ(window.evaluate(-160), glm::dvec4(0.0));
    EXPECT_EQ(window.evaluate(-500), glm::dvec4(0.0));
    EXPECT_EQ(window.evaluate(240), glm::dvec4(1, 1, 1, 0.05));
    EXPECT_NEAR(window.evaluate(40).r, 0.5, 1e-12);  // the centre is mid-grey
    EXPECT_THROW(windowTransfer(40, 0), std::invalid_argument);
    EXPECT_THROW(transferPreset(TransferPreset::FileWindow, {0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace dovetail
