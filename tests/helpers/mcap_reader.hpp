#pragma once
// An MCAP file as the independent reader sees it: tests/bag/read_mcap.mjs (npm's @mcap/core and
// Foxglove's ROS 2 decoder; ./run setup installs them in tests/bag/node_modules).
#include <nlohmann/json.hpp>

#include <chrono>
#include <stdexcept>
#include <string>

#include "test_support.hpp"

namespace snake_dc::test {

/// The reader's JSON of `path` (header, statistics, per topic its schema, count, first and last
/// message) with every message of `dump_topic` in "dump". Throws, with the reader's output, when
/// it fails.
inline nlohmann::json read_mcap(const std::string& path, const std::string& dump_topic) {
  std::string text;
  if (run_command({"/usr/bin/env", "node", source("tests/bag/read_mcap.mjs"), path, "--dump", dump_topic}, text,
                  std::chrono::milliseconds(60000)) != 0)
    throw std::runtime_error("read_mcap.mjs " + path +
                             " failed (./run setup installs its npm packages in "
                             "tests/bag/node_modules): " +
                             text);
  return nlohmann::json::parse(text);
}

}  // namespace snake_dc::test
