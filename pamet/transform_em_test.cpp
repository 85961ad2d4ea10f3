#include "pamet/transform_em.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "pamet/serialize.hpp"
#include "pamet/transform_fixtures.hpp"

namespace cog::pamet {
namespace {

// f(x) = cos x as a loose approximator (weights on 1, cos, sin).
TransformEmState cosine_model() {
  TransformEmState s;
  LooseApprox f = make_loose_approx(LooseParams{});
  f.t = make_loose_transform(1, 1);
  f.t.w = {0.0, 1.0, 0.0};
  f.fitted = true;
  s.f = f;
  s.share = 0.5;
  s.noise_var = {0.01};
  s.box_lo = {-1};
  s.box_hi = {1};
  s.anneal_sd = 0;
  return s;
}

TEST(TransformEm, ClassifierByHand) {
  const auto s = cosine_model();
  EXPECT_DOUBLE_EQ(background_density(s), 0.5);
  // x = 0, y = 1: N(1; 1, 0.01) = 1/√(2π·0.01); P(T) = ½ on both sides.
  const double g = 1 / std::sqrt(2 * M_PI * 0.01);
  EXPECT_NEAR(tracking_probability(s, {0.0}, {1.0}), g / (g + 0.5), 1e-12);
  // 10 σ off f(x): background.
  EXPECT_LT(tracking_probability(s, {0.0}, {0.0}), 1e-15);
  EXPECT_THROW(tracking_probability(s, {0.0, 1.0}, {1.0}), InputError);
  EXPECT_THROW(tracking_probability(s, {0.0}, {NAN}), InputError);
  EXPECT_THROW(tracking_probability(s, {0.0}, {1.0, 2.0}), InputError);
}

TEST(TransformEm, OneStepByHand) {
  // Two samples on f, one off it; the E-step's γ are those of the classifier and the
  // M-step's share is their mean, σ² their weighted residual.
  auto s = cosine_model();
  SampleSet d;
  add_sample(d, {0.0}, {1.0});
  add_sample(d, {M_PI / 2}, {0.0});
  add_sample(d, {0.0}, {-0.9});
  std::vector<double> want;
  for (std::size_t i = 0; i < 3; ++i) want.push_back(tracking_probability(s, d.x_at(i), d.y_at(i)));
  TransformEmParams p;
  p.anneal_start = 0;
  const auto g = em_step(p, s, d);
  ASSERT_EQ(g.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(g[i], want[i], 1e-12);
  EXPECT_NEAR(s.share, (want[0] + want[1] + want[2]) / 3, 1e-12);
  EXPECT_EQ(s.iterations, 1);
}

// The eye-arm problem in miniature: a Cog-like arm seen by a camera (pixels), and a share
// of the samples replaced by a tracker locked on other things anywhere in the image.
using fixtures::cog_arm;

struct Data {
  SampleSet s;
  std::vector<bool> tracking;
};
Data eye_arm(std::uint64_t seed, int n, double junk, double noise_px = 1.0) {
  const auto truth = cog_arm();
  Rng rng(seed);
  Data d;
  for (int i = 0; i < n; ++i) {
    const auto x = fixtures::random_pose(rng);
    auto y = predict(truth, x);
    const bool tr = rng.uniform() >= junk;
    if (tr) for (double& v : y) v += noise_px * rng.normal();
    else y = {rng.uniform(0, 128), rng.uniform(0, 128)};
    add_sample(d.s, x, y);
    d.tracking.push_back(tr);
  }
  return d;
}

double clean_rms(const Approximator& f, std::uint64_t seed) {
  const auto t = eye_arm(seed, 300, 0.0, 0.0);
  double se = 0;
  for (std::size_t i = 0; i < t.s.size(); ++i) {
    const auto y = predict(f, t.s.x_at(i));
    se += std::pow(y[0] - t.s.y_row(i)[0], 2) + std::pow(y[1] - t.s.y_row(i)[1], 2);
  }
  return std::sqrt(se / (2.0 * t.s.size()));
}

TEST(TransformEm, ConvergesThroughEightyPercentJunkWithTheKinematicModel) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto d = eye_arm(seed, 1500, 0.8);
    KinematicParams kp = cog_arm().params;
    kp.seed = seed;
    const TransformEmParams p;
    const auto s = run_em(p, make_kinematic_approx(kp), d.s);
    EXPECT_TRUE(s.converged) << seed;
    EXPECT_LT(s.iterations, p.max_iterations) << seed;
    EXPECT_NEAR(s.share, 0.2, 0.03) << seed;
    EXPECT_NEAR(std::sqrt(s.noise_var[0]), 1.0, 0.2) << seed;
    EXPECT_LT(clean_rms(s.f, seed + 100), 1.0) << seed;
    // The classifier labels the training samples.
    const auto g = responsibilities(s, d.s);
    int right = 0;
    for (std::size_t i = 0; i < g.size(); ++i) right += (g[i] > 0.5) == d.tracking[i];
    EXPECT_GT(right / 1500.0, 0.97) << seed;
    EXPECT_TRUE(good_enough(p, s, eye_arm(seed + 50, 300, 0.8).s)) << seed;
  }
}

TEST(TransformEm, AnnealingIsWhatMakesItLockOn) {
  // The thesis' EM "could not be made to converge properly". Plain EM from a fit to all
  // samples (no σ ceiling, hence no fresh refit either) gets near the arm and stops a few
  // pixels off in most of these seeds; annealed, every one finds it. One run each.
  double plain = 0, annealed = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const auto d = eye_arm(seed, 1500, 0.8);
    TransformEmParams p;
    p.restarts = 1;
    const double a = clean_rms(run_em(p, make_kinematic_approx(cog_arm().params), d.s).f, seed + 100);
    EXPECT_LT(a, 0.5) << seed;
    annealed += a / 4;
    p.anneal_start = 0;
    plain += clean_rms(run_em(p, make_kinematic_approx(cog_arm().params), d.s).f, seed + 100) / 4;
  }
  EXPECT_GT(plain, 4 * annealed);
}

TEST(TransformEm, SameSamplesSameModelBitForBit) {
  const auto d = eye_arm(5, 600, 0.5);
  const TransformEmParams p;
  for (const Approximator& f : std::vector<Approximator>{make_memory_approx(MemoryParams{}), make_loose_approx(LooseParams{}),
                                                          make_kinematic_approx(cog_arm().params)})
    EXPECT_EQ(to_bytes(run_em(p, f, d.s)), to_bytes(run_em(p, f, d.s))) << kind_name(f);
}

TEST(TransformEm, NoRelationIsNotGoodEnough) {
  const auto d = eye_arm(7, 800, 1.0);  // all junk
  const TransformEmParams p;
  for (const Approximator& f : std::vector<Approximator>{make_loose_approx(LooseParams{}), make_kinematic_approx(cog_arm().params)}) {
    const auto s = run_em(p, f, d.s);
    const auto held_out = eye_arm(8, 300, 1.0).s;
    EXPECT_FALSE(good_enough(p, s, held_out)) << kind_name(f) << " share " << s.share << " held-out gain "
                                              << log_lik_gain(s, held_out);
  }
}

TEST(TransformEm, BadInputChangesNothing) {
  auto s = cosine_model();
  const auto before = s;
  SampleSet d;
  add_sample(d, {0.0}, {1.0});
  add_sample(d, {1.0}, {0.5});
  TransformEmParams p;
  SampleSet nan = d;
  nan.x[1] = NAN;
  EXPECT_THROW(em_step(p, s, nan), InputError);
  SampleSet wide;
  add_sample(wide, {0.0, 1.0}, {1.0});
  EXPECT_THROW(em_step(p, s, wide), InputError);
  EXPECT_THROW(em_step(p, s, SampleSet{}), InputError);
  p.anneal_factor = 1.5;
  EXPECT_THROW(em_step(p, s, d), InputError);
  EXPECT_EQ(s.share, before.share);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(std::get<LooseApprox>(s.f).t.w, std::get<LooseApprox>(before.f).t.w);
  TransformEmState unfitted;
  EXPECT_THROW(tracking_probability(unfitted, {0.0}, {1.0}), InputError);  // before data
  SampleSet flat;
  add_sample(flat, {0.0}, {1.0});
  add_sample(flat, {1.0}, {1.0});
  EXPECT_THROW(run_em(TransformEmParams{}, make_loose_approx(LooseParams{}), flat), InputError);
}

}  // namespace
}  // namespace cog::pamet
