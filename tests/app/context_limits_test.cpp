// The context's limits against settings, with limits as a context might give them.
#include <gtest/gtest.h>

#include "app/context_limits.h"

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
