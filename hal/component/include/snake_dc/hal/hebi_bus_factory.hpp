#pragma once
/// The HEBI bus, when this build has it (SNAKE_DC_HEBI: hal/hebi); the HAL asks here so that it
/// builds the same with or without HEBI's C API.

#include <cstdint>
#include <memory>
#include <vector>

#include "snake_dc/hal/hebi_bus_settings.hpp"
#include "snake_dc/hal/module_bus.hpp"

namespace snake_dc::hal {

/// A HebiModuleBus for `ids` (body order); throws std::runtime_error saying how to build it when
/// this build left it out.
std::unique_ptr<ModuleBus> make_hebi_bus(const HebiBusSettings& settings, std::vector<std::uint16_t> ids);

}  // namespace snake_dc::hal
