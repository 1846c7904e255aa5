#pragma once
/// Small vocabulary types of the directional-compliance controller.

#include <cstdint>
#include <optional>
#include <string_view>

namespace snake_dc::control {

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
  kNominal,           ///< "nc": always NC
  kPositive,          ///< "pdc": always PDC
  kNegative,          ///< "ndc": always NDC
  kDynamicalSystem,   ///< "ds": NC/PDC/NDC per window from the absition, with hysteresis
};

/// Where the absition (eq. 7) and the DS mode live.
enum class AbsitionFrame : std::uint8_t {
  kWindow,  ///< "window": per travelling window, born at zero with the window, lost at the tail
  kRegion,  ///< "region": per fixed body region (anterior ... posterior), applied to the windows on it
};

/// When a window in PDC or NDC returns to NC (readings of the paper's Sec. III-C).
enum class ExitRule : std::uint8_t {
  kZero,         ///< "zero": once the absition is back at zero
  kThreshold,    ///< "threshold": once the absition is back inside the thresholds
  kSubstituted,  ///< "substituted": in DC the threshold replaces A0 in eq. 7; exit at zero
};

/// "nc", "pdc", "ndc" or "ds".
std::string_view to_string(Strategy strategy);
/// "window" or "region".
std::string_view to_string(AbsitionFrame frame);
/// "zero", "threshold" or "substituted".
std::string_view to_string(ExitRule rule);
/// Parses "window" | "region"; nullopt for anything else.
std::optional<AbsitionFrame> absition_frame_from_string(std::string_view text);
/// Parses "zero" | "threshold" | "substituted"; nullopt for anything else.
std::optional<ExitRule> exit_rule_from_string(std::string_view text);
/// "NC", "PDC" or "NDC".
std::string_view to_string(ComplianceMode mode);
/// "lateral" or "dorsal".
std::string_view to_string(Plane plane);
/// Parses "nc" | "pdc" | "ndc" | "ds"; nullopt for anything else.
std::optional<Strategy> strategy_from_string(std::string_view text);

}  // namespace snake_dc::control
