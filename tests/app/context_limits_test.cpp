// The context's limits against settings, with limits as a context might give them.
#include <gtest/gtest.h>

#include "render/context_limits.h"

using namespace dovetail;

TEST(ContextLimits, SettingsBeyondTheContextAreRefusedWithTheReason) {
    ContextLimits limits{"a renderer", 4, 8192};
    RenderSettings settings;
    settings.width = 8192;
    settings.height = 100;
    settings.msaa = 4;
    EXPECT_EQ(contextRefuses(settings, limits), "");
    settings.msaa = 8;
    EXPECT_EQ(contextRefuses(settings, limits), "msaa 8: the GL context (a renderer) gives at most 4 samples per pixel");
    settings.msaa = 1;
    settings.height = 8193;
    EXPECT_EQ(contextRefuses(settings, limits),
              "8192 x 8193 pixels: the GL context (a renderer) draws at most 8192 pixels a side");
}

// The viewer opens a plan asking more than its window's context gives at the
// context's limits, and says what it lowered.
TEST(ContextLimits, APlanAskingMoreIsLoweredToTheLimitsWithTheReason) {
    ContextLimits limits{"a renderer", 4, 8192};
    RenderSettings settings;
    settings.width = 9000;
    settings.height = 100;
    settings.msaa = 16;
    std::vector<std::string> lowered = clampToContext(settings, limits);
    EXPECT_EQ(settings.msaa, 4);
    EXPECT_EQ(settings.width, 8192);
    EXPECT_EQ(settings.height, 100);
    ASSERT_EQ(lowered.size(), 2u);
    EXPECT_EQ(lowered[0], "render.msaa 16: the GL context (a renderer) gives at most 4 samples per pixel; drawn with 4");
    EXPECT_EQ(lowered[1],
              "render.width 9000: the GL context (a renderer) draws at most 8192 pixels a side; drawn with 8192");
    EXPECT_TRUE(contextRefuses(settings, limits).empty());
    EXPECT_TRUE(clampToContext(settings, limits).empty());  // within the limits: nothing lowered
}
