#pragma once
/// Travelling activation windows of one plane: half-wave windows bounded by the wave's nodes,
/// born at one end of the body with the nominal amplitude, discarded at the other with their state.

#include <array>
#include <cstddef>
#include <cstdint>

#include "snake_dc/controller/controller_params.hpp"
#include "snake_dc/controller/types.hpp"

namespace snake_dc::controller {

/// One window and the compliance state it carries along the body.
struct Window {
  std::uint32_t id = 0;         ///< unique per plane, increasing with birth order
  std::int64_t node_index = 0;  ///< k: the head-side boundary is wave node k
  double s_left = 0.0;          ///< head-side boundary, body lengths
  double s_right = 0.0;         ///< tail-side boundary, body lengths
  double amplitude = 0.0;       ///< desired amplitude A_d, rad
  double rate = 0.0;            ///< dA_d/dt after the directional filter, rad/s
  double force = 0.0;           ///< generalised force F = J^T tau_ext, N·m
  double absition = 0.0;        ///< A_int, rad·s
  double coverage = 0.0;        ///< mean weight over the plane's joints, 0..1
  /// Fraction of a full window that lies on the body (coverage / window length, clamped to 1):
  /// weights the absition so windows entering or leaving, which carry no joints, do not drift.
  double presence = 0.0;
  ComplianceMode mode = ComplianceMode::kNominal;
};

/// The windows alive in one plane, ordered head to tail (increasing node index).
///
/// Node k sits where eta s - tau + phi = k pi, i.e. s_k = (k pi + tau - phi) / eta, so windows
/// travel at omega/eta body lengths per second. A window is alive while it overlaps
/// [-margin, 1 + margin]. Weights are differences of sigmoids at the interior nodes, with the
/// outermost windows extended to infinity, so they sum to one at every s exactly.
class ActivationWindows {
 public:
  /// Sets the wave geometry and clears all windows (eta > 0, slope > 0, margin >= 0).
  /// `centralised`: a single window over [0, 1] that never travels, weight 1 everywhere.
  void configure(double eta, double phi, double slope, double margin, bool centralised = false);

  /// Moves the windows to temporal phase tau (rad): windows that left are discarded, windows that
  /// entered are born with `nominal_amplitude`, zero rate, force and absition, and mode
  /// `initial` (the strategy's: a PDC-only window is PDC from birth). No allocation.
  void update(double temporal_phase, double nominal_amplitude, ComplianceMode initial = ComplianceMode::kNominal);

  /// Removes every window (the next update() creates a fresh set).
  void clear() { count_ = 0; }

  /// Position of wave node k at the last update, body lengths.
  double node_position(std::int64_t k) const;

  /// Weights w_j(s) of all alive windows at s; out must hold size() values.
  void weights(double s, double* out) const;

  /// The same for n fixed body positions at once, given exp(-m s_i) for each (see
  /// sigmoid_factor): the sigmoid exp(-m (s - s_k)) factors into exp(-m s) exp(m s_k), so a step
  /// costs one exp per node instead of one per node and joint. Row i of `out` (stride values
  /// apart) receives the weights at position i.
  void weights_batch(const double* sigmoid_factors, std::size_t n, double* out, std::size_t stride) const;
  /// exp(-m s) for weights_batch, with the exponent clamped so products stay finite.
  double sigmoid_factor(double s) const;

  std::size_t size() const { return count_; }
  Window& operator[](std::size_t i) { return windows_[i]; }
  const Window& operator[](std::size_t i) const { return windows_[i]; }
  const Window* begin() const { return windows_.data(); }
  const Window* end() const { return windows_.data() + count_; }
  /// Total number of windows born since configure().
  std::uint32_t births() const { return next_id_; }

 private:
  Window make_window(std::int64_t k, double nominal_amplitude, ComplianceMode initial);

  double eta_ = 2.0 * M_PI;
  double phi_ = 0.0;
  double slope_ = 30.0;
  double margin_ = 0.2;
  double tau_ = 0.0;
  bool centralised_ = false;
  std::uint32_t next_id_ = 0;
  std::size_t count_ = 0;
  std::array<Window, kMaxWindowsPerPlane> windows_{};
};

}  // namespace snake_dc::controller
