#include "snake_dc/launch/participant_ids.hpp"

#include <stdexcept>
#include <string>

namespace snake_dc::launch {

ParticipantIds::ParticipantIds(int per_process, int lowest, int highest)
    : per_process_(per_process), next_fresh_(lowest), highest_(highest) {
  if (per_process < 1 || lowest < 0 || highest - lowest + 1 < per_process)
    throw std::invalid_argument("participant ids: expected slots of at least 1 id within 0 <= lowest <= highest, got " +
                                std::to_string(per_process) + " per process in " + std::to_string(lowest) + ".." +
                                std::to_string(highest));
}

int ParticipantIds::take() {
  int first = -1;
  if (next_fresh_ + per_process_ - 1 <= highest_) {
    first = next_fresh_;
    next_fresh_ += per_process_;
  } else if (!reusable_.empty()) {
    first = reusable_.front();
    reusable_.pop_front();
  } else {
    return -1;
  }
  in_use_.insert(first);
  return first;
}

void ParticipantIds::release(int first, bool clean) {
  if (in_use_.erase(first) == 1 && clean) reusable_.push_back(first);  // not ours (-1): ignored
}

}  // namespace snake_dc::launch
