#include "common/cpu_time.hpp"

#include <sys/resource.h>

namespace cog {

namespace {

double cpu_s(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

double process_cpu_s() { return cpu_s(RUSAGE_SELF); }

double thread_cpu_s() { return cpu_s(RUSAGE_THREAD); }

}  // namespace cog
