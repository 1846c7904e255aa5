#pragma once
/// A run's video (run.mp4): the body from ground truth seen from above (planar runs) or obliquely
/// (the rock pile: the ground from 55 degrees, rocks as boxes), each link coloured by the
/// mode of the lateral activation window over it (NC grey-blue, PDC green, NDC red), the pegs or
/// rocks, and sim time and displacement written on each frame. Rendered in software from the run
/// folder's CSV files (ground_truth, controller_state, obstacles) and encoded by ffmpeg (H.264,
/// yuv420p), one frame per 1/fps s of sim time. No DDS.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace snake_dc::video {

struct VideoOptions {
  int width = 640, height = 480;  ///< pixels (even: yuv420p)
  int fps = 25;                   ///< frames per second of sim time
  std::string ffmpeg = "/usr/bin/ffmpeg";
};

/// An RGB image.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major, 3 bytes a pixel
  /// Offset of pixel (x, y) in rgb.
  std::size_t index(int x, int y) const {
    return 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
  }
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t i = index(x, y);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// Colours, for the tests and the legend.
inline constexpr std::array<std::uint8_t, 3> kBackground{245, 243, 236}, kObstacle{120, 120, 128}, kModeNc{60, 90, 170},
    kModePdc{40, 160, 60}, kModeNdc{210, 50, 40};

/// Renders `run_dir`/run.mp4 from its CSV files. Returns the number of frames; throws
/// std::runtime_error naming the file that is missing or malformed, or ffmpeg's failure.
int render_run_video(const std::string& run_dir, const VideoOptions& options = {});

/// One frame of `run_dir` at sim time `t` (what render_run_video encodes), for tests and stills.
Image render_run_frame(const std::string& run_dir, double t, const VideoOptions& options = {});

}  // namespace snake_dc::video
