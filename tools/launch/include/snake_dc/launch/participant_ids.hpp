#pragma once
/// The Fast DDS participant ids a run hands to the processes it starts, so that no process takes
/// over the shared-memory port of one that crashed. Fast DDS 2.9 gives a new participant the lowest
/// free id; after a crash that is the dead one's, and the new process recreates the dead port's
/// segment while every live peer keeps writing into the old, deleted one (eProsima/Fast-DDS#4728,
/// fixed after 2.9): what they send the new process is lost for seconds, or for good
/// (docs/reliability.md "Sharing the host"). No DDS here: the ids alone.

#include <deque>
#include <set>

namespace snake_dc::launch {

class ParticipantIds {
 public:
  /// Slots of `per_process` ids (a process's participants take its slot's ids up from the first:
  /// runtime::kParticipantIdsPerProcess) from `lowest` up to `highest`. The default leaves 0-7 to
  /// the processes that take the lowest free id (snake_launch itself, snakectl, a test) and ends at
  /// 31, the last id every participant probes on localhost (runtime's initial peer range): a
  /// higher one would not be discovered.
  explicit ParticipantIds(int per_process, int lowest = 8, int highest = 31);

  /// The first id of a slot for a process about to start: a slot never handed out before, lowest
  /// first; then one whose process ended cleanly, the longest ago first; -1 when every slot is in
  /// use or was a crashed process's (Fast DDS then picks the lowest free id, as without this).
  int take();
  /// The process given slot `first` ended: exit code 0 (`clean`) makes the slot reusable; anything
  /// else (a signal, a failure, a kill) retires it for the run. -1 is ignored.
  void release(int first, bool clean);

 private:
  int per_process_, next_fresh_, highest_;
  std::deque<int> reusable_;  // released clean, in release order
  std::set<int> in_use_;      // handed out, not released
};

}  // namespace snake_dc::launch
