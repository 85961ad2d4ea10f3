#include "tests/chaos_ledger.hpp"

#include <algorithm>
#include <limits>

namespace cog::testing {
namespace {

// Whether `f` is on one of the link's ends.
bool on_link(const Fault& f, const LinkSpec& l) {
  if (f.kind == Fault::Kind::node) return f.target == l.src_node || f.target == l.dst_node;
  return f.target == l.src || f.target == l.dst;
}

// Whether the sender's node was back from a checkpoint shortly before `t` (wall s).
bool sender_restored_near(const LinkSpec& l, const std::vector<Fault>& faults, double t) {
  for (const auto& f : faults)
    if (f.kind == Fault::Kind::node && f.target == l.src_node && f.from_s <= t && t <= f.to_s + kReplaySlackS) return true;
  return false;
}

// The fault on the link's ends in force between two arrivals: a node's before a shell's
// before a body's; "live" if none.
std::string cause_of(const LinkSpec& l, const std::vector<Fault>& faults, double after_s, double before_s) {
  int best = -1;
  std::string cause = "live";
  for (const auto& f : faults) {
    if (!on_link(f, l) || f.to_s + kCauseSlackS < after_s || f.from_s - kCauseSlackS > before_s) continue;
    const int rank = static_cast<int>(f.kind);  // body 0 < shell 1 < node 2
    if (rank > best) {
      best = rank;
      cause = kind_name(f.kind) + " " + f.target;
    }
  }
  return cause;
}

}  // namespace

std::string kind_name(Fault::Kind k) {
  switch (k) {
    case Fault::Kind::body: return "body";
    case Fault::Kind::shell: return "shell";
    case Fault::Kind::node: return "node";
  }
  return "?";
}

std::uint64_t LinkLedger::lost_between_live() const {
  std::uint64_t n = 0;
  for (const auto& w : windows)
    if (w.cause == "live" || w.cause.rfind("body ", 0) == 0) n += w.count;
  return n;
}

LinkLedger account(const LinkSpec& link, const std::vector<Arrival>& arrivals, std::uint64_t next,
                   const std::vector<Fault>& faults) {
  LinkLedger led;
  if (arrivals.empty()) {
    led.sent = led.lost = next;
    if (next > 0) led.windows.push_back({0, next, next / link.rate_hz, 0, 0, cause_of(link, faults, 0, 1e300)});
    return led;
  }
  const std::uint64_t first = arrivals.front().n;
  std::uint64_t top = 0;
  for (const auto& a : arrivals) top = std::max(top, a.n);
  next = std::max(next, top + 1);
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::vector<double> first_at(next, kNever);  // when each number first arrived
  std::uint64_t highest = first;
  bool replay = false;
  std::uint64_t replay_top = 0;
  for (std::size_t i = 0; i < arrivals.size(); ++i) {
    const auto& a = arrivals[i];
    if (i > 0 && a.n < arrivals[i - 1].n) {  // a jump back: a replay from a checkpoint, or reordering
      replay = sender_restored_near(link, faults, a.at_s);
      replay_top = highest;
    } else if (replay && a.n > replay_top) {
      replay = false;
    }
    if (first_at[a.n] != kNever) {
      ++(replay ? led.replayed : led.duplicated);
      continue;
    }
    first_at[a.n] = a.at_s;
    ++led.delivered;
    if (a.n < highest && !replay) ++led.reordered;
    highest = std::max(highest, a.n);
  }
  led.sent = next - first;
  const double end_s = arrivals.back().at_s;
  for (std::uint64_t k = first; k < next;) {
    if (first_at[k] != kNever) {
      ++k;
      continue;
    }
    std::uint64_t e = k;
    while (e < next && first_at[e] == kNever) ++e;
    LossWindow w;
    w.first = k;
    w.count = e - k;
    w.seconds = w.count / link.rate_hz;
    w.after_s = first_at[k - 1];  // k > first: the first number arrived
    w.before_s = e < next ? first_at[e] : end_s;
    w.cause = cause_of(link, faults, std::min(w.after_s, w.before_s), std::max(w.after_s, w.before_s));
    led.lost += w.count;
    led.windows.push_back(w);
    k = e;
  }
  return led;
}

}  // namespace cog::testing
