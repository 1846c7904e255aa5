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

/// "nc", "pdc", "ndc" or "ds".
std::string_view to_string(Strategy strategy);
/// "NC", "PDC" or "NDC".
std::string_view to_string(ComplianceMode mode);
/// "lateral" or "dorsal".
std::string_view to_string(Plane plane);
/// Parses "nc" | "pdc" | "ndc" | "ds"; nullopt for anything else.
std::optional<Strategy> strategy_from_string(std::string_view text);

}  // namespace snake_dc::control
