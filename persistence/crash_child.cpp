// Child of persistence_crash_test: writes checkpoints in a loop until it is killed.
// Usage: persistence_crash_child <dir> <pipe fd> <modules>. Before each write it writes
// one byte to the pipe, so the parent knows how many writes were begun; checkpoint
// content is make_synthetic(id), so the parent can check what it finds byte for byte.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "persistence/checkpoint_store.hpp"
#include "persistence/synthetic.hpp"

int main(int argc, char** argv) {
  using namespace cog::persistence;
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <dir> <pipe fd> <modules>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const int fd = std::atoi(argv[2]);
  SyntheticShape shape;
  shape.modules = static_cast<std::size_t>(std::atol(argv[3]));
  try {
    auto store = CheckpointStore::open(dir);
    for (int i = 0; i < 100000; ++i) {  // bounded, in case the parent never kills
      const char c = 'w';
      if (write(fd, &c, 1) != 1) return 3;
      store.write(make_synthetic(store.next_id(), shape));
      store.keep_newest(3);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crash child: %s\n", e.what());
    return 1;
  }
  return 0;
}
