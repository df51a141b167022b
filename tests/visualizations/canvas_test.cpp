// The software rasteriser and the PNG encoder.
#include "grl/visualizations/canvas.h"

#include <gtest/gtest.h>

namespace grl::testing {
namespace {

bool is(const uint8_t* p, int r, int g, int b) { return p[0] == r && p[1] == g && p[2] == b; }

TEST(Canvas, JetRampPassesThroughBlueCyanYellowRed) {
  auto near = [](Color c, double r, double g, double b) {
    return std::abs(c.r - r) < 1e-12 && std::abs(c.g - g) < 1e-12 && std::abs(c.b - b) < 1e-12;
  };
  EXPECT_TRUE(near(jet(0), 0, 0, 1));
  EXPECT_TRUE(near(jet(1.0 / 3), 0, 1, 1));
  EXPECT_TRUE(near(jet(2.0 / 3), 1, 1, 0));
  EXPECT_TRUE(near(jet(1), 1, 0, 0));
  EXPECT_TRUE(near(jet(-3), 0, 0, 1));  // clamped
  EXPECT_TRUE(near(jet(7), 1, 0, 0));
}

TEST(Canvas, ShapesCoverThePixelsGeometrySays) {
  RasterCanvas c(100, 50);
  c.view(0, 0, 2, 1);  // 50 pixels per unit
  c.clear(colors::kWhite);
  c.rectangle({0.2, 0.2}, {0.6, 0.8}, colors::kBlack);  // pixels x 10..29, y 10..39
  int black = 0;
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 100; ++x) black += is(c.pixel(x, y), 0, 0, 0);
  EXPECT_EQ(black, 20 * 30);
  EXPECT_TRUE(is(c.pixel(10, 10), 0, 0, 0));
  EXPECT_TRUE(is(c.pixel(9, 10), 255, 255, 255));
  EXPECT_TRUE(is(c.pixel(29, 39), 0, 0, 0));
  EXPECT_TRUE(is(c.pixel(30, 39), 255, 255, 255));
  // A circle of radius 0.2 around (1.5, 0.5): pixel (75, 25) inside, (75, 14) outside.
  c.circle({1.5, 0.5}, 0.2, colors::kRed);
  EXPECT_TRUE(is(c.pixel(75, 25), 217, 26, 26));
  EXPECT_TRUE(is(c.pixel(75, 16), 217, 26, 26));
  EXPECT_TRUE(is(c.pixel(75, 14), 255, 255, 255));
  EXPECT_TRUE(is(c.pixel(86, 25), 255, 255, 255));
  // A horizontal line 3 pixels wide at y = 0.1 (pixel row 45).
  c.line({1.1, 0.1}, {1.9, 0.1}, colors::kBlue, 3);
  EXPECT_TRUE(is(c.pixel(70, 45), 26, 51, 217));
  EXPECT_TRUE(is(c.pixel(70, 44), 26, 51, 217));
  EXPECT_TRUE(is(c.pixel(70, 42), 255, 255, 255));
}

TEST(Canvas, NonConvexPolygonsFillByTheEvenOddRule) {
  RasterCanvas c(10, 10);
  c.view(0, 0, 10, 10);
  c.clear(colors::kWhite);
  // An L: the notch (upper right) stays empty.
  c.polygon({{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}}, colors::kBlack);
  EXPECT_TRUE(is(c.pixel(2, 2), 0, 0, 0));        // upper left (y = 7.5)
  EXPECT_TRUE(is(c.pixel(7, 2), 255, 255, 255));  // the notch
  EXPECT_TRUE(is(c.pixel(7, 7), 0, 0, 0));        // lower right
}

TEST(Canvas, ImagesMapRowZeroToTheBottom) {
  Image img;
  img.width = 2;
  img.height = 2;
  img.pixels = {colors::kRed, colors::kGreen, colors::kBlue, colors::kBlack};  // bottom row first
  RasterCanvas c(4, 4);
  c.view(0, 0, 1, 1);
  c.image(img);
  EXPECT_TRUE(is(c.pixel(0, 3), 217, 26, 26));  // bottom left
  EXPECT_TRUE(is(c.pixel(3, 3), 26, 153, 26));  // bottom right
  EXPECT_TRUE(is(c.pixel(0, 0), 26, 51, 217));  // top left
  EXPECT_TRUE(is(c.pixel(3, 0), 0, 0, 0));
}

TEST(Canvas, PngRoundTripsAndHasTheRightHeader) {
  RasterCanvas c(37, 11);
  c.view(0, 0, 1, 1);
  c.clear(colors::kWhite);
  c.line({0, 0}, {1, 1}, colors::kRed, 2);
  c.circle({0.3, 0.7}, 0.2, colors::kGreen);
  const std::string png = c.png();
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  int w = 0, h = 0;
  std::vector<uint8_t> rgb;
  ASSERT_TRUE(decode_png(png, &w, &h, &rgb));
  EXPECT_EQ(w, 37);
  EXPECT_EQ(h, 11);
  EXPECT_EQ(rgb, c.rgb());
  EXPECT_FALSE(decode_png(png.substr(0, 40), &w, &h, &rgb));
  EXPECT_FALSE(decode_png("not a png", &w, &h, &rgb));
}

}  // namespace
}  // namespace grl::testing
