// One msprings step (500 Hz loop body) for Cog's full muscle set: simple vs complex
// coupling, and the complex model's fast path vs its direct (Appendix A) evaluation.
#include <benchmark/benchmark.h>

#include <cmath>

#include "meso/cog_body.hpp"
#include "meso/msprings.hpp"

using namespace cog::meso;

namespace {

Eigen::VectorXd posture() {
  Eigen::VectorXd th(kCogJoints);
  for (int j = 0; j < kCogJoints; ++j) th[j] = 0.3 * std::sin(1.7 * j + 0.4);
  return th;
}

void step_loop(benchmark::State& st, bool complex) {
  const MspringsParams p = cog_msprings_params(complex);
  MspringsState s = msprings_init(p, posture());
  MaskedCommand c;
  c.mask = (1ull << kCogMuscles) - 1;
  c.velocity = Eigen::VectorXd::Constant(kCogMuscles, 0.1);
  c.stiffness = Eigen::VectorXd::Constant(kCogMuscles, 2.0);
  const Eigen::VectorXd thd = Eigen::VectorXd::Constant(kCogJoints, 0.05);
  Eigen::VectorXd th = posture();
  double t = 0;
  long i = 0;
  for (auto _ : st) {
    t += 0.002;
    if (++i % 10 == 0) {
      c.t = t;
      msprings_command(p, s, c);
    }
    th[3] = 1.0 + 0.5 * std::sin(t);
    benchmark::DoNotOptimize(msprings_step(p, s, th, thd, t, 0.002));
  }
  st.counters["muscles"] = kCogMuscles;
}

void BM_MspringsStepSimple(benchmark::State& st) { step_loop(st, false); }
void BM_MspringsStepComplex(benchmark::State& st) { step_loop(st, true); }

void BM_ComplexEvaluateFast(benchmark::State& st) {
  const auto m = cog_complex_coupling();
  Eigen::VectorXd l, th = posture();
  Eigen::MatrixXd R;
  for (auto _ : st) {
    th[3] += 1e-6;
    m->evaluate(th, l, R);
    benchmark::DoNotOptimize(R.data());
  }
}

void BM_ComplexEvaluateDirect(benchmark::State& st) {
  const auto m = cog_complex_coupling();
  Eigen::VectorXd l, th = posture();
  Eigen::MatrixXd R;
  for (auto _ : st) {
    th[3] += 1e-6;
    m->evaluate_direct(th, l, R);
    benchmark::DoNotOptimize(R.data());
  }
}

void BM_SimpleEvaluate(benchmark::State& st) {
  const auto m = cog_simple_coupling();
  Eigen::VectorXd l, th = posture();
  Eigen::MatrixXd R;
  for (auto _ : st) {
    th[3] += 1e-6;
    m->evaluate(th, l, R);
    benchmark::DoNotOptimize(R.data());
  }
}

}  // namespace

BENCHMARK(BM_MspringsStepSimple);
BENCHMARK(BM_MspringsStepComplex);
BENCHMARK(BM_SimpleEvaluate);
BENCHMARK(BM_ComplexEvaluateFast);
BENCHMARK(BM_ComplexEvaluateDirect);
BENCHMARK_MAIN();
