#include "snake_dc/runtime/shared_memory_leftovers.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <regex>
#include <string>
#include <system_error>
#include <vector>

namespace snake_dc::runtime {

namespace fs = std::filesystem;

SharedMemoryLeftovers remove_shared_memory_leftovers(const fs::path& dir) {
  // Fast DDS's segment name: its shared-memory domain ("fastrtps") and a 64-bit id in hex.
  static const std::regex segment_lock("fastrtps_[0-9a-f]{16}_el");
  std::vector<fs::path> locks;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (std::regex_match(it->path().filename().string(), segment_lock)) locks.push_back(it->path());
  SharedMemoryLeftovers removed;
  for (const fs::path& lock : locks) {
    // Without O_CREAT: a lock file its owner removed meanwhile is not made again.
    const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    // Held while removing, so two cleaners cannot both count a segment.
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      const fs::path segment = lock.string().substr(0, lock.string().size() - 3);
      std::error_code size_error;
      const std::uintmax_t size = fs::file_size(segment, size_error);
      if (fs::remove(segment, ec)) {
        ++removed.segments;
        if (!size_error) removed.bytes += size;
      }
      fs::remove(lock, ec);
    }
    ::close(fd);
  }
  return removed;
}

}  // namespace snake_dc::runtime
