#include "snake_dc/video/run_video.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "snake_dc/runtime/child_process.hpp"

namespace snake_dc::video {

namespace {

using Rgb = std::array<std::uint8_t, 3>;

// ---- The run folder's CSV files -------------------------------------------------------------

std::vector<std::vector<std::string>> read_csv(const std::string& path, std::vector<std::string>& header) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("video: cannot read '" + path + "'");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream s(l);
    std::string c;
    while (std::getline(s, c, ',')) cells.push_back(c);
    return cells;
  };
  if (!std::getline(in, line)) throw std::runtime_error("video: '" + path + "' is empty (no header)");
  header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(split(line));
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::string& path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error("video: '" + path + "' has no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

struct BodyFrame {
  double t = 0, cx = 0, cy = 0;
  std::vector<std::array<double, 3>> links;  // head to tail, m
};
struct Window {
  double s_left, s_right;
  int mode;  // 0 NC, 1 PDC, 2 NDC
};
struct Obstacle {
  double x, y, radius, sx, sy, yaw, z, sz;  // z, sz: rocks' centre height and size (0 when absent)
};

struct RunData {
  std::vector<BodyFrame> body;
  std::vector<std::pair<double, std::vector<Window>>> windows;  // by controller time, lateral plane
  std::vector<Obstacle> obstacles;
};

RunData load_run(const std::string& dir) {
  RunData run;
  std::vector<std::string> h;
  const std::string gt_path = dir + "/ground_truth.csv";
  const auto gt = read_csv(gt_path, h);
  const std::size_t t = column(h, "t", gt_path), cx = column(h, "cx", gt_path), cy = column(h, "cy", gt_path);
  const std::size_t x0 = column(h, "x0", gt_path);
  const auto z_at = std::find(h.begin(), h.end(), "z0");  // newer runs: link heights after the x, y
  const std::size_t z0 = z_at == h.end() ? 0 : static_cast<std::size_t>(z_at - h.begin());
  const std::size_t links = ((z0 ? z0 : h.size()) - x0) / 2;
  for (const auto& r : gt) {
    if (r.size() != h.size())
      throw std::runtime_error("video: '" + gt_path + "': a row of " + std::to_string(r.size()) +
                               " cells, header has " + std::to_string(h.size()));
    BodyFrame f{std::stod(r[t]), std::stod(r[cx]), std::stod(r[cy]), {}};
    for (std::size_t i = 0; i < links; ++i)
      f.links.push_back({std::stod(r[x0 + 2 * i]), std::stod(r[x0 + 2 * i + 1]), z0 ? std::stod(r[z0 + i]) : 0.0});
    run.body.push_back(std::move(f));
  }
  if (run.body.empty()) throw std::runtime_error("video: '" + gt_path + "' has no rows");
  const std::string cs_path = dir + "/controller_state.csv";
  const auto cs = read_csv(cs_path, h);
  const std::size_t ct = column(h, "t", cs_path), plane = column(h, "plane", cs_path),
                    sl = column(h, "s_left", cs_path), sr = column(h, "s_right", cs_path),
                    mode = column(h, "mode", cs_path);
  for (const auto& r : cs) {
    if (r.size() != h.size() || r[plane] != "lateral") continue;
    const double time = std::stod(r[ct]);
    if (run.windows.empty() || run.windows.back().first != time) run.windows.push_back({time, {}});
    const int m = r[mode] == "PDC" ? 1 : r[mode] == "NDC" ? 2 : 0;
    run.windows.back().second.push_back({std::stod(r[sl]), std::stod(r[sr]), m});
  }
  const std::string ob_path = dir + "/obstacles.csv";
  const auto ob = read_csv(ob_path, h);
  const std::size_t ox = column(h, "x", ob_path), oy = column(h, "y", ob_path), rad = column(h, "radius", ob_path),
                    osx = column(h, "sx", ob_path), osy = column(h, "sy", ob_path), yaw = column(h, "yaw", ob_path);
  const auto zc = std::find(h.begin(), h.end(), "z"), szc = std::find(h.begin(), h.end(), "sz");
  for (const auto& r : ob)
    if (r.size() == h.size())
      run.obstacles.push_back({std::stod(r[ox]), std::stod(r[oy]), std::stod(r[rad]), std::stod(r[osx]),
                               std::stod(r[osy]), std::stod(r[yaw]),
                               zc == h.end() ? 0.0 : std::stod(r[static_cast<std::size_t>(zc - h.begin())]),
                               szc == h.end() ? 0.0 : std::stod(r[static_cast<std::size_t>(szc - h.begin())])});
  return run;
}

// ---- Drawing ---------------------------------------------------------------------------------

// World (m) to pixels: the whole path with a margin, same scale on both axes, y up. Top view for
// planar runs; for the rock pile an oblique one, the ground seen from the -y side at kElevation
// (screen up = y sin e + z cos e), so the rocks' heights and the body over them show.
constexpr double kElevation = 0.96;  // rad, 55 degrees above the ground
struct View {
  double x0 = 0, y0 = 0, scale = 1;
  int height = 0;
  bool oblique = false;
  double up(double y, double z) const { return oblique ? y * std::sin(kElevation) + z * std::cos(kElevation) : y; }
  double px(double x) const { return (x - x0) * scale; }
  double py(double y, double z = 0) const { return height - (up(y, z) - y0) * scale; }
};

View fit(const RunData& run, int width, int height) {
  View v;
  v.oblique = std::any_of(run.obstacles.begin(), run.obstacles.end(), [](const Obstacle& o) { return o.sz > 0; });
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  for (const auto& f : run.body)
    for (const auto& p : f.links) {
      lo_x = std::min(lo_x, p[0]);
      hi_x = std::max(hi_x, p[0]);
      lo_y = std::min(lo_y, v.up(p[1], p[2]));
      hi_y = std::max(hi_y, v.up(p[1], p[2]));
    }
  const double margin = 0.3, min_size = 1.2;
  double w = std::max(hi_x - lo_x + 2 * margin, min_size), h = std::max(hi_y - lo_y + 2 * margin, min_size);
  const double aspect = static_cast<double>(width) / height;
  if (w / h < aspect)
    w = h * aspect;
  else
    h = w / aspect;
  v.scale = width / w;
  v.x0 = 0.5 * (lo_x + hi_x) - w / 2;
  v.y0 = 0.5 * (lo_y + hi_y) - h / 2;
  v.height = height;
  return v;
}

struct Canvas {
  Image& img;
  void put(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    const std::size_t i = img.index(x, y);
    img.rgb[i] = c[0];
    img.rgb[i + 1] = c[1];
    img.rgb[i + 2] = c[2];
  }
  void disc(double cx, double cy, double r, const Rgb& c) {
    r = std::max(r, 1.0);
    for (int y = static_cast<int>(cy - r); y <= static_cast<int>(cy + r) + 1; ++y)
      for (int x = static_cast<int>(cx - r); x <= static_cast<int>(cx + r) + 1; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) put(x, y, c);
  }
  // A segment `width` px thick: discs along it.
  void line(double x0, double y0, double x1, double y1, double width, const Rgb& c) {
    const double n = std::max(1.0, std::hypot(x1 - x0, y1 - y0));
    for (double k = 0; k <= n; k += 1.0) disc(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n, width / 2, c);
  }
  // A rectangle of half sizes (a, b) px turned by yaw (screen y down: angle mirrored).
  void box(double cx, double cy, double a, double b, double yaw, const Rgb& c) {
    const double r = std::hypot(a, b), cs = std::cos(yaw), sn = std::sin(yaw);
    for (int y = static_cast<int>(cy - r); y <= static_cast<int>(cy + r) + 1; ++y)
      for (int x = static_cast<int>(cx - r); x <= static_cast<int>(cx + r) + 1; ++x) {
        const double dx = x - cx, dy = -(y - cy);
        if (std::abs(dx * cs + dy * sn) <= a && std::abs(-dx * sn + dy * cs) <= b) put(x, y, c);
      }
  }
  // A convex polygon (screen points in order).
  void polygon(const std::vector<std::array<double, 2>>& p, const Rgb& c) {
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (const auto& q : p) {
      lo_x = std::min(lo_x, q[0]), hi_x = std::max(hi_x, q[0]);
      lo_y = std::min(lo_y, q[1]), hi_y = std::max(hi_y, q[1]);
    }
    for (int y = static_cast<int>(lo_y); y <= static_cast<int>(hi_y) + 1; ++y)
      for (int x = static_cast<int>(lo_x); x <= static_cast<int>(hi_x) + 1; ++x) {
        bool pos = false, neg = false;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const auto& a = p[i];
          const auto& b = p[(i + 1) % p.size()];
          const double cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
          pos = pos || cross > 0;
          neg = neg || cross < 0;
        }
        if (!(pos && neg)) put(x, y, c);
      }
  }
  // Text in a 3x5 pixel font scaled by `s` (digits, '.', ' ', ':', and t d m s).
  void text(int x, int y, const std::string& t, int s, const Rgb& c) {
    static const std::map<char, const char*> glyphs = {
        {'0', "111101101101111"}, {'1', "010110010010111"}, {'2', "111001111100111"}, {'3', "111001111001111"},
        {'4', "101101111001001"}, {'5', "111100111001111"}, {'6', "111100111101111"}, {'7', "111001001001001"},
        {'8', "111101111101111"}, {'9', "111101111001111"}, {'.', "000000000000010"}, {' ', "000000000000000"},
        {':', "000010000010000"}, {'t', "010111010010011"}, {'d', "001001111101111"}, {'m', "000111111101101"},
        {'s', "111100111001111"}, {'-', "000000111000000"}};
    for (char ch : t) {
      auto it = glyphs.find(ch);
      if (it != glyphs.end())
        for (int gy = 0; gy < 5; ++gy)
          for (int gx = 0; gx < 3; ++gx)
            if (it->second[gy * 3 + gx] == '1')
              for (int k = 0; k < s * s; ++k) put(x + gx * s + k % s, y + gy * s + k / s, c);
      x += 4 * s;
    }
  }
};

const Rgb& mode_colour(int mode) { return mode == 1 ? kModePdc : mode == 2 ? kModeNdc : kModeNc; }

// The static part: background and obstacles.
Image background(const RunData& run, const View& v, const VideoOptions& o) {
  Image img{o.width, o.height, {}};
  img.rgb.resize(img.index(0, o.height));
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) std::memcpy(img.rgb.data() + i, kBackground.data(), 3);
  Canvas c{img};
  std::vector<Obstacle> far_first = run.obstacles;  // oblique: the far ones first, the near ones over them
  std::sort(far_first.begin(), far_first.end(), [](const Obstacle& a, const Obstacle& b) { return a.y > b.y; });
  for (const auto& ob : far_first) {
    if (ob.radius > 0) {
      c.disc(v.px(ob.x), v.py(ob.y), ob.radius * v.scale, kObstacle);
    } else if (!v.oblique) {
      c.box(v.px(ob.x), v.py(ob.y), ob.sx / 2 * v.scale, ob.sy / 2 * v.scale, ob.yaw, kObstacle);
    } else {  // a rock: its near side, then its top face (yaw only: the video does not tilt them)
      const double cs = std::cos(ob.yaw), sn = std::sin(ob.yaw);
      auto corner = [&](double a, double b, double z) {
        const double x = ob.x + a * cs - b * sn, y = ob.y + a * sn + b * cs;
        return std::array<double, 2>{v.px(x), v.py(y, z)};
      };
      const double a = ob.sx / 2, b = ob.sy / 2, top = ob.z + ob.sz / 2, bottom = std::max(0.0, ob.z - ob.sz / 2);
      const std::array<std::array<double, 2>, 4> ab = {{{-a, -b}, {a, -b}, {a, b}, {-a, b}}};
      for (std::size_t i = 0; i < 4; ++i) {  // the side faces, darker
        const auto& p = ab[i];
        const auto& q = ab[(i + 1) % 4];
        c.polygon(
            {corner(p[0], p[1], bottom), corner(q[0], q[1], bottom), corner(q[0], q[1], top), corner(p[0], p[1], top)},
            {90, 90, 98});
      }
      c.polygon({corner(-a, -b, top), corner(a, -b, top), corner(a, b, top), corner(-a, b, top)}, kObstacle);
    }
  }
  return img;
}

void draw_frame(const RunData& run, const View& v, const Image& still, double t, Image& out) {
  out = still;
  Canvas c{out};
  auto body =
      std::upper_bound(run.body.begin(), run.body.end(), t, [](double x, const BodyFrame& f) { return x < f.t; });
  const BodyFrame& f = body == run.body.begin() ? run.body.front() : *(body - 1);
  auto win =
      std::upper_bound(run.windows.begin(), run.windows.end(), t, [](double x, const auto& w) { return x < w.first; });
  const std::vector<Window>* windows = win == run.windows.begin() ? nullptr : &(win - 1)->second;
  const std::size_t n = f.links.size();
  const double width = std::max(4.0, 0.051 * v.scale);  // the modules' diameter
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double s = (static_cast<double>(i) + 0.5) / static_cast<double>(n - 1);  // body lengths from the head
    int mode = 0;
    if (windows)
      for (const auto& w : *windows)
        if (s >= w.s_left && s < w.s_right) mode = w.mode;
    c.line(v.px(f.links[i][0]), v.py(f.links[i][1], f.links[i][2]), v.px(f.links[i + 1][0]),
           v.py(f.links[i + 1][1], f.links[i + 1][2]), width, mode_colour(mode));
  }
  if (n > 0) c.disc(v.px(f.links[0][0]), v.py(f.links[0][1], f.links[0][2]), width * 0.75, {20, 20, 20});  // the head
  const double d = std::hypot(f.cx - run.body.front().cx, f.cy - run.body.front().cy);
  char label[64];
  std::snprintf(label, sizeof label, "t %.1f s  d %.3f m", t, d);
  c.text(12, 12, label, 3, {20, 20, 20});
}

double end_time(const RunData& run) { return run.body.back().t; }

}  // namespace

Image render_run_frame(const std::string& run_dir, double t, const VideoOptions& options) {
  const RunData run = load_run(run_dir);
  const View v = fit(run, options.width, options.height);
  Image frame;
  draw_frame(run, v, background(run, v, options), t, frame);
  return frame;
}

int render_run_video(const std::string& run_dir, const VideoOptions& options) {
  const RunData run = load_run(run_dir);
  const View v = fit(run, options.width, options.height);
  const Image still = background(run, v, options);
  const std::string out = run_dir + "/run.mp4", log = run_dir + "/logs/ffmpeg.log";
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  std::vector<std::string> argv = {
      options.ffmpeg, "-y",      "-loglevel", "error",      "-f",      "rawvideo",
      "-pix_fmt",     "rgb24",   "-s",        size,         "-r",      std::to_string(options.fps),
      "-i",           "-",       "-c:v",      "libx264",    "-preset", "veryfast",
      "-pix_fmt",     "yuv420p", "-movflags", "+faststart", out};
  int fds[2];  // close-on-exec: ffmpeg keeps only its stdin, so it sees the end of the frames
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("video: pipe() failed");
  const pid_t pid = runtime::spawn_process(argv, log, fds[0]);
  ::close(fds[0]);
  if (pid < 0) {
    ::close(fds[1]);
    throw std::runtime_error("video: cannot start " + options.ffmpeg);
  }
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);  // a dead ffmpeg is an error below, not a signal
  Image frame;
  int frames = 0;
  bool written = true;
  const int count = static_cast<int>(std::floor(end_time(run) * options.fps + 1e-9)) + 1;
  for (int k = 0; k < count && written; ++k, ++frames) {
    draw_frame(run, v, still, static_cast<double>(k) / options.fps, frame);
    const std::uint8_t* p = frame.rgb.data();
    std::size_t left = frame.rgb.size();
    while (left > 0) {
      const ssize_t n = ::write(fds[1], p, left);
      if (n <= 0) {
        written = false;
        break;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  ::close(fds[1]);
  const int status = runtime::wait_process(pid);
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (!written || status != 0) throw std::runtime_error("video: " + options.ffmpeg + " failed (see " + log + ")");
  return frames;
}

}  // namespace snake_dc::video
