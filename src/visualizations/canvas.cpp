// The software rasteriser and a minimal PNG encoder/decoder (zlib for deflate and CRC).
#include "grl/visualizations/canvas.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "grl/core/errors.h"
#include "grl/core/io.h"

namespace grl {

Color jet(double v) {
  if (!(v >= 0)) v = 0;  // NaN too
  if (v > 1) v = 1;
  // Piecewise linear through blue (0), cyan (1/3), yellow (2/3) and red (1).
  if (v < 1.0 / 3) return {0, 3 * v, 1};
  if (v < 2.0 / 3) return {3 * v - 1, 1, 2 - 3 * v};
  return {1, 3 - 3 * v, 0};
}

void Canvas::view_fit(double x0, double y0, double x1, double y1) {
  const double w = x1 - x0, h = y1 - y0;
  const double aspect = static_cast<double>(width()) / std::max(1, height());
  if (w / h < aspect) {
    const double extra = (h * aspect - w) / 2;
    view(x0 - extra, y0, x1 + extra, y1);
  } else {
    const double extra = (w / aspect - h) / 2;
    view(x0, y0 - extra, x1, y1 + extra);
  }
}

void Canvas::polyline(const std::vector<Point2>& points, Color c, double width_px) {
  for (size_t i = 1; i < points.size(); ++i) line(points[i - 1], points[i], c, width_px);
}

void Canvas::rectangle(Point2 a, Point2 b, Color c) {
  polygon({{a.x, a.y}, {b.x, a.y}, {b.x, b.y}, {a.x, b.y}}, c);
}

void Canvas::frame(Point2 a, Point2 b, Color c, double width_px) {
  polyline({{a.x, a.y}, {b.x, a.y}, {b.x, b.y}, {a.x, b.y}, {a.x, a.y}}, c, width_px);
}

namespace {

uint8_t byte(double v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

}  // namespace

RasterCanvas::RasterCanvas(int width, int height)
    : rgb_(static_cast<size_t>(std::max(1, width)) * std::max(1, height) * 3, 255),
      width_(std::max(1, width)),
      height_(std::max(1, height)) {}

void RasterCanvas::view(double x0, double y0, double x1, double y1) {
  x0_ = x0;
  y0_ = y0;
  x1_ = x1 != x0 ? x1 : x0 + 1;
  y1_ = y1 != y0 ? y1 : y0 + 1;
}

void RasterCanvas::to_pixel(Point2 p, double* px, double* py) const {
  *px = (p.x - x0_) / (x1_ - x0_) * width_;
  *py = (y1_ - p.y) / (y1_ - y0_) * height_;
}

void RasterCanvas::put(int x, int y, const uint8_t* c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  std::memcpy(&rgb_[(static_cast<size_t>(y) * width_ + x) * 3], c, 3);
}

void RasterCanvas::clear(Color c) {
  const uint8_t v[3] = {byte(c.r), byte(c.g), byte(c.b)};
  for (size_t i = 0; i < rgb_.size(); i += 3) std::memcpy(&rgb_[i], v, 3);
}

void RasterCanvas::line(Point2 a, Point2 b, Color c, double width_px) {
  const uint8_t v[3] = {byte(c.r), byte(c.g), byte(c.b)};
  double ax, ay, bx, by;
  to_pixel(a, &ax, &ay);
  to_pixel(b, &bx, &by);
  const double half = std::max(width_px / 2, 0.75);
  const int xmin = static_cast<int>(std::floor(std::min(ax, bx) - half));
  const int xmax = static_cast<int>(std::ceil(std::max(ax, bx) + half));
  const int ymin = static_cast<int>(std::floor(std::min(ay, by) - half));
  const int ymax = static_cast<int>(std::ceil(std::max(ay, by) + half));
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  for (int y = std::max(ymin, 0); y <= std::min(ymax, height_ - 1); ++y) {
    for (int x = std::max(xmin, 0); x <= std::min(xmax, width_ - 1); ++x) {
      const double px = x + 0.5 - ax, py = y + 0.5 - ay;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey <= half * half) put(x, y, v);
    }
  }
}

void RasterCanvas::polygon(const std::vector<Point2>& points, Color c) {
  if (points.size() < 3) return;
  const uint8_t v[3] = {byte(c.r), byte(c.g), byte(c.b)};
  std::vector<Point2> p(points.size());
  double ymin = 1e300, ymax = -1e300;
  for (size_t i = 0; i < points.size(); ++i) {
    to_pixel(points[i], &p[i].x, &p[i].y);
    ymin = std::min(ymin, p[i].y);
    ymax = std::max(ymax, p[i].y);
  }
  std::vector<double> xs;
  for (int y = std::max(0, static_cast<int>(std::floor(ymin)));
       y <= std::min(height_ - 1, static_cast<int>(std::ceil(ymax))); ++y) {
    const double cy = y + 0.5;
    xs.clear();
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
      const Point2 &a = p[j], &b = p[i];
      if ((a.y <= cy) != (b.y <= cy)) xs.push_back(a.x + (cy - a.y) / (b.y - a.y) * (b.x - a.x));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Pixels whose centres lie inside the span.
      const int from = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int to = std::min(width_ - 1, static_cast<int>(std::floor(xs[k + 1] - 0.5)));
      for (int x = from; x <= to; ++x) put(x, y, v);
    }
  }
}

void RasterCanvas::circle(Point2 centre, double radius, Color c) {
  const uint8_t v[3] = {byte(c.r), byte(c.g), byte(c.b)};
  double cx, cy;
  to_pixel(centre, &cx, &cy);
  const double rx = std::max(std::abs(radius / (x1_ - x0_) * width_), 0.75);
  const double ry = std::max(std::abs(radius / (y1_ - y0_) * height_), 0.75);
  for (int y = std::max(0, static_cast<int>(std::floor(cy - ry)));
       y <= std::min(height_ - 1, static_cast<int>(std::ceil(cy + ry))); ++y) {
    for (int x = std::max(0, static_cast<int>(std::floor(cx - rx)));
         x <= std::min(width_ - 1, static_cast<int>(std::ceil(cx + rx))); ++x) {
      const double ex = (x + 0.5 - cx) / rx, ey = (y + 0.5 - cy) / ry;
      if (ex * ex + ey * ey <= 1) put(x, y, v);
    }
  }
}

void RasterCanvas::image(const Image& img) {
  if (img.width <= 0 || img.height <= 0) return;
  double ax, ay, bx, by;
  to_pixel({img.x0, img.y1}, &ax, &ay);  // top-left
  to_pixel({img.x1, img.y0}, &bx, &by);  // bottom-right
  for (int y = std::max(0, static_cast<int>(std::floor(ay)));
       y < std::min(height_, static_cast<int>(std::ceil(by))); ++y) {
    const double fy = (y + 0.5 - ay) / (by - ay);  // 0 at the top
    if (fy < 0 || fy >= 1) continue;
    const int row = std::min(img.height - 1, static_cast<int>((1 - fy) * img.height));
    for (int x = std::max(0, static_cast<int>(std::floor(ax)));
         x < std::min(width_, static_cast<int>(std::ceil(bx))); ++x) {
      const double fx = (x + 0.5 - ax) / (bx - ax);
      if (fx < 0 || fx >= 1) continue;
      const int col = std::min(img.width - 1, static_cast<int>(fx * img.width));
      const Color& c = img.at(col, row);
      const uint8_t v[3] = {byte(c.r), byte(c.g), byte(c.b)};
      put(x, y, v);
    }
  }
}

std::string RasterCanvas::png() const { return encode_png(width_, height_, rgb_); }

void RasterCanvas::save(const std::string& path) const { write_file_atomically(path, png()); }

namespace {

void put_u32(std::string* out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out->push_back(static_cast<char>((v >> s) & 0xff));
}

void chunk(std::string* out, const char* type, const std::string& data) {
  put_u32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out->size();
  out->append(type, 4);
  out->append(data);
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out->data() + start),
                          static_cast<uInt>(out->size() - start));
  put_u32(out, static_cast<uint32_t>(crc));
}

uint32_t get_u32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<uint8_t>(s[at + i]);
  return v;
}

const char kSignature[] = "\x89PNG\r\n\x1a\n";

}  // namespace

std::string encode_png(int width, int height, const std::vector<uint8_t>& rgb) {
  GRL_CHECK(rgb.size() == static_cast<size_t>(width) * height * 3, "PNG data size");
  std::string raw;
  raw.reserve(static_cast<size_t>(height) * (width * 3 + 1));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    raw.append(reinterpret_cast<const char*>(&rgb[static_cast<size_t>(y) * width * 3]),
               static_cast<size_t>(width) * 3);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                6) != Z_OK)
    throw Error("PNG compression failed");
  z.resize(size);
  std::string out(kSignature, 8);
  std::string ihdr;
  put_u32(&ihdr, static_cast<uint32_t>(width));
  put_u32(&ihdr, static_cast<uint32_t>(height));
  ihdr +=
      std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter set, no interlace
  chunk(&out, "IHDR", ihdr);
  chunk(&out, "IDAT", z);
  chunk(&out, "IEND", "");
  return out;
}

bool decode_png(const std::string& data, int* width, int* height, std::vector<uint8_t>* rgb) {
  if (data.size() < 8 || data.compare(0, 8, std::string(kSignature, 8)) != 0) return false;
  size_t at = 8;
  std::string z;
  int w = 0, h = 0, channels = 0;
  while (at + 12 <= data.size()) {
    const uint32_t len = get_u32(data, at);
    const std::string type = data.substr(at + 4, 4);
    if (at + 12 + len > data.size()) return false;
    const std::string body = data.substr(at + 8, len);
    if (type == "IHDR") {
      if (len != 13) return false;
      w = static_cast<int>(get_u32(body, 0));
      h = static_cast<int>(get_u32(body, 4));
      if (body[8] != 8 || body[12] != 0) return false;
      channels = body[9] == 2 ? 3 : body[9] == 6 ? 4 : 0;
      if (channels == 0) return false;
    } else if (type == "IDAT") {
      z += body;
    } else if (type == "IEND") {
      break;
    }
    at += 12 + len;
  }
  if (w <= 0 || h <= 0) return false;
  const size_t stride = static_cast<size_t>(w) * channels;
  uLongf size = static_cast<uLongf>((stride + 1) * h);
  std::string raw(size, '\0');
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                 reinterpret_cast<const Bytef*>(z.data()), static_cast<uLong>(z.size())) != Z_OK ||
      size != raw.size())
    return false;
  std::vector<uint8_t> cur(stride), prev(stride, 0);
  rgb->assign(static_cast<size_t>(w) * h * 3, 0);
  for (int y = 0; y < h; ++y) {
    const uint8_t filter = static_cast<uint8_t>(raw[y * (stride + 1)]);
    for (size_t i = 0; i < stride; ++i) {
      const int x = static_cast<uint8_t>(raw[y * (stride + 1) + 1 + i]);
      const int a = i >= static_cast<size_t>(channels) ? cur[i - channels] : 0;
      const int b = prev[i];
      const int c = i >= static_cast<size_t>(channels) ? prev[i - channels] : 0;
      int pred = 0;
      switch (filter) {
        case 0:
          pred = 0;
          break;
        case 1:
          pred = a;
          break;
        case 2:
          pred = b;
          break;
        case 3:
          pred = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          return false;
      }
      cur[i] = static_cast<uint8_t>(x + pred);
    }
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k)
        (*rgb)[(static_cast<size_t>(y) * w + x) * 3 + k] =
            cur[static_cast<size_t>(x) * channels + k];
    std::swap(cur, prev);
  }
  *width = w;
  *height = h;
  return true;
}

}  // namespace grl
