#pragma once
// CPU time of the whole process, for benchmarks that measure work done on threads other
// than the caller's (llvmpipe's, a render thread's): Google Benchmark's CPU column counts
// the calling thread only.
namespace cog {

/// User + system CPU time (s) of every thread of this process so far.
double process_cpu_s();
/// User + system CPU time (s) of the calling thread so far.
double thread_cpu_s();

}  // namespace cog
