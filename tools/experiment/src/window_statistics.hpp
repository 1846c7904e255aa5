#pragma once
// What a trial records of the controller's windows (closed_loop_trial.cpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"

namespace snake_dc::experiment {

/// Window mode changes, time per mode, peak absitions and mean amplitudes; windows followed by id.
/// In the region frame the switches are counted on the regions (a window crossing into a region
/// of another mode is no switch).
class WindowStatistics {
 public:
  void update(const controller::DirectionalComplianceController& core, controller::Plane p, double dt,
              TrialResult& out) {
    const controller::ActivationWindows& windows = core.windows(p);
    const auto plane = static_cast<std::size_t>(p);
    const bool by_region = core.params().absition_frame == controller::AbsitionFrame::kRegion;
    if (by_region) {
      region_peak_[plane].resize(static_cast<std::size_t>(core.region_count()), 0.0);
      for (int r = 0; r < core.region_count(); ++r) {
        const controller::BodyRegion& region = core.region(p, r);
        auto& last = region_mode_[plane][static_cast<std::size_t>(r)];
        if (last && region.mode != *last) ++out.mode_switches;
        last = region.mode;
        region_peak_[plane][static_cast<std::size_t>(r)] =
            std::max(region_peak_[plane][static_cast<std::size_t>(r)], std::abs(region.absition));
      }
    }
    for (std::size_t j = 0; j < windows.size(); ++j) {
      const controller::Window& w = windows[j];
      auto& slot = last_[plane][w.id % kSlots];
      if (!by_region && slot.first == w.id && slot.second != w.mode) ++out.mode_switches;
      slot = {w.id, w.mode};
      out.mode_time[static_cast<int>(w.mode)] += dt * w.presence;
      out.absition_peak[plane] = std::max(out.absition_peak[plane], std::abs(w.absition));
      if (p == controller::Plane::kLateral && w.presence > 0)
        out.body.amplitude_peak = std::max(out.body.amplitude_peak, w.amplitude);
      amplitude_sum_[plane] += dt * w.presence * w.amplitude;
      weight_[plane] += dt * w.presence;
    }
  }
  /// Writes the mean amplitudes into `out`.
  void finish(TrialResult& out) const {
    for (std::size_t p = 0; p < 2; ++p) out.mean_amplitude[p] = weight_[p] > 0 ? amplitude_sum_[p] / weight_[p] : 0.0;
  }
  /// Peak |absition| per region (region frame), per plane.
  const std::vector<double>& region_peak(std::size_t plane) const { return region_peak_[plane]; }

 private:
  std::array<std::array<std::optional<controller::ComplianceMode>, controller::kMaxBodyRegions>, 2> region_mode_{};
  std::array<std::vector<double>, 2> region_peak_{};
  static constexpr std::size_t kSlots = 64;  // more than ever alive at once
  // Slots start with an id no window has (id 0 is the first window born).
  static constexpr std::pair<std::uint32_t, controller::ComplianceMode> kEmpty{UINT32_MAX,
                                                                               controller::ComplianceMode::kNominal};
  std::array<std::array<std::pair<std::uint32_t, controller::ComplianceMode>, kSlots>, 2> last_ = [] {
    std::array<std::array<std::pair<std::uint32_t, controller::ComplianceMode>, kSlots>, 2> slots{};
    for (auto& plane : slots) plane.fill(kEmpty);
    return slots;
  }();
  std::array<double, 2> amplitude_sum_{}, weight_{};
};

}  // namespace snake_dc::experiment
