#include "snake_dc/controller/activation_windows.hpp"

#include <algorithm>
#include <cmath>

namespace snake_dc::controller {

void ActivationWindows::configure(double eta, double phi, double slope, double margin, bool centralised) {
  centralised_ = centralised;
  eta_ = eta;
  phi_ = phi;
  slope_ = slope;
  margin_ = margin;
  tau_ = 0.0;
  next_id_ = 0;
  count_ = 0;
}

double ActivationWindows::node_position(std::int64_t k) const {
  return (static_cast<double>(k) * M_PI + tau_ - phi_) / eta_;
}

Window ActivationWindows::make_window(std::int64_t k, double nominal_amplitude, ComplianceMode initial) {
  Window w;
  w.mode = initial;
  w.id = next_id_++;
  w.node_index = k;
  w.amplitude = nominal_amplitude;
  return w;
}

void ActivationWindows::update(double temporal_phase, double nominal_amplitude, ComplianceMode initial) {
  tau_ = temporal_phase;
  if (centralised_) {
    if (count_ == 0) windows_[count_++] = make_window(0, nominal_amplitude, initial);
    windows_[0].s_left = 0.0;
    windows_[0].s_right = 1.0;
    return;
  }
  // Alive: s_{k+1} > -margin and s_k < 1 + margin.
  const double lo_bound = (-margin_ * eta_ - tau_ + phi_) / M_PI - 1.0;
  const double hi_bound = ((1.0 + margin_) * eta_ - tau_ + phi_) / M_PI;
  const auto k_lo = static_cast<std::int64_t>(std::floor(lo_bound)) + 1;
  auto k_hi = static_cast<std::int64_t>(std::ceil(hi_bound)) - 1;
  // validate() guarantees the range fits; this guard only protects the fixed storage.
  k_hi = std::min<std::int64_t>(k_hi, k_lo + kMaxWindowsPerPlane - 1);

  const bool overlaps = count_ > 0 && windows_[0].node_index <= k_hi && windows_[count_ - 1].node_index >= k_lo;
  if (!overlaps) {
    count_ = 0;
    for (std::int64_t k = k_lo; k <= k_hi; ++k) windows_[count_++] = make_window(k, nominal_amplitude, initial);
  } else {
    // Discard at the head side.
    std::size_t drop_front = 0;
    while (drop_front < count_ && windows_[drop_front].node_index < k_lo) ++drop_front;
    if (drop_front > 0) {
      std::move(windows_.begin() + static_cast<std::ptrdiff_t>(drop_front),
                windows_.begin() + static_cast<std::ptrdiff_t>(count_), windows_.begin());
      count_ -= drop_front;
    }
    // Discard at the tail side.
    while (count_ > 0 && windows_[count_ - 1].node_index > k_hi) --count_;
    // Births at the head side (wave travelling tailward, omega > 0).
    const std::int64_t first = windows_[0].node_index;
    const auto born_front = static_cast<std::size_t>(std::max<std::int64_t>(0, first - k_lo));
    if (born_front > 0) {
      std::move_backward(windows_.begin(), windows_.begin() + static_cast<std::ptrdiff_t>(count_),
                         windows_.begin() + static_cast<std::ptrdiff_t>(count_ + born_front));
      // Born head-most last so ids increase in birth order from the tail side of the new ones.
      for (std::size_t i = born_front; i-- > 0;)
        windows_[i] = make_window(k_lo + static_cast<std::int64_t>(i), nominal_amplitude, initial);
      count_ += born_front;
    }
    // Births at the tail side (wave travelling headward, omega < 0).
    while (windows_[count_ - 1].node_index < k_hi) {
      windows_[count_] = make_window(windows_[count_ - 1].node_index + 1, nominal_amplitude, initial);
      ++count_;
    }
  }
  for (std::size_t j = 0; j < count_; ++j) {
    windows_[j].s_left = node_position(windows_[j].node_index);
    windows_[j].s_right = node_position(windows_[j].node_index + 1);
  }
}

void ActivationWindows::weights(double s, double* out) const {
  if (count_ == 0) return;
  // sigma_b: weight of "tail side of interior node b" at s; the head-most window takes 1 - sigma_1.
  double head_side = 1.0;
  for (std::size_t j = 0; j + 1 < count_; ++j) {
    const double node = windows_[j].s_right;
    const double tail_side = 1.0 / (1.0 + std::exp(-slope_ * (s - node)));
    out[j] = head_side - tail_side;
    head_side = tail_side;
  }
  out[count_ - 1] = head_side;
}

namespace {
constexpr double kMaxExponent = 300.0;  // exp(+-300) and their product stay finite in double
double clamped_exp(double x) { return std::exp(std::clamp(x, -kMaxExponent, kMaxExponent)); }
}  // namespace

double ActivationWindows::sigmoid_factor(double s) const { return clamped_exp(-slope_ * s); }

void ActivationWindows::weights_batch(const double* sigmoid_factors, std::size_t n, double* out,
                                      std::size_t stride) const {
  if (count_ == 0) return;
  std::array<double, kMaxWindowsPerPlane> node_factor{};
  for (std::size_t j = 0; j + 1 < count_; ++j) node_factor[j] = clamped_exp(slope_ * windows_[j].s_right);
  for (std::size_t i = 0; i < n; ++i) {
    double* row = out + i * stride;
    double head_side = 1.0;
    for (std::size_t j = 0; j + 1 < count_; ++j) {
      const double tail_side = 1.0 / (1.0 + sigmoid_factors[i] * node_factor[j]);
      row[j] = head_side - tail_side;
      head_side = tail_side;
    }
    row[count_ - 1] = head_side;
  }
}

}  // namespace snake_dc::controller
