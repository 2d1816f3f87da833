#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/image_file.h"
#include "io/input_error.h"

using namespace dovetail;
namespace fs = std::filesystem;

TEST(ImageFile, PfmRoundTripsFloatsExactly) {
    Image image(3, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) image.at(x, y) = glm::vec4(x * 0.1f + 1e-7f, y * 0.3f, 0.123456789f, 1.0f);
    fs::path path = fs::temp_directory_path() / "dovetail_roundtrip.pfm";
    writeImage(image, path.string());
    Image back = readImage(path.string());
    ASSERT_EQ(back.width, 3);
    ASSERT_EQ(back.height, 2);
    for (size_t i = 0; i < image.pixels.size(); ++i) EXPECT_EQ(back.pixels[i], image.pixels[i]);
}

TEST(ImageFile, PngRoundsToEightBits) {
    Image image(1, 1);
    image.at(0, 0) = glm::vec4(0.5f, 1.5f, -1.0f, 1.0f);
    fs::path path = fs::temp_directory_path() / "dovetail_round.png";
    writeImage(image, path.string());
    Image back = readImage(path.string());
    EXPECT_NEAR(back.at(0, 0).r, 128.0 / 255, 1e-6);
    EXPECT_NEAR(back.at(0, 0).g, 1.0, 1e-6);
    EXPECT_NEAR(back.at(0, 0).b, 0.0, 1e-6);
}

TEST(ImageFile, FailedWriteLeavesNothing) {
    Image image(1, 1);
    fs::path path = fs::temp_directory_path() / "no_such_folder_dovetail" / "x.png";
    EXPECT_THROW(writeImage(image, path.string()), InputError);
    EXPECT_FALSE(fs::exists(path));
}

TEST(ImageFile, TruncatedPfmIsRejected) {
    fs::path path = fs::temp_directory_path() / "dovetail_truncated.pfm";
    { std::ofstream(path) << "PF\n100 100\n-1.0\n" << "abc"; }
    EXPECT_THROW(readImage(path.string()), InputError);
}
