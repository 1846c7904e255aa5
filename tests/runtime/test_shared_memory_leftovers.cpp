// Fast DDS's shared-memory segments of dead processes: which files go (a segment whose lock no
// one holds, with its lock) and which stay (a held lock's, ports, other names), in a folder of
// the test's own. The real thing, a killed process's segments in /dev/shm, is
// NodeSupervisor.ACrashedProcesssSharedMemoryIsRemoved.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "../helpers/test_support.hpp"
#include "snake_dc/runtime/shared_memory_leftovers.hpp"

using snake_dc::runtime::remove_shared_memory_leftovers;
namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& path, std::size_t bytes) { std::ofstream(path) << std::string(bytes, 'x'); }

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

}  // namespace

TEST(SharedMemoryLeftovers, ASegmentWhoseLockNoOneHoldsGoesWithItsLockAndNothingElse) {
  const fs::path dir = snake_dc::test::fresh_dir("shm_leftovers");
  write_file(dir / "fastrtps_0123456789abcdef", 1000);  // its owner died: lock free
  write_file(dir / "fastrtps_0123456789abcdef_el", 0);
  write_file(dir / "fastrtps_00000000000000ff", 24);  // a second dead one
  write_file(dir / "fastrtps_00000000000000ff_el", 0);
  write_file(dir / "fastrtps_fedcba9876543210", 500);  // its owner lives: lock held (below)
  write_file(dir / "fastrtps_fedcba9876543210_el", 0);
  write_file(dir / "fastrtps_1111111111111111_el", 0);  // a free lock whose segment is gone
  write_file(dir / "fastrtps_port7411", 52);            // a port: left to Fast DDS
  write_file(dir / "fastrtps_port7411_el", 0);
  write_file(dir / "fastrtps_0123456789ABCDEF_el", 0);  // not Fast DDS's name (upper case)
  write_file(dir / "other_0123456789abcdef_el", 0);
  write_file(dir / "fastrtps_0123456789abcdef_el.bak", 0);
  // flock() locks belong to an open file: this one conflicts with the function's own open.
  const int held = ::open((dir / "fastrtps_fedcba9876543210_el").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);

  const auto removed = remove_shared_memory_leftovers(dir);
  EXPECT_EQ(removed.segments, 2u);
  EXPECT_EQ(removed.bytes, 1024u);
  EXPECT_EQ(names_in(dir),
            (std::set<std::string>{"fastrtps_fedcba9876543210", "fastrtps_fedcba9876543210_el", "fastrtps_port7411",
                                   "fastrtps_port7411_el", "fastrtps_0123456789ABCDEF_el", "other_0123456789abcdef_el",
                                   "fastrtps_0123456789abcdef_el.bak"}));

  // Once its owner is gone, the held one goes too; then nothing is left to remove.
  ::close(held);
  EXPECT_EQ(remove_shared_memory_leftovers(dir).bytes, 500u);
  EXPECT_EQ(remove_shared_memory_leftovers(dir).segments, 0u);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_fedcba9876543210_el"));
  fs::remove_all(dir);
}

TEST(SharedMemoryLeftovers, AFolderThatIsNotThereRemovesNothing) {
  const auto removed = remove_shared_memory_leftovers(fs::temp_directory_path() / snake_dc::test::fresh("no_such_dir"));
  EXPECT_EQ(removed.segments, 0u);
  EXPECT_EQ(removed.bytes, 0u);
}
