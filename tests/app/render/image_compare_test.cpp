// Tests app/render/image_compare.hpp (Drake's tolerance: |delta| <= 2 on >= 99.5 % of channel
// values) and the PNG round trip of app/render/image.hpp. No GL needed.
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "app/render/image.hpp"
#include "app/render/image_compare.hpp"

namespace ptnav::testing {
namespace {

using namespace app::render;

Image random_image(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  Image img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h * 3))};
  for (auto& v : img.rgb) v = static_cast<std::uint8_t>(u(rng));
  return img;
}

TEST(ImageCompare, IdenticalImagesMatchWithZeroDelta) {
  const Image a = random_image(40, 30, 1);
  const ImageComparison c = compare_images(a, a);
  EXPECT_TRUE(c.match);
  EXPECT_EQ(c.max_delta, 0);
  EXPECT_EQ(c.failing, 0);
  EXPECT_EQ(c.values, 40 * 30 * 3);
  EXPECT_DOUBLE_EQ(c.rms, 0.0);
}

TEST(ImageCompare, SmallDeltasEverywherePass) {
  // property over seeded images: |delta| <= 2 on every value always matches
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const Image a = random_image(32, 24, seed);
    Image b = a;
    std::mt19937 rng(seed + 100);
    std::uniform_int_distribution<int> d(-2, 2);
    for (auto& v : b.rgb) v = static_cast<std::uint8_t>(std::clamp(static_cast<int>(v) + d(rng), 0, 255));
    const ImageComparison c = compare_images(a, b);
    EXPECT_TRUE(c.match) << c.summary();
    EXPECT_LE(c.max_delta, 2);
    EXPECT_EQ(c.failing, 0);
  }
}

TEST(ImageCompare, ThePassingFractionIsTheBoundary) {
  const Image a{100, 100, std::vector<std::uint8_t>(30000, 100)};
  // 0.5 % of 30000 values = 150 may fail; 151 may not
  for (const long bad : {150L, 151L}) {
    Image b = a;
    for (long i = 0; i < bad; ++i) b.rgb[static_cast<std::size_t>(i * 7)] = 103;
    const ImageComparison c = compare_images(a, b);
    EXPECT_EQ(c.failing, bad);
    EXPECT_EQ(c.max_delta, 3);
    EXPECT_EQ(c.match, bad <= 150) << c.summary();
    EXPECT_NEAR(c.rms, std::sqrt(9.0 * static_cast<double>(bad) / 30000.0), 1e-12);
  }
}

TEST(ImageCompare, SizeMismatchNeverMatches) {
  const ImageComparison c = compare_images(random_image(4, 4, 1), random_image(4, 5, 1));
  EXPECT_FALSE(c.same_size);
  EXPECT_FALSE(c.match);
  EXPECT_THROW((void)difference_image(random_image(4, 4, 1), random_image(5, 4, 1)), std::invalid_argument);
}

TEST(ImageCompare, DifferenceImageIsMidGreyWhereEqual) {
  const Image a = random_image(8, 8, 3);
  Image b = a;
  b.rgb[0] = static_cast<std::uint8_t>(a.rgb[0] > 127 ? a.rgb[0] - 100 : a.rgb[0] + 100);
  const Image d = difference_image(a, b);
  EXPECT_EQ(d.rgb[1], 127);
  EXPECT_EQ(d.rgb[0], (static_cast<int>(b.rgb[0]) - a.rgb[0] + 255) / 2);
}

TEST(Png, RoundTripIsExact) {
  const Image a = random_image(33, 17, 9);
  const std::string path = (std::filesystem::temp_directory_path() / "ptnav_png_roundtrip.png").string();
  write_png(a, path);
  EXPECT_EQ(read_png(path), a);
  const std::vector<std::uint8_t> bytes = encode_png(a);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  EXPECT_THROW((void)read_png("/nonexistent/x.png"), std::runtime_error);
  EXPECT_THROW(write_png(a, "/nonexistent/dir/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace ptnav::testing
