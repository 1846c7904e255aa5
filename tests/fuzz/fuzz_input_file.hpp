#pragma once
// The fuzz input as a file: every loader under fuzz reads a path, as it does in use. One file
// per fuzzing process (libFuzzer runs one input at a time per process), in /dev/shm when there.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace snake_dc::fuzz {

/// Writes `data` to this process's input file and returns its path (named `name`.yaml).
inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* name) {
  static const std::string dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/snake_dc_fuzz_" + name + "_" + std::to_string(::getpid()) + ".yaml";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace snake_dc::fuzz
