// run.mp4 from a run folder: the frames ffmpeg encodes, their number and size (ffprobe), and the
// body where it is, in its window's mode colour, on the empty field's colour elsewhere.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/video/run_video.hpp"

namespace fs = std::filesystem;
using namespace snake_dc::video;
using snake_dc::test::fresh;
using snake_dc::test::fresh_dir;
using snake_dc::test::run_command;

namespace {

// A 3-link body moving along x at 0.2 m/s for 2 s; one lateral window over the whole body, NC
// until 1 s and PDC after; one peg at (0.5, 0.5).
fs::path make_run() {
  const fs::path dir = fresh_dir("video_run");
  fs::create_directories(dir / "logs");
  std::ofstream gt(dir / "ground_truth.csv");
  gt << "t,cx,cy,cz,vx,vy,contacts,x0,y0,x1,y1,x2,y2\n";
  for (int k = 0; k <= 100; ++k) {
    const double t = k * 0.02, x = 0.2 * t;
    gt << t << "," << x - 0.1 << ",0,0.025,0.2,0,0," << x << ",0," << x - 0.1 << ",0," << x - 0.2 << ",0\n";
  }
  std::ofstream cs(dir / "controller_state.csv");
  cs << "t,strategy,holding,plane,window,s_left,s_right,nominal,amplitude,rate,force,absition,mode\n";
  for (int k = 0; k <= 400; ++k) {
    const double t = k * 0.005;
    cs << t << ",ds,0,lateral,0,0,1,0.6,0.6,0,0,0," << (t >= 1.0 ? "PDC" : "NC") << "\n";
  }
  std::ofstream ob(dir / "obstacles.csv");
  ob << "x,y,radius,sx,sy,yaw\n0.5,0.5,0.05,0,0,0\n";
  return dir;
}

int channel_distance(const std::array<std::uint8_t, 3>& a, const std::array<std::uint8_t, 3>& b) {
  int d = 0;
  for (std::size_t i = 0; i < 3; ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
  return d;
}

}  // namespace

TEST(RunVideo, HasOneFramePerTwentyFifthOfSimTimeAtTheSizeAsked) {
  const fs::path dir = make_run();
  const int frames = render_run_video(dir.string());
  EXPECT_EQ(frames, 51);  // 0 .. 2 s at 25 fps
  ASSERT_TRUE(fs::exists(dir / "run.mp4"));
  std::string out;
  ASSERT_EQ(run_command({"/usr/bin/ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                         "stream=width,height,nb_read_frames,codec_name,pix_fmt", "-of", "default=nw=1",
                         (dir / "run.mp4").string()},
                        out),
            0)
      << out;
  EXPECT_NE(out.find("width=640\n"), std::string::npos) << out;
  EXPECT_NE(out.find("height=480\n"), std::string::npos) << out;
  EXPECT_NE(out.find("nb_read_frames=51\n"), std::string::npos) << out;
  EXPECT_NE(out.find("codec_name=h264\n"), std::string::npos) << out;
  EXPECT_NE(out.find("pix_fmt=yuv420p\n"), std::string::npos) << out;
  ASSERT_EQ(run_command({"/usr/bin/ffprobe", "-v", "error", "-show_entries", "format=duration", "-of", "csv=p=0",
                         (dir / "run.mp4").string()},
                        out),
            0);
  EXPECT_NEAR(std::stod(out), 51.0 / 25.0, 0.05);
}

TEST(RunVideo, TheBodyIsDrawnWhereItIsInItsWindowsModeColour) {
  const fs::path dir = make_run();
  render_run_video(dir.string());
  // Frame 40 (t = 1.6 s) as encoded, decoded back to RGB by ffmpeg.
  const fs::path raw = dir / "frame40.rgb";
  std::string out;
  ASSERT_EQ(run_command({"/usr/bin/ffmpeg", "-v", "error", "-y", "-i", (dir / "run.mp4").string(), "-vf",
                         "select=eq(n\\,40)", "-frames:v", "1", "-f", "rawvideo", "-pix_fmt", "rgb24", raw.string()},
                        out),
            0)
      << out;
  std::ifstream in(raw, std::ios::binary);
  Image decoded{640, 480, std::vector<std::uint8_t>(640 * 480 * 3)};
  in.read(reinterpret_cast<char*>(decoded.rgb.data()), static_cast<std::streamsize>(decoded.rgb.size()));
  ASSERT_EQ(in.gcount(), 640 * 480 * 3);
  // Where the renderer put the body (its own frame at the same time): the middle of the middle
  // link, x = 0.2 * 1.6 - 0.05 m. Find that pixel: the one of the PDC colour nearest the centre.
  const Image drawn = render_run_frame(dir.string(), 1.6);
  int bx = -1, by = -1;
  for (int y = 0; y < 480 && bx < 0; ++y)
    for (int x = 0; x < 640; ++x)
      if (drawn.at(x, y) == kModePdc) {
        bx = x;
        by = y;
        break;
      }
  ASSERT_GE(bx, 0) << "no PDC-coloured body in the frame";
  EXPECT_LT(channel_distance(decoded.at(bx + 2, by + 2), kModePdc), 40);     // the body, in its mode's colour
  EXPECT_GT(channel_distance(decoded.at(bx + 2, by + 2), kBackground), 80);  // differs from the empty field
  EXPECT_LT(channel_distance(decoded.at(600, 400), kBackground), 12);        // and the field is empty elsewhere
  // Before 1 s the window is NC: the body in the NC colour, none in PDC's.
  const Image early = render_run_frame(dir.string(), 0.5);
  int nc = 0, pdc = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      nc += early.at(x, y) == kModeNc;
      pdc += early.at(x, y) == kModePdc;
    }
  EXPECT_GT(nc, 100);
  EXPECT_EQ(pdc, 0);
  EXPECT_EQ(channel_distance(drawn.at(600, 400), kBackground), 0);
}

TEST(RunVideo, AMissingFileIsNamed) {
  const fs::path dir = make_run();
  fs::remove(dir / "controller_state.csv");
  try {
    render_run_video(dir.string());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "video: cannot read '" + (dir / "controller_state.csv").string() + "'");
  }
}

TEST(RunVideo, ARockPileIsSeenObliquelyWithTheRocksSides) {
  const fs::path dir = make_run();
  std::ofstream ob(dir / "obstacles.csv");
  ob << "x,y,radius,sx,sy,yaw,z,sz\n0.2,0.3,0,0.1,0.1,0.3,0.05,0.1\n";
  ob.close();
  const Image frame = render_run_frame(dir.string(), 1.0);
  int side = 0, top = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      side += frame.at(x, y) == std::array<std::uint8_t, 3>{90, 90, 98};
      top += frame.at(x, y) == kObstacle;
    }
  EXPECT_GT(side, 50);  // a side face shows only in the oblique view
  EXPECT_GT(top, 50);
}
