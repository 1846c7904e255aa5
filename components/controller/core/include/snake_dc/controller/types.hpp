#pragma once
/// Small vocabulary types of the directional-compliance controller.

#include <cstdint>
#include <optional>
#include <string_view>

namespace snake_dc::controller {

/// The two bending planes of a snake with alternating joint axes.
enum class Plane : std::uint8_t { kLateral = 0, kDorsal = 1 };
inline constexpr int kPlaneCount = 2;

/// Compliance behaviour of one activation window (values match snake_msgs WindowState MODE_*).
enum class ComplianceMode : std::uint8_t {
  kNominal = 0,   ///< NC: the amplitude rate passes unfiltered
  kPositive = 1,  ///< PDC: the amplitude may only grow
  kNegative = 2,  ///< NDC: the amplitude may only shrink
};

/// How windows choose their mode: fixed, or switched by the absition dynamical system.
enum class Strategy : std::uint8_t {
  kNominal,          ///< "nc": always NC
  kPositive,         ///< "pdc": always PDC
  kNegative,         ///< "ndc": always NDC
  kDynamicalSystem,  ///< "ds": NC/PDC/NDC per window from the absition, with hysteresis
  /// "ds_pdc" (beyond the paper): the same switch with PDC as the resting mode instead of NC:
  /// PDC until the absition passes the upper threshold, NDC until it is back, then PDC again.
  kDynamicalSystemPdc,
};

/// Where the absition (eq. 7) and the DS mode live.
enum class AbsitionFrame : std::uint8_t {
  kWindow,  ///< "window": per travelling window, born at zero with the window, lost at the tail
  kRegion,  ///< "region": per fixed body region (anterior ... posterior), applied to the windows on it
};

/// Which amplitude the absition integrates (region frame).
enum class AbsitionSource : std::uint8_t {
  kDesired,   ///< "desired": the admittance's A_d (paper eq. 7)
  kMeasured,  ///< "measured": the amplitude the joints actually reached (least squares on the region)
};

/// When a window in PDC or NDC returns to NC (readings of the paper's Sec. III-C).
enum class ExitRule : std::uint8_t {
  kZero,         ///< "zero": once the absition is back at zero
  kThreshold,    ///< "threshold": once the absition is back inside the thresholds
  kSubstituted,  ///< "substituted": in DC the threshold replaces A0 in eq. 7; exit at zero
};

/// "nc", "pdc", "ndc", "ds" or "ds_pdc".
std::string_view to_string(Strategy strategy);
/// Every strategy name, for messages: "nc, pdc, ndc, ds or ds_pdc".
std::string_view strategy_names();
/// "window" or "region".
std::string_view to_string(AbsitionFrame frame);
/// "zero", "threshold" or "substituted".
std::string_view to_string(ExitRule rule);
/// "desired" or "measured".
std::string_view to_string(AbsitionSource source);
/// Parses "desired" | "measured"; nullopt for anything else.
std::optional<AbsitionSource> absition_source_from_string(std::string_view text);
/// Parses "window" | "region"; nullopt for anything else.
std::optional<AbsitionFrame> absition_frame_from_string(std::string_view text);
/// Parses "zero" | "threshold" | "substituted"; nullopt for anything else.
std::optional<ExitRule> exit_rule_from_string(std::string_view text);
/// "NC", "PDC" or "NDC".
std::string_view to_string(ComplianceMode mode);
/// "lateral" or "dorsal".
std::string_view to_string(Plane plane);
/// Parses "nc" | "pdc" | "ndc" | "ds" | "ds_pdc"; nullopt for anything else.
std::optional<Strategy> strategy_from_string(std::string_view text);

}  // namespace snake_dc::controller
