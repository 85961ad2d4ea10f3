#include <gtest/gtest.h>

#include <cmath>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "pamet/serialize.hpp"

namespace cog::pamet {
namespace {

SampleSet wave(int n) {
  Rng rng(4);
  SampleSet s;
  for (int i = 0; i < n; ++i) {
    const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1);
    add_sample(s, {a, b}, {std::sin(a) + b, std::cos(b)});
  }
  return s;
}

// Same predictions and Jacobians at a few points, bit for bit.
void expect_same(const Approximator& a, const Approximator& b) {
  ASSERT_EQ(kind_name(a), kind_name(b));
  for (const auto& x : {std::vector<double>{0.1, 0.2}, {-0.5, 0.7}, {0.9, -0.9}}) {
    EXPECT_EQ(predict(a, x), predict(b, x)) << kind_name(a);
    EXPECT_EQ(jacobian(a, x), jacobian(b, x)) << kind_name(a);
  }
}

TEST(TransformSerialize, ApproximatorsRoundTrip) {
  const auto s = wave(200);
  std::vector<double> w(s.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.5 + 0.5 * std::sin(static_cast<double>(i));
  MemoryParams mp;
  mp.sigma_candidates = {0.1, 0.3};
  KinematicParams kp;
  kp.axes = {{0, 0, 1}, {0, 1, 0}};
  kp.output = KinematicOutput::kGaze;
  kp.starts = 3;
  std::vector<Approximator> all{make_memory_approx(mp), make_loose_approx(LooseParams{1e-4}), make_kinematic_approx(kp)};
  for (auto& a : all) {
    const auto empty = approximator_from_bytes(to_bytes(a));  // unfitted ones too
    EXPECT_FALSE(is_fitted(empty));
    SampleSet t = s;
    if (kind_name(a) == "kinematic")  // gaze angles of a point: keep them in range
      for (std::size_t i = 0; i < t.size(); ++i) t.y[2 * i] = 0.3 * t.y[2 * i];
    fit(a, t, w);
    expect_same(a, approximator_from_bytes(to_bytes(a)));
  }
  const auto m2 = std::get<MemoryApprox>(approximator_from_bytes(to_bytes(all[0])));
  EXPECT_EQ(m2.sigma, std::get<MemoryApprox>(all[0]).sigma);
  EXPECT_EQ(m2.w, w);
  EXPECT_EQ(peek_tag(to_bytes(all[1])), ModelTag::kApproximator);
}

TEST(TransformSerialize, EmStateRoundTripsAndGoesOnTheSame) {
  const auto s = wave(150);
  TransformEmParams p;
  p.max_iterations = 5;
  auto st = run_em(p, make_loose_approx(LooseParams{}), s);
  auto back = transform_em_state_from_bytes(to_bytes(st));
  EXPECT_EQ(back.share, st.share);
  EXPECT_EQ(back.noise_var, st.noise_var);
  EXPECT_EQ(back.box_hi, st.box_hi);
  EXPECT_EQ(back.iterations, st.iterations);
  EXPECT_EQ(back.converged, st.converged);
  expect_same(st.f, back.f);
  // A restored model's next EM step is the original's.
  EXPECT_EQ(em_step(p, st, s), em_step(p, back, s));
  EXPECT_EQ(to_bytes(st), to_bytes(back));
}

TEST(TransformSerialize, BadBytesProduceNothing) {
  auto st = run_em(TransformEmParams{}, make_loose_approx(LooseParams{}), wave(100));
  auto bytes = to_bytes(st);
  bytes[bytes.size() / 2] ^= 1;
  EXPECT_THROW(transform_em_state_from_bytes(bytes), InputError);  // checksum
  EXPECT_THROW(approximator_from_bytes(to_bytes(st)), InputError);  // wrong tag
  EXPECT_THROW(transform_em_state_from_bytes(to_bytes(st).substr(0, 30)), InputError);
  st.share = 1.0;
  EXPECT_THROW(to_bytes(st), InputError);  // refuses to write an invalid model
}

TEST(TransformSerialize, RecordsRoundTrip) {
  const auto st = run_em(TransformEmParams{}, make_loose_approx(LooseParams{}), wave(100));
  TransformModellerRecord none;  // before any batch: no model
  none.batches = 0;
  const auto n2 = transform_modeller_record_from_bytes(to_bytes(none));
  EXPECT_FALSE(n2.em.has_value());
  EXPECT_FALSE(n2.found);
  TransformModellerRecord rec;
  rec.em = st;
  rec.found = true;
  rec.batches = 3;
  rec.version = 2;
  rec.found_t = 12.5;
  rec.held_out_gain = 0.7;
  rec.transformer = "_XFM/0x12345678";
  const auto back = transform_modeller_record_from_bytes(to_bytes(rec));
  ASSERT_TRUE(back.em.has_value());
  EXPECT_EQ(to_bytes(*back.em), to_bytes(st));
  EXPECT_TRUE(back.found);
  EXPECT_EQ(back.batches, 3);
  EXPECT_EQ(back.version, 2u);
  EXPECT_EQ(back.found_t, 12.5);
  EXPECT_EQ(back.held_out_gain, 0.7);
  EXPECT_EQ(back.transformer, rec.transformer);
  EXPECT_EQ(peek_tag(to_bytes(rec)), ModelTag::kTransformModellerRecord);

  TransformerRecord tr{st, 4, 9.0};
  const auto t2 = transformer_record_from_bytes(to_bytes(tr));
  EXPECT_EQ(to_bytes(t2.model), to_bytes(st));
  EXPECT_EQ(t2.version, 4u);
  EXPECT_EQ(t2.found_t, 9.0);
  EXPECT_EQ(peek_tag(to_bytes(tr)), ModelTag::kTransformerRecord);
  EXPECT_THROW(transformer_record_from_bytes(to_bytes(rec)), InputError);  // another record's tag
  auto bad = to_bytes(tr);
  bad[bad.size() - 20] ^= 4;
  EXPECT_THROW(transformer_record_from_bytes(bad), InputError);
  tr.version = 0;
  EXPECT_THROW(transformer_record_from_bytes(to_bytes(tr)), InputError);
}

}  // namespace
}  // namespace cog::pamet
