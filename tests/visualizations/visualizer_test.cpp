// The visualizers end to end: every sample configuration of cfg/visualization renders PNG files
// through grld, drawing never changes learning results, and under Xvfb visualizer/glut opens a
// window whose screenshot shows the pendulum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "grl/core/configurable.h"
#include "grl/visualizations/canvas.h"
#include "support/test_util.h"

namespace grl::testing {
namespace {

// The configuration a cfg/visualization file is meant for, from its "#   grld cfg/...
// cfg/visualization/x.yaml" line.
std::string base_config(const std::string& overlay) {
  std::istringstream in(read_file(overlay));
  static const std::regex usage(R"(#\s+grld (cfg/\S+\.yaml) cfg/visualization/\S+\.yaml.*)");
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_match(line, m, usage)) return m[1];
  return "";
}

struct Picture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  size_t colours() const {
    std::set<uint32_t> c;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3)
      c.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
    return c.size();
  }
};

bool load_png(const std::string& path, Picture* p) {
  return decode_png(read_file(path), &p->width, &p->height, &p->rgb);
}

TEST(Visualizer, EverySampleConfigurationRendersPictures) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("cfg/visualization"))) {
    const std::string overlay = entry.path().string();
    if (entry.path().extension() != ".yaml" || overlay.find("glut") != std::string::npos) continue;
    SCOPED_TRACE(overlay);
    const std::string base = base_config(overlay);
    ASSERT_FALSE(base.empty()) << overlay
                               << " has no '#   grld cfg/... cfg/visualization/...' usage line";
    // At 1000 steps per second the signal plots (sampled every 10 ms) get enough points.
    const std::string dir = temp_dir("vis_" + entry.path().stem().string());
    std::string out;
    const int status = run_command(
        binary_path("grld") + " --quiet " + shell_quoted(source_path(base)) + " " +
            shell_quoted(overlay) + " experiment/trials=2 experiment/rate=1000 experiment/output=" +
            shell_quoted(dir + "/out") + " visualizer/output=" + shell_quoted(dir + "/pics"),
        &out);
    ASSERT_EQ(status, 0) << out;
    std::vector<std::string> pictures;
    for (const auto& p : std::filesystem::directory_iterator(dir + "/pics"))
      pictures.push_back(p.path().string());
    EXPECT_FALSE(pictures.empty());
    for (const std::string& path : pictures) {
      Picture p;
      ASSERT_TRUE(load_png(path, &p)) << path;
      EXPECT_EQ(p.height, 400) << path;
      EXPECT_GE(p.colours(), 3u) << path << " is (nearly) blank";
    }
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST(Visualizer, PendulumValueFieldShowsTheLearnedValues) {
  // After 60 episodes the swing-up value is far from uniform: the field uses most of the ramp.
  const std::string dir = temp_dir("vis_value");
  std::string out;
  ASSERT_EQ(run_command(binary_path("grld") + " --quiet " +
                            shell_quoted(source_path("cfg/pendulum/sarsa_tc.yaml")) + " " +
                            shell_quoted(source_path("cfg/visualization/pendulum.yaml")) +
                            " experiment/trials=60 visualizer/interval=0 experiment/output=" +
                            shell_quoted(dir + "/out") +
                            " visualizer/output=" + shell_quoted(dir + "/pics"),
                        &out),
            0)
      << out;
  Picture p;
  ASSERT_TRUE(load_png(dir + "/pics/value.png", &p));
  int red = 0, blue = 0;
  for (size_t i = 0; i + 2 < p.rgb.size(); i += 3) {
    red += p.rgb[i] > 200 && p.rgb[i + 2] < 60;
    blue += p.rgb[i + 2] > 200 && p.rgb[i] < 60;
  }
  EXPECT_GT(red, 100);
  EXPECT_GT(blue, 100);
  EXPECT_GE(p.colours(), 50u);
}

// Columns 1-5 of an online_learning output file (the wall time differs between runs).
std::string without_wall_time(const std::string& text) {
  std::istringstream in(text);
  std::string result;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string f;
    for (int i = 0; i < 5 && fields >> f; ++i) result += f + " ";
    result += "\n";
  }
  return result;
}

TEST(Visualizer, DrawingDoesNotChangeLearningResults) {
  // The visualizer evaluates the policy every 10 ms while learning runs; it reads the models only
  // at the learning loop's pause points, so every number of the run is unchanged.
  const std::string dir = temp_dir("vis_determinism");
  const std::string common = binary_path("grld") + " --quiet " +
                             shell_quoted(source_path("cfg/pendulum/sarsa_tc.yaml")) +
                             " experiment/trials=40";
  std::string out;
  ASSERT_EQ(run_command(common + " experiment/output=" + shell_quoted(dir + "/plain"), &out), 0)
      << out;
  ASSERT_EQ(
      run_command(common + " " + shell_quoted(source_path("cfg/visualization/pendulum.yaml")) +
                      " visualizer/interval=0.01 value/points=256 experiment/output=" +
                      shell_quoted(dir + "/drawn") +
                      " visualizer/output=" + shell_quoted(dir + "/pics"),
                  &out),
      0)
      << out;
  const std::string plain = without_wall_time(read_file(dir + "/plain-0.txt"));
  EXPECT_FALSE(plain.empty());
  EXPECT_EQ(plain, without_wall_time(read_file(dir + "/drawn-0.txt")));
}

TEST(Visualizer, NumberedFramesAreWrittenWhileLearningRuns) {
  const std::string dir = temp_dir("vis_frames");
  std::string out;
  // 8 episodes of 100 steps at 200 Hz take 4 s: at 0.5 s per picture, several frames.
  ASSERT_EQ(
      run_command(
          binary_path("grld") + " --quiet " +
              shell_quoted(source_path("cfg/pendulum/sarsa_tc.yaml")) + " " +
              shell_quoted(source_path("cfg/visualization/pendulum.yaml")) +
              " experiment/trials=8 experiment/rate=200 visualizer/interval=0.5 visualizer/frames=1"
              " experiment/output=" +
              shell_quoted(dir + "/out") + " visualizer/output=" + shell_quoted(dir + "/pics"),
          &out),
      0)
      << out;
  int frames = 0;
  for (const auto& p : std::filesystem::directory_iterator(dir + "/pics")) {
    const std::string name = p.path().filename().string();
    EXPECT_TRUE(std::regex_match(name, std::regex(R"((visualization|value|angle)-\d{6}\.png)")))
        << name;
    frames += name.rfind("visualization-", 0) == 0;
  }
  EXPECT_GE(frames, 3);
}

// The numbered frames <prefix>-NNNNNN.png of a directory, in order.
std::vector<std::string> frames_of(const std::string& dir, const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& p : std::filesystem::directory_iterator(dir)) {
    const std::string name = p.path().filename().string();
    if (std::regex_match(name, std::regex(prefix + R"(-\d{6}\.png)"))) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Column `column` (0-based) of every data line of an output file.
std::vector<double> column_of(const std::string& file, int column) {
  std::vector<double> values;
  std::istringstream in(read_file(file));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double v = 0;
    for (int i = 0; i <= column && fields >> v; ++i) {
    }
    values.push_back(v);
  }
  return values;
}

std::string frame_name(const std::string& prefix, int n) {
  char number[16];
  std::snprintf(number, sizeof(number), "-%06d.png", n);
  return prefix + number;
}

// Pictures of the pendulum and of its value function, every 150 control steps in the learning
// thread (no wall-clock renders).
const char* kStepOverlay = R"(visualizer:
  type: visualizer/file
  interval: 0
  steps: 150
  frames: 1
  height: 120
visualization:
  type: visualization/pendulum
  state: experiment/environment/state
value:
  type: visualization/field/policy/value
  policy: experiment/test_agent/policy
  field_dims: [0, 1]
  points: 256
  state: experiment/state
)";

TEST(Visualizer, StepFramesAreTheSameInEveryRun) {
  const std::string dir = temp_dir("vis_steps");
  std::ofstream(dir + "/steps.yaml") << kStepOverlay;
  // Every episode reported (no tests), so the output's Steps column counts all control steps.
  const auto run = [&](const std::string& name) {
    std::string out;
    EXPECT_EQ(
        run_command(binary_path("grld") + " --quiet " +
                        shell_quoted(source_path("cfg/pendulum/sarsa_tc.yaml")) + " " +
                        shell_quoted(dir + "/steps.yaml") +
                        " experiment/trials=5 experiment/test_interval=-1 experiment/output=" +
                        shell_quoted(dir + "/" + name) +
                        " visualizer/output=" + shell_quoted(dir + "/" + name + "-pics"),
                    &out),
        0)
        << out;
  };
  run("a");
  run("b");
  const std::vector<double> steps = column_of(dir + "/a-0.txt", 1);
  ASSERT_EQ(steps.size(), 5u);
  const int total = static_cast<int>(steps.back());
  EXPECT_GT(total, 300);
  // A frame after every 150 steps, and one when learning ends.
  const size_t expected = static_cast<size_t>(total / 150 + 1);
  for (const std::string prefix : {"visualization", "value"}) {
    SCOPED_TRACE(prefix);
    const std::vector<std::string> a = frames_of(dir + "/a-pics", prefix);
    ASSERT_EQ(a.size(), expected);
    EXPECT_EQ(a.front(), frame_name(prefix, 1));
    EXPECT_EQ(a.back(), frame_name(prefix, static_cast<int>(expected)));
    EXPECT_EQ(frames_of(dir + "/b-pics", prefix), a);
    for (const std::string& name : a) {
      const std::string png = read_file(dir + "/a-pics/" + name);
      EXPECT_FALSE(png.empty()) << name;
      EXPECT_TRUE(png == read_file(dir + "/b-pics/" + name)) << name << " differs between runs";
    }
  }
  // The frames show different moments: the pendulum moves between the first two.
  EXPECT_NE(read_file(dir + "/a-pics/" + frame_name("visualization", 1)),
            read_file(dir + "/a-pics/" + frame_name("visualization", 2)));
}

TEST(Visualizer, BatchLearningIsShownWhileItLearns) {
  // The value field of the policy after every 2500 learned transitions (pause points of
  // experiment/batch_learning): the frames of one run differ, as learning goes on between them,
  // and the run's results are those of a run without pictures.
  const std::string dir = temp_dir("vis_batch");
  std::ofstream(dir + "/batch.yaml") << R"(visualizer:
  type: visualizer/file
  interval: 0
  steps: 2500
  frames: 1
  height: 100
value:
  type: visualization/field/policy/value
  policy: experiment/predictor/policy
  field_dims: [0, 1]
  points: 256
  state: experiment/state
)";
  const std::string common = binary_path("grld") + " --quiet " +
                             shell_quoted(source_path("cfg/pendulum/batch_q_tc.yaml")) +
                             " experiment/batches=2 experiment/batch_size=5000"
                             " experiment/predictor/policy/projector/memory=65536";
  std::string out;
  ASSERT_EQ(run_command(common + " experiment/output=" + shell_quoted(dir + "/plain"), &out), 0)
      << out;
  ASSERT_EQ(run_command(common + " " + shell_quoted(dir + "/batch.yaml") +
                            " experiment/output=" + shell_quoted(dir + "/drawn") +
                            " visualizer/output=" + shell_quoted(dir + "/pics"),
                        &out),
            0)
      << out;
  const std::string plain = read_file(dir + "/plain-0.txt");
  EXPECT_FALSE(plain.empty());
  EXPECT_EQ(plain, read_file(dir + "/drawn-0.txt"));
  // Steps: 10000 learned transitions and the test episodes (discrete time: their time is their
  // number of steps).
  const std::vector<double> test_steps = column_of(dir + "/drawn-0.txt", 3);
  ASSERT_EQ(test_steps.size(), 2u);
  const int total = 10000 + static_cast<int>(test_steps[0] + test_steps[1]);
  const std::vector<std::string> frames = frames_of(dir + "/pics", "value");
  ASSERT_EQ(frames.size(), static_cast<size_t>(total / 2500 + 1));
  std::set<std::string> distinct;
  for (const std::string& name : frames) {
    Picture p;
    ASSERT_TRUE(load_png(dir + "/pics/" + name, &p)) << name;
    EXPECT_GE(p.colours(), 3u) << name << " is (nearly) blank";
    distinct.insert(read_file(dir + "/pics/" + name));
  }
  // Frames 1 to 4 come from inside the learning loop (after 2500, 5000, 7500 and 10000 steps),
  // each with more transitions learned than the one before.
  EXPECT_GE(distinct.size(), 4u);
}

// XWD screenshot (xwd -root): counts pixels near an RGB colour.
struct Screenshot {
  int width = 0, height = 0;
  std::vector<uint32_t> pixels;  // 0xRRGGBB
  int count(int r, int g, int b, int tolerance) const {
    int n = 0;
    for (uint32_t p : pixels) {
      const int pr = (p >> 16) & 0xff, pg = (p >> 8) & 0xff, pb = p & 0xff;
      n += std::abs(pr - r) <= tolerance && std::abs(pg - g) <= tolerance &&
           std::abs(pb - b) <= tolerance;
    }
    return n;
  }
};

bool parse_xwd(const std::string& data, Screenshot* shot) {
  auto u32 = [&](size_t at) {
    return static_cast<uint32_t>(static_cast<uint8_t>(data[at])) << 24 |
           static_cast<uint8_t>(data[at + 1]) << 16 | static_cast<uint8_t>(data[at + 2]) << 8 |
           static_cast<uint8_t>(data[at + 3]);
  };
  if (data.size() < 100) return false;
  const uint32_t header = u32(0), width = u32(16), height = u32(20), byte_order = u32(28),
                 bpp = u32(44), stride = u32(48), ncolors = u32(76);
  // Xvfb reports 24 or 32 bits per pixel for the same 4-byte pixels; the stride says which.
  if ((bpp != 24 && bpp != 32) || width == 0)
    return (void)std::fprintf(stderr, "xwd: %u bits per pixel\n", bpp), false;
  const uint32_t bytes = stride / width;
  if (bytes != 3 && bytes != 4)
    return (void)std::fprintf(stderr, "xwd: %u bytes per pixel\n", bytes), false;
  const size_t start = header + static_cast<size_t>(ncolors) * 12;
  if (data.size() < start + static_cast<size_t>(stride) * height)
    return (void)std::fprintf(stderr, "xwd: %zu bytes, expected %zu\n", data.size(),
                              start + static_cast<size_t>(stride) * height),
           false;
  shot->width = static_cast<int>(width);
  shot->height = static_cast<int>(height);
  shot->pixels.clear();
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const size_t at = start + static_cast<size_t>(y) * stride + x * bytes;
      uint32_t v = 0;
      for (uint32_t k = 0; k < bytes; ++k) {
        const uint32_t b = static_cast<uint8_t>(data[at + k]);
        v |= byte_order == 0 ? b << (8 * k) : b << (8 * (bytes - 1 - k));
      }
      shot->pixels.push_back(v & 0xffffff);
    }
  return true;
}

TEST(Visualizer, GlutWindowUnderXvfbShowsThePendulum) {
  if (Registry::instance().find("visualizer/glut") == nullptr)
    GTEST_SKIP() << "built without addons/gl";
  std::string out;
  if (run_command("command -v Xvfb && command -v xwd", &out) != 0)
    GTEST_SKIP() << "Xvfb or xwd not installed";
  const std::string dir = temp_dir("vis_glut");
  // The screenshot is taken while learning runs (5 episodes at 100 Hz).
  const std::string script = dir + "/run.sh";
  std::ofstream(script)
      << "set -u\n"
         // Xvfb picks a free display itself and writes its number once it accepts
         // connections (no race with other servers starting at the same time).
         // -noreset: by default an X server resets when its last client leaves, and refuses
         // connections while it does, so grld could fail to connect just after the xwd probe.
         "Xvfb -displayfd 3 -screen 0 1024x480x24 -br -nolisten tcp -noreset 3>" +
             shell_quoted(dir + "/display") + " >" + shell_quoted(dir + "/xvfb.log") +
             " 2>&1 & xvfb=$!\n"
             "for i in $(seq 600); do [ -s " +
             shell_quoted(dir + "/display") +
             " ] && break; sleep 0.1; done\n"
             "d=$(cat " +
             shell_quoted(dir + "/display") +
             ")\n"
             // ... and until it answers a client (xwd), since a server that stopped just before
             // may still hold the display's abstract socket for a moment.
             "for i in $(seq 600); do xwd -root -silent -display :$d >/dev/null 2>&1 && break; "
             "sleep 0.1; done\n"
             "DISPLAY=:$d " +
             without_leak_check() + binary_path("grld") + " --quiet " +
             shell_quoted(source_path("cfg/pendulum/sarsa_tc.yaml")) + " " +
             shell_quoted(source_path("cfg/visualization/pendulum_glut.yaml")) +
             " experiment/trials=5 experiment/rate=100 experiment/output=" +
             shell_quoted(dir + "/out") +
             " & grld=$!\n"
             "sleep 3\n"
             "xwd -root -silent -display :$d > " +
             shell_quoted(dir + "/shot.xwd") +
             "; shot=$?\n"
             "wait $grld; status=$?\n"
             "kill $xvfb; wait $xvfb 2>/dev/null\n"
             "[ $status -ne 0 ] && { echo \"Xvfb on :$d said:\"; cat " +
             shell_quoted(dir + "/xvfb.log") +
             "; }\n"
             "[ $shot -eq 0 ] && exit $status || exit 90\n";
  ASSERT_EQ(run_command("sh " + shell_quoted(script), &out), 0) << out;
  Screenshot shot;
  const std::string xwd = read_file(dir + "/shot.xwd");
  ASSERT_TRUE(parse_xwd(xwd, &shot)) << xwd.size() << " bytes; " << out;
  EXPECT_EQ(shot.width, 1024);
  EXPECT_EQ(shot.height, 480);
  // The pendulum window's white background and blue pole, and the value window's jet colours.
  EXPECT_GT(shot.count(255, 255, 255, 2), 20000);
  EXPECT_GT(shot.count(26, 51, 217, 3), 200);
  EXPECT_GT(shot.count(0, 0, 0, 0), 1000);  // the black root window around them
}

}  // namespace
}  // namespace grl::testing
