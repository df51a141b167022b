// visualizer/glut (manual AA.1): one window per visualization, redrawn by a GLUT thread while
// learning runs. Keys go to the window's visualization ('s' saves a field at `savepoints`
// resolution, 'i' a slice); closing a window hides that visualization only.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <thread>

#include "grl/core/log.h"
#include "grl/visualizations/visualization.h"

// After Eigen (through the grl headers): X11 defines macros (Success, None) that Eigen uses as
// names.
#include <GL/freeglut.h>
#include <X11/Xlib.h>

namespace grl {
namespace {

// The OpenGL backend of Canvas (fixed-function pipeline, world coordinates via glOrtho).
class GlCanvas : public Canvas {
 public:
  GlCanvas(int width, int height) : width_(std::max(1, width)), height_(std::max(1, height)) {
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  void view(double x0, double y0, double x1, double y1) override {
    x0_ = x0, y0_ = y0, x1_ = x1 != x0 ? x1 : x0 + 1, y1_ = y1 != y0 ? y1 : y0 + 1;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(x0_, x1_, y0_, y1_, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  void clear(Color c) override {
    glClearColor(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }
  void line(Point2 a, Point2 b, Color c, double width_px) override {
    // A quad of the requested pixel width (glLineWidth is limited on many drivers).
    const double sx = (x1_ - x0_) / width_, sy = (y1_ - y0_) / height_;
    double dx = (b.x - a.x) / sx, dy = (b.y - a.y) / sy;
    const double len = std::hypot(dx, dy);
    if (len == 0)
      dx = 1, dy = 0;
    else
      dx /= len, dy /= len;
    const double h = std::max(width_px, 1.0) / 2;
    const double nx = -dy * h * sx, ny = dx * h * sy;
    color(c);
    glBegin(GL_QUADS);
    glVertex2d(a.x + nx, a.y + ny);
    glVertex2d(b.x + nx, b.y + ny);
    glVertex2d(b.x - nx, b.y - ny);
    glVertex2d(a.x - nx, a.y - ny);
    glEnd();
  }
  void polygon(const std::vector<Point2>& points, Color c) override {
    if (points.size() < 3) return;
    // Even-odd fill of any simple polygon with the stencil buffer.
    double xmin = points[0].x, xmax = xmin, ymin = points[0].y, ymax = ymin;
    for (const Point2& p : points)
      xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y),
      ymax = std::max(ymax, p.y);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0, 1);
    glStencilOp(GL_INVERT, GL_INVERT, GL_INVERT);
    glBegin(GL_TRIANGLE_FAN);
    for (const Point2& p : points) glVertex2d(p.x, p.y);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    color(c);
    glRectd(xmin, ymin, xmax, ymax);
    glDisable(GL_STENCIL_TEST);
  }
  void circle(Point2 centre, double radius, Color c) override {
    const double rx = std::max(std::abs(radius), 0.75 * (x1_ - x0_) / width_);
    const double ry = std::max(std::abs(radius), 0.75 * (y1_ - y0_) / height_);
    color(c);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2d(centre.x, centre.y);
    for (int i = 0; i <= 48; ++i) {
      const double a = 2 * 3.14159265358979323846 * i / 48;
      glVertex2d(centre.x + rx * std::cos(a), centre.y + ry * std::sin(a));
    }
    glEnd();
  }
  void image(const Image& img) override {
    if (img.width <= 0 || img.height <= 0) return;
    bytes_.resize(img.pixels.size() * 3);
    for (size_t i = 0; i < img.pixels.size(); ++i) {
      bytes_[3 * i] = byte(img.pixels[i].r);
      bytes_[3 * i + 1] = byte(img.pixels[i].g);
      bytes_[3 * i + 2] = byte(img.pixels[i].b);
    }
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, img.width, img.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 bytes_.data());
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);  // texture row 0 is the bottom row of the image, as in Image
    glTexCoord2d(0, 0), glVertex2d(img.x0, img.y0);
    glTexCoord2d(1, 0), glVertex2d(img.x1, img.y0);
    glTexCoord2d(1, 1), glVertex2d(img.x1, img.y1);
    glTexCoord2d(0, 1), glVertex2d(img.x0, img.y1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &texture);
  }

 private:
  static unsigned char byte(double v) {
    return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  }
  static void color(Color c) { glColor3d(c.r, c.g, c.b); }
  int width_, height_;
  double x0_ = 0, y0_ = 0, x1_ = 1, y1_ = 1;
  std::vector<unsigned char> bytes_;
};

// Window id -> visualization, used by the GLUT callbacks (all in the GLUT thread).
std::map<int, const Visualization*>& windows() {
  static std::map<int, const Visualization*> w;
  return w;
}
std::map<int, bool>& closed() {
  static std::map<int, bool> c;
  return c;
}

void on_key(unsigned char key, int, int) {
  auto it = windows().find(glutGetWindow());
  if (it == windows().end()) return;
  visualization_hub::with(it->second, [key](Visualization& v) { v.press(key); });
}

void on_close() { closed()[glutGetWindow()] = true; }

void on_display() {}  // drawing happens in the thread's loop

class GlutVisualizer : public Visualizer {
 public:
  static void request(const std::string& role, ConfigurationRequest* config) {
    config->push_back(CRP::Double("interval", "Seconds between redraws", 0.05).range(0.001, 10));
    config->push_back(CRP::Int("height", "Initial window height in pixels", 400).range(16, 4096));
  }

  void configure(Configuration& config) override {
    interval_ = config.get<double>("interval");
    height_ = config.get<int>("height");
    if (running().exchange(true))
      throw ConfigError(
          "only one visualizer/glut can run at a time (GLUT has one main loop per process)",
          path());
    XInitThreads();  // Xlib is used from this thread (the check below) and the GLUT thread
    Display* display = XOpenDisplay(nullptr);
    if (display == nullptr) {
      running() = false;
      const char* name = std::getenv("DISPLAY");
      throw ConfigError(std::string("visualizer/glut cannot open the X display '") +
                            (name ? name : "") +
                            "'; use visualizer/file to render pictures without a display",
                        path());
    }
    XCloseDisplay(display);
    thread_ = std::thread([this] { loop(); });
  }

  ~GlutVisualizer() override {
    stop_ = true;
    if (thread_.joinable()) {
      thread_.join();
      running() = false;
    }
  }

 private:
  static std::atomic<bool>& running() {
    static std::atomic<bool> r{false};
    return r;
  }

  void loop() {
    int argc = 1;
    char name[] = "grl";
    char* argv[] = {name, nullptr};
    glutInit(&argc, argv);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_STENCIL);
    std::map<const Visualization*, int> open;
    while (!stop_) {
      glutMainLoopEvent();
      // Windows for new visualizations; none for those that were destroyed or closed.
      std::map<const Visualization*, bool> seen;
      visualization_hub::for_each([&](Visualization& v) {
        seen[&v] = true;
        auto it = open.find(&v);
        if (it == open.end()) {
          // Side by side, so that without a window manager no window hides another.
          const int width = std::max(16, static_cast<int>(std::lround(height_ * v.aspect())));
          glutInitWindowPosition(next_x_, 0);
          glutInitWindowSize(width, height_);
          next_x_ += width + 8;
          const int id = glutCreateWindow(v.title().c_str());
          glutDisplayFunc(on_display);
          glutKeyboardFunc(on_key);
          glutCloseFunc(on_close);
          windows()[id] = &v;
          it = open.emplace(&v, id).first;
        }
        const int id = it->second;
        if (closed()[id]) return;
        glutSetWindow(id);
        GlCanvas canvas(glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
        v.render(canvas);
        glutSwapBuffers();
      });
      for (auto it = open.begin(); it != open.end();) {
        if (seen.count(it->first)) {
          ++it;
          continue;
        }
        if (!closed()[it->second]) glutDestroyWindow(it->second);
        windows().erase(it->second);
        it = open.erase(it);
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(interval_));
    }
    for (auto& [v, id] : open)
      if (!closed()[id]) glutDestroyWindow(id);
    windows().clear();
    closed().clear();
    glutMainLoopEvent();
    glutExit();
  }

  double interval_ = 0.05;
  int height_ = 400, next_x_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

GRL_REGISTER_TYPE(GlutVisualizer, "visualizer/glut", "Visualizer based on the GLUT library");

}  // namespace
}  // namespace grl
