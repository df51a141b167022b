// A small drawing interface for visualizations: lines, filled polygons and circles, and images of
// evaluated fields, in world coordinates with y pointing up. Two backends implement it: the
// software rasteriser (RasterCanvas, PNG files, headless) and the OpenGL canvas of visualizer/glut.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grl {

struct Color {
  double r = 0, g = 0, b = 0;
};

namespace colors {
inline constexpr Color kWhite{1, 1, 1}, kBlack{0, 0, 0}, kGrey{0.5, 0.5, 0.5},
    kLightGrey{0.85, 0.85, 0.85}, kRed{0.85, 0.1, 0.1}, kGreen{0.1, 0.6, 0.1},
    kBlue{0.1, 0.2, 0.85}, kOrange{0.95, 0.55, 0.1}, kBrown{0.55, 0.35, 0.15};
}  // namespace colors

// The "jet" ramp: 0 blue, 1/3 cyan, 2/3 yellow, 1 red (v is clamped to [0, 1]).
Color jet(double v);

struct Point2 {
  double x = 0, y = 0;
};

// An image covering the world rectangle [x0, x1] x [y0, y1]: width x height pixels, row-major,
// row 0 at y0 (the bottom).
struct Image {
  int width = 0, height = 0;
  std::vector<Color> pixels;
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  Color& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const Color& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

class Canvas {
 public:
  virtual ~Canvas() = default;
  // Size of the drawing area in pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Shows the world rectangle [x0, x1] x [y0, y1] on the whole drawing area.
  virtual void view(double x0, double y0, double x1, double y1) = 0;
  virtual void clear(Color c) = 0;
  // A line `width_px` pixels wide.
  virtual void line(Point2 a, Point2 b, Color c, double width_px = 1) = 0;
  // A filled simple polygon (even-odd rule).
  virtual void polygon(const std::vector<Point2>& points, Color c) = 0;
  // A filled circle of world radius `radius` (at least one pixel).
  virtual void circle(Point2 centre, double radius, Color c) = 0;
  virtual void image(const Image& image) = 0;

  // Like view(), but widens the rectangle in one direction so world units are square on screen.
  void view_fit(double x0, double y0, double x1, double y1);
  void polyline(const std::vector<Point2>& points, Color c, double width_px = 1);
  void rectangle(Point2 a, Point2 b, Color c);                   // filled, corners a and b
  void frame(Point2 a, Point2 b, Color c, double width_px = 1);  // outline
};

// The software rasteriser. Pixel (0, 0) is the top-left corner of the picture.
class RasterCanvas : public Canvas {
 public:
  RasterCanvas(int width, int height);
  int width() const override { return width_; }
  int height() const override { return height_; }
  void view(double x0, double y0, double x1, double y1) override;
  void clear(Color c) override;
  void line(Point2 a, Point2 b, Color c, double width_px = 1) override;
  void polygon(const std::vector<Point2>& points, Color c) override;
  void circle(Point2 centre, double radius, Color c) override;
  void image(const Image& image) override;

  // 8-bit RGB of pixel (x, y).
  const uint8_t* pixel(int x, int y) const {
    return &rgb_[(static_cast<size_t>(y) * width_ + x) * 3];
  }
  // The pixel that shows world point p.
  void to_pixel(Point2 p, double* px, double* py) const;
  const std::vector<uint8_t>& rgb() const { return rgb_; }
  std::string png() const;
  // Writes the picture as a PNG file, atomically.
  void save(const std::string& path) const;

 private:
  void put(int x, int y, const uint8_t* c);
  std::vector<uint8_t> rgb_;
  int width_, height_;
  double x0_ = 0, y0_ = 0, x1_ = 1, y1_ = 1;
};

// PNG encoding of 8-bit RGB rows (top row first).
std::string encode_png(int width, int height, const std::vector<uint8_t>& rgb);
// Decodes the PNG files encode_png writes (8-bit RGB or RGBA, non-interlaced, any filter); returns
// false for anything else.
bool decode_png(const std::string& data, int* width, int* height, std::vector<uint8_t>* rgb);

}  // namespace grl
