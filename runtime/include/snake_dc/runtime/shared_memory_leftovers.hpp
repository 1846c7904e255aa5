#pragma once
/// Fast DDS's shared-memory segments that dead processes left. A participant's segment
/// (/dev/shm/fastrtps_<16 hex digits>, 0.5 MB by default) is removed when the participant is
/// destroyed, not when its process is killed: each crash leaves one per participant for good
/// (713 MB here after a day of crash tests). Whether the owner lives is Fast DDS's own test (its
/// `fastdds shm clean`): the owner holds the segment's lock file, <segment>_el, with flock() from
/// before the segment is made until after it is removed.

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace snake_dc::runtime {

/// What remove_shared_memory_leftovers removed.
struct SharedMemoryLeftovers {
  std::size_t segments = 0;  ///< segment files removed (each with its lock file)
  std::uintmax_t bytes = 0;  ///< their size, bytes
};

/// Removes from `dir` every Fast DDS segment whose lock file no process holds, with that lock
/// file. Safe beside live participants: a live segment's lock is held, and a participant being
/// made that finds its new segment's lock taken (this check holding it for a moment) picks
/// another name. Ports (fastrtps_port<N>) are left: a new participant reopens a port by name,
/// and Fast DDS takes over a dead one's port itself. Files it may not remove are skipped.
SharedMemoryLeftovers remove_shared_memory_leftovers(const std::filesystem::path& dir = "/dev/shm");

}  // namespace snake_dc::runtime
