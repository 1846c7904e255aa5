#include "snake_dc/controller/types.hpp"

namespace snake_dc::controller {

std::string_view to_string(Strategy strategy) {
  switch (strategy) {
    case Strategy::kNominal:
      return "nc";
    case Strategy::kPositive:
      return "pdc";
    case Strategy::kNegative:
      return "ndc";
    case Strategy::kDynamicalSystem:
      return "ds";
    case Strategy::kDynamicalSystemPdc:
      return "ds_pdc";
  }
  return "?";
}

std::string_view strategy_names() { return "nc, pdc, ndc, ds or ds_pdc"; }

std::string_view to_string(ComplianceMode mode) {
  switch (mode) {
    case ComplianceMode::kNominal:
      return "NC";
    case ComplianceMode::kPositive:
      return "PDC";
    case ComplianceMode::kNegative:
      return "NDC";
  }
  return "?";
}

std::string_view to_string(Plane plane) { return plane == Plane::kLateral ? "lateral" : "dorsal"; }

std::optional<Strategy> strategy_from_string(std::string_view text) {
  if (text == "nc") return Strategy::kNominal;
  if (text == "pdc") return Strategy::kPositive;
  if (text == "ndc") return Strategy::kNegative;
  if (text == "ds") return Strategy::kDynamicalSystem;
  if (text == "ds_pdc") return Strategy::kDynamicalSystemPdc;
  return std::nullopt;
}

std::string_view to_string(AbsitionFrame frame) { return frame == AbsitionFrame::kRegion ? "region" : "window"; }

std::string_view to_string(ExitRule rule) {
  switch (rule) {
    case ExitRule::kZero:
      return "zero";
    case ExitRule::kThreshold:
      return "threshold";
    case ExitRule::kSubstituted:
      return "substituted";
  }
  return "?";
}

std::string_view to_string(AbsitionSource source) {
  return source == AbsitionSource::kMeasured ? "measured" : "desired";
}

std::optional<AbsitionSource> absition_source_from_string(std::string_view text) {
  if (text == "desired") return AbsitionSource::kDesired;
  if (text == "measured") return AbsitionSource::kMeasured;
  return std::nullopt;
}

std::optional<AbsitionFrame> absition_frame_from_string(std::string_view text) {
  if (text == "window") return AbsitionFrame::kWindow;
  if (text == "region") return AbsitionFrame::kRegion;
  return std::nullopt;
}

std::optional<ExitRule> exit_rule_from_string(std::string_view text) {
  if (text == "zero") return ExitRule::kZero;
  if (text == "threshold") return ExitRule::kThreshold;
  if (text == "substituted") return ExitRule::kSubstituted;
  return std::nullopt;
}

}  // namespace snake_dc::controller
