// Fault injection: a child process writes checkpoints in a loop and is SIGKILLed at
// seeded random moments; after each kill the database must open, verify, and hold
// exactly the checkpoints whose writes completed, each byte-identical to what was written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "common/rng.hpp"
#include "persistence/checkpoint_store.hpp"
#include "persistence/synthetic.hpp"
#include "persistence/test_util.hpp"

namespace cog::persistence {
namespace {

constexpr std::size_t kModules = 100;  // ~230 KB per checkpoint
constexpr int kKills = 30;

/// Starts the child writing into dir; returns its pid and the read end of its pipe.
std::pair<pid_t, int> spawn_child(const std::string& dir) {
  int fds[2];
  if (pipe(fds) != 0) return {-1, -1};
  const std::string exe = COG_PERSISTENCE_CRASH_CHILD;
  const std::string fd_arg = std::to_string(fds[1]);
  const std::string modules_arg = std::to_string(kModules);
  char* argv[] = {const_cast<char*>(exe.c_str()), const_cast<char*>(dir.c_str()), const_cast<char*>(fd_arg.c_str()),
                  const_cast<char*>(modules_arg.c_str()), nullptr};
  const pid_t pid = fork();
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec (the parent has threads).
    close(fds[0]);
    execv(argv[0], argv);
    _exit(127);
  }
  close(fds[1]);
  return {pid, fds[0]};
}

/// Reads n bytes from fd; returns how many arrived before EOF.
int read_bytes(int fd, int n) {
  int got = 0;
  char c;
  while (got < n) {
    const ssize_t r = read(fd, &c, 1);
    if (r == 1) ++got;
    else if (r == 0) break;
    else if (errno != EINTR) break;
  }
  return got;
}

/// Reads until EOF; returns the number of bytes.
int drain(int fd) {
  int got = 0;
  char buf[256];
  for (;;) {
    const ssize_t r = read(fd, buf, sizeof buf);
    if (r > 0) got += static_cast<int>(r);
    else if (r == 0 || errno != EINTR) break;
  }
  return got;
}

TEST(Crash, KilledWriterLeavesOnlyWholeCheckpoints) {
  const auto dir = testing::scratch_dir("crash");
  SyntheticShape shape;
  shape.modules = kModules;
  Rng rng(20260313);
  std::uint64_t next = 1;  // next id before the round
  std::size_t count = 0;   // checkpoints in the store before the round
  int torn = 0;            // kills that landed after a write was begun and before it committed
  for (int round = 0; round < kKills; ++round) {
    const int k = 1 + static_cast<int>(rng.below(4));       // writes begun before the kill
    const std::uint64_t spin = rng.below(4'000'000);          // busy loop iterations after the k-th byte
    auto [pid, fd] = spawn_child(dir);
    ASSERT_GT(pid, 0);
    const int got = read_bytes(fd, k);
    volatile std::uint64_t sink = 0;
    for (std::uint64_t i = 0; i < spin; ++i) sink = sink + i;
    kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const int begun = got + drain(fd);
    close(fd);
    ASSERT_EQ(got, k) << "child ended early, status " << status;
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child was not killed, status " << status;

    auto store = CheckpointStore::open(dir);  // verifies every checkpoint and RocksDB's checksums
    const std::uint64_t committed = store.next_id() - next;
    // Every write that finished is there; at most the one in flight is missing.
    EXPECT_TRUE(committed == static_cast<std::uint64_t>(begun) || committed + 1 == static_cast<std::uint64_t>(begun))
        << "round " << round << ": " << begun << " writes begun, " << committed << " committed";
    if (committed + 1 == static_cast<std::uint64_t>(begun)) ++torn;
    const auto metas = store.list();
    ASSERT_FALSE(metas.empty()) << "round " << round;
    // The child prunes to the newest 3 after each write, so what is left is a run of
    // consecutive ids ending at the newest; a kill between write and prune leaves one more.
    if (committed >= 2) EXPECT_LE(metas.size(), 4u) << "round " << round;
    else EXPECT_LE(metas.size(), count + committed) << "round " << round;
    for (std::size_t i = 0; i < metas.size(); ++i)
      EXPECT_EQ(metas[i].id(), store.next_id() - metas.size() + i) << "round " << round;
    count = metas.size();
    for (const auto& m : metas) {
      EXPECT_EQ(difference(store.load(m.id()), make_synthetic(m.id(), shape)), "") << "checkpoint " << m.id();
    }
    const auto latest = store.load_latest();
    EXPECT_EQ(latest.meta.id(), store.next_id() - 1);
    EXPECT_EQ(difference(latest, make_synthetic(latest.meta.id(), shape)), "");
    next = store.next_id();
  }
  std::printf("%d kills, %d of them with a write in flight, %llu checkpoints committed\n", kKills, torn,
              static_cast<unsigned long long>(next - 1));
  RecordProperty("torn_writes", torn);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cog::persistence
