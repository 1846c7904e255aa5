#include "snake_dc/foxglove_bridge/foxglove_bridge_component.hpp"

#include <filesystem>

#include "foxglove_bridge.hpp"
#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::foxglove {

using namespace snake_dc::runtime;

FoxgloveBridgeComponent::FoxgloveBridgeComponent(Options options)
    : LifecycleNode(std::move(options), declare_foxglove_bridge_parameters()) {
  serve();
}

FoxgloveBridgeComponent::~FoxgloveBridgeComponent() { stop(); }

std::uint16_t FoxgloveBridgeComponent::port() const { return bridge_ ? bridge_->port() : 0; }

std::string page_dir(const std::string& www_dir) {
  if (!www_dir.empty()) return www_dir;
  const std::string installed = find_config_file("www/index.html");
  return installed.empty() ? std::string(SNAKE_DC_FOXGLOVE_WWW_DIR)
                           : std::filesystem::path(installed).parent_path().string();
}

CallbackReturn FoxgloveBridgeComponent::on_configure(const Parameters& p) {
  const FoxgloveBridgeSettings settings = foxglove_bridge_parameter_table().read(p);
  const std::string www = page_dir(settings.www_dir);
  if (!std::filesystem::exists(std::filesystem::path(www) / "index.html")) {
    set_error("www_dir: no index.html in '" + www + "'");
    return CallbackReturn::kFailure;
  }
  bridge_ = std::make_unique<Bridge>(*this, settings, www);
  return CallbackReturn::kSuccess;
}

CallbackReturn FoxgloveBridgeComponent::on_activate() {
  try {
    bridge_->start_server();
  } catch (const std::exception& e) {
    set_error(e.what());
    return CallbackReturn::kFailure;
  }
  return CallbackReturn::kSuccess;
}

CallbackReturn FoxgloveBridgeComponent::on_deactivate() {
  bridge_->stop_server();
  return CallbackReturn::kSuccess;
}

void FoxgloveBridgeComponent::release() { bridge_.reset(); }

void FoxgloveBridgeComponent::report_diagnostics(DiagnosticReport& report) const {
  if (bridge_) bridge_->report(report);
}

}  // namespace snake_dc::foxglove
