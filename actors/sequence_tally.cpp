#include "actors/sequence_tally.hpp"

namespace cog::actors {

void SequenceTally::see(std::uint64_t n) {
  if (received_++ == 0) {
    highest_ = n;
    return;
  }
  if (n > highest_) {
    lost_ += n - highest_ - 1;
    // Only the newest kMaxGaps skipped numbers are remembered (a huge jump costs no more).
    const std::uint64_t from = n - highest_ - 1 > kMaxGaps ? n - kMaxGaps : highest_ + 1;
    for (std::uint64_t k = from; k < n; ++k) missing_.insert(k);
    while (missing_.size() > kMaxGaps) missing_.erase(missing_.begin());
    highest_ = n;
  } else if (missing_.erase(n)) {
    --lost_;
    ++reordered_;
  } else {
    ++duplicated_;
  }
}

SequenceTally SequenceTally::resume(const Counts& c) {
  SequenceTally t;
  t.received_ = c[0];
  t.lost_ = c[1];
  t.duplicated_ = c[2];
  t.reordered_ = c[3];
  t.highest_ = c[4];
  return t;
}

std::string SequenceTally::summary() const {
  return "received=" + std::to_string(received_) + " lost=" + std::to_string(lost_) +
         " duplicated=" + std::to_string(duplicated_) + " reordered=" + std::to_string(reordered_) +
         " highest=" + std::to_string(highest_);
}

}  // namespace cog::actors
