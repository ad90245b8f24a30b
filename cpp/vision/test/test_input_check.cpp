#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <string>

#include "leader_follower/vision/input_check.hpp"

namespace lfv = leader_follower::vision;

namespace {

lfv::ImageLayout rgb(uint32_t width, uint32_t height) {
  lfv::ImageLayout image;
  image.encoding = "rgb8";
  image.bytes_per_pixel = 3;
  image.width = width;
  image.height = height;
  image.step = width * 3;
  image.data_size = static_cast<size_t>(image.step) * height;
  return image;
}

struct ImageCase {
  const char* name;
  lfv::ImageLayout image;
  const char* kind;
  const char* text;
};

class ImageProblemTest : public ::testing::TestWithParam<ImageCase> {};

TEST_P(ImageProblemTest, NamesTheValue) {
  const lfv::PinholeCamera camera = lfv::PinholeCamera::fromHorizontalFov(640, 480, 1.3439);
  const lfv::InputProblem problem = lfv::imageProblem(GetParam().image, &camera);
  EXPECT_EQ(problem.kind, GetParam().kind);
  EXPECT_NE(problem.text.find(GetParam().text), std::string::npos) << problem.text;
}

lfv::ImageLayout withEncoding(lfv::ImageLayout image, const char* encoding, int bytes) {
  image.encoding = encoding;
  image.bytes_per_pixel = bytes;
  return image;
}

lfv::ImageLayout withStep(lfv::ImageLayout image, uint32_t step) {
  image.step = step;
  return image;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ImageProblemTest,
    ::testing::Values(ImageCase{"encoding", withEncoding(rgb(640, 480), "fancy9", 0), "encoding",
                                "unknown encoding 'fancy9'"},
                      ImageCase{"empty", rgb(0, 0), "empty", "no pixels (0 x 0)"},
                      ImageCase{"short_step", withStep(rgb(640, 480), 1000), "step",
                                "step 1000 is shorter than a row of 640 x 3 bytes (rgb8)"},
                      ImageCase{"long_step", withStep(rgb(640, 480), 2560), "data",
                                "data has 921600 bytes, step x height is 1228800"},
                      ImageCase{"rgba_with_rgb_step", withEncoding(rgb(640, 480), "rgba8", 4),
                                "step", "shorter than a row of 640 x 4 bytes"},
                      ImageCase{"wrong_size", rgb(320, 240), "size",
                                "320 x 240 differs from camera_info's 640 x 480"},
                      ImageCase{"huge", rgb(4000, 3000), "size", "4000 x 3000 differs"}),
    [](const ::testing::TestParamInfo<ImageCase>& info) { return std::string(info.param.name); });

TEST(ImageProblem, AGoodImagePassesWithAndWithoutIntrinsics) {
  const lfv::PinholeCamera camera = lfv::PinholeCamera::fromHorizontalFov(640, 480, 1.3439);
  EXPECT_FALSE(lfv::imageProblem(rgb(640, 480), &camera));
  EXPECT_FALSE(lfv::imageProblem(rgb(1280, 720), nullptr));
  lfv::ImageLayout padded = withStep(rgb(640, 480), 2000);
  padded.data_size = 2000 * 480;
  EXPECT_FALSE(lfv::imageProblem(padded, &camera));
}

TEST(CameraProblem, EachBadIntrinsicIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::array<double, 9> good = {500, 0, 320, 0, 500, 240, 0, 0, 1};
  const double d[5] = {0, 0, 0, 0, 0};
  EXPECT_FALSE(lfv::cameraProblem(640, 480, good, d, 5));
  std::array<double, 9> k = good;
  k[0] = nan;
  EXPECT_EQ(lfv::cameraProblem(640, 480, k, d, 5).text, "K: fx = nan is not finite");
  k = good;
  k[5] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(lfv::cameraProblem(640, 480, k, d, 5).text, "K: cy = inf is not finite");
  k = good;
  k[4] = -500;
  EXPECT_EQ(lfv::cameraProblem(640, 480, k, d, 5).text, "K: fx = 500, fy = -500 must be > 0");
  k = good;
  k[2] = -1;
  EXPECT_EQ(lfv::cameraProblem(640, 480, k, d, 5).kind, "info_centre");
  EXPECT_EQ(lfv::cameraProblem(640, 480, {}, d, 5).kind, "info_focal");
  EXPECT_EQ(lfv::cameraProblem(0, 0, good, d, 5).kind, "info_size");
  const double bad_d[5] = {0, nan, 0, 0, 0};
  EXPECT_EQ(lfv::cameraProblem(640, 480, good, bad_d, 5).text, "D[1] = nan is not finite");
}

}  // namespace
