#include "pamet/reach.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "common/svg_plot.hpp"
#include "devices/renderer.hpp"
#include "pamet/eye_arm_rig.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

namespace {

constexpr const char* kName = "reach";

// What the eyes report in time order: on the hand in stretches, on junk (the place of
// another pair: somewhere else the eyes lock onto) in stretches of mean junk_hold_s,
// the junk stretches a junk_share of the time. is_junk: the ground truth.
SampleSet with_junk(const ReachParams& p, const EyeArmRecording& rec, Rng& rng, std::vector<bool>& is_junk) {
  const auto& s = rec.pairs;
  SampleSet out;
  is_junk.assign(s.size(), false);
  const double on_s = p.junk_share > 0 ? p.junk_hold_s * (1 - p.junk_share) / p.junk_share : 1e300;
  bool junk = rng.uniform() < p.junk_share;
  double until = rec.t.empty() ? 0 : rec.t[0] + rng.exponential(1.0 / (junk ? p.junk_hold_s : on_s));
  std::size_t target = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    while (rec.t[i] >= until) {
      junk = !junk && p.junk_share > 0;
      until += rng.exponential(1.0 / (junk ? p.junk_hold_s : on_s));
      if (junk) target = static_cast<std::size_t>(rng.uniform() * static_cast<double>(s.size())) % s.size();
    }
    is_junk[i] = junk;
    add_sample(out, s.x_at(i), junk ? s.y_at(target) : s.y_at(i));
  }
  return out;
}

KinematicParams chain_params(const EyeArmRecording& rec, std::uint64_t seed) {
  KinematicParams kp;
  kp.axes = rec.axes;
  kp.output = KinematicOutput::kPoint;
  kp.seed = seed;
  return kp;
}

// RMS distance of f's estimate from the true point over clean pairs (m).
double rms_m(const Approximator& f, const SampleSet& clean) {
  double s = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const auto y = predict(f, clean.x_at(i));
    for (std::size_t j = 0; j < 3; ++j) s += std::pow(y[j] - clean.y_row(i)[j], 2);
  }
  return std::sqrt(s / static_cast<double>(clean.size()));
}

struct Learned {
  TransformEmState em;       // unsupervised
  Approximator labelled;     // the baseline: fitted to the tracking pairs only
  bool converged = false;    // good_enough on the held-out pairs (junk and all)
  double em_rms_m = 0, labelled_rms_m = 0, junk_realised = 0;
  double robot_s = 0;
};

Learned learn(const ReachParams& p, std::uint64_t seed, std::ostream* progress) {
  auto rp = p.recording;
  rp.seed = seed;
  const auto rec = record_eye_arm(rp);
  Rng rng = Rng::for_module(seed, "pamet.reach.junk");
  std::vector<bool> is_junk;
  const auto seen = with_junk(p, rec, rng, is_junk);
  std::vector<std::size_t> train, held, tracking;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    (i % 5 == 4 ? held : train).push_back(i);
    if (i % 5 != 4 && !is_junk[i]) tracking.push_back(i);
  }
  Learned out{TransformEmState{}, make_kinematic_approx(chain_params(rec, seed)), false, 0, 0, 0, rec.robot_s};
  auto em_params = p.em;
  em_params.seed = seed;
  out.em = run_em(em_params, make_kinematic_approx(chain_params(rec, seed)), subset(seen, train));
  out.converged = good_enough(em_params, out.em, subset(seen, held));
  const auto labelled_set = subset(rec.pairs, tracking);
  fit(out.labelled, labelled_set, std::vector<double>(labelled_set.size(), 1.0));
  const auto clean_held = subset(rec.pairs, held);
  out.em_rms_m = rms_m(out.em.f, clean_held);
  out.labelled_rms_m = rms_m(out.labelled, clean_held);
  out.junk_realised = static_cast<double>(std::count(is_junk.begin(), is_junk.end(), true)) / static_cast<double>(is_junk.size());
  if (progress)
    *progress << kName << ": seed " << seed << ": " << seen.size() << " pairs, " << 100 * out.junk_realised
              << " % junk; EM share " << out.em.share << ", " << 100 * out.em_rms_m << " cm RMS, good_enough "
              << out.converged << "; labelled " << 100 * out.labelled_rms_m << " cm RMS" << std::endl;
  return out;
}

struct Showing {
  double miss_m = 0;     // the hand's distance from the ball at the end (m)
  double reached_s = -1; // first time within success_m (s), −1: never
};

// 20 (p.showings) ball placements, each at the palm of a random pose within the inner
// ranges (and in view); the controller drives f(x) to the ball's eye-frame point.
std::vector<Showing> reach_with(const ReachParams& p, const Approximator& f, std::uint64_t seed) {
  const auto& rp = p.recording;
  eye_arm::Rig rig(rp), probe(rp);
  Rng rng = Rng::for_module(seed, "pamet.reach.ball");
  while (devices::sim_time(*rig.sim) < rp.settle_s) rig.step();
  const int steps_per_control = std::max(1, static_cast<int>(std::lround(1.0 / (p.control_hz * rp.timestep_s))));
  const double dt_c = steps_per_control * rp.timestep_s;
  std::vector<Showing> out;
  while (out.size() < p.showings) {
    std::array<double, 3> ball{};
    for (int tries = 0;; ++tries) {
      COG_REQUIRE(tries < 1000, kName << ": no ball placement in view");
      for (std::size_t k = 0; k < 4; ++k) {
        const double lo = rp.lo[k] + p.inner * (rp.hi[k] - rp.lo[k]), hi = rp.hi[k] - p.inner * (rp.hi[k] - rp.lo[k]);
        devices::set_joint_angle(*probe.sim, rp.joints[k], rng.uniform(lo, hi));
      }
      ball = probe.spot({0, 0, 0});
      const auto px = devices::project_point(*rig.sim, rp.camera, ball);
      if (px.in_view && px.depth >= rp.min_depth_m) break;
    }
    // Between showings the arm goes back to rest (the middle of its ranges) for rest_s.
    for (std::size_t k = 0; k < 4; ++k) rig.target[rig.arm[k]] = 0.5 * (rp.lo[k] + rp.hi[k]);
    for (const double t1 = devices::sim_time(*rig.sim); devices::sim_time(*rig.sim) - t1 < p.rest_s;) rig.step();
    const auto e = eye_arm::eye_frame_point(*rig.sim, rp.camera, ball);
    const std::vector<double> goal{e[0], e[1], e[2]};
    Showing sh;
    const double t0 = devices::sim_time(*rig.sim);
    auto distance = [&] {
      const auto h = rig.spot({0, 0, 0});
      return std::sqrt(std::pow(h[0] - ball[0], 2) + std::pow(h[1] - ball[1], 2) + std::pow(h[2] - ball[2], 2));
    };
    while (devices::sim_time(*rig.sim) - t0 < p.reach_s) {
      std::vector<double> x(4);
      for (std::size_t k = 0; k < 4; ++k) x[k] = devices::pot_angle(*rig.sim, rp.joints[k]);
      const auto xdot = velocity_toward(p.control, f, x, goal);
      for (std::size_t k = 0; k < 4; ++k) {  // the joint targets integrate the velocity (the movers' path would)
        auto& t = rig.target[rig.arm[k]];
        t = std::clamp(t + xdot[k] * dt_c, rp.lo[k], rp.hi[k]);
      }
      for (int i = 0; i < steps_per_control; ++i) rig.step();
      if (sh.reached_s < 0 && distance() <= p.success_m) sh.reached_s = devices::sim_time(*rig.sim) - t0;
    }
    sh.miss_m = distance();
    out.push_back(sh);
  }
  return out;
}

nlohmann::json score(const ReachParams& p, const std::vector<Showing>& shows) {
  std::vector<double> times, misses;
  int ok = 0;
  for (const auto& s : shows) {
    misses.push_back(s.miss_m);
    if (s.miss_m <= p.success_m) {
      ++ok;
      times.push_back(s.reached_s >= 0 ? s.reached_s : p.reach_s);
    }
  }
  nlohmann::json j;
  j["reach_success"] = static_cast<double>(ok) / static_cast<double>(shows.size());
  j["reach_time_s"] = times.empty() ? -1.0 : mean(times);
  j["miss_cm"] = nlohmann::json::array();
  for (double m : misses) j["miss_cm"].push_back(100 * m);
  std::sort(misses.begin(), misses.end());
  j["median_miss_cm"] = 100 * misses[misses.size() / 2];
  return j;
}

}  // namespace

void validate(const ReachParams& p) {
  validate(p.recording);
  COG_REQUIRE(p.recording.eye_point, kName << ": the recording must report eye-frame points");
  COG_REQUIRE(p.junk_share >= 0 && p.junk_share <= 0.95, kName << ": junk_share must be in [0, 0.95]");
  COG_REQUIRE(p.junk_hold_s > 0 && p.reach_s > 0 && p.success_m > 0 && p.control_hz > 0,
              kName << ": junk_hold_s, reach_s, success_m and control_hz must be > 0");
  COG_REQUIRE(p.showings >= 1, kName << ": needs >= 1 showing");
  COG_REQUIRE(p.inner >= 0 && p.inner < 0.5, kName << ": inner must be in [0, 0.5)");
  COG_REQUIRE(p.rest_s >= 0, kName << ": rest_s must be >= 0");
  COG_REQUIRE(!p.seeds.empty(), kName << ": needs >= 1 seed");
  for (double m : p.more_junk) COG_REQUIRE(m >= 0 && m <= 0.95, kName << ": more_junk shares must be in [0, 0.95]");
  validate(p.em);
  validate(p.control);
}

ReachParams reach_params(bool fast, std::uint64_t seed) {
  ReachParams p;
  p.recording.eye_point = true;
  p.recording.recordings = 1;
  p.recording.frame_stride = 2;  // 15 Hz
  p.recording.samples = fast ? 900 : 3000;
  p.seeds = {seed};
  if (!fast) {
    for (std::uint64_t s = 1; s <= 5; ++s)
      if (s != seed) p.seeds.push_back(s);
    p.more_junk = {0.8};
  }
  return p;
}

nlohmann::json run_reach(const ReachParams& p, const std::string& out_dir, std::ostream* progress) {
  validate(p);
  std::vector<Learned> runs;
  int converged = 0;
  for (auto s : p.seeds) {
    runs.push_back(learn(p, s, progress));
    converged += runs.back().converged;
  }
  const auto& first = runs.front();
  const auto em = score(p, reach_with(p, first.em.f, p.seeds.front()));
  const auto base = score(p, reach_with(p, first.labelled, p.seeds.front()));
  if (progress)
    *progress << kName << ": unsupervised " << em["reach_success"] << " of " << p.showings << " showings within "
              << 100 * p.success_m << " cm; labelled " << base["reach_success"] << std::endl;
  nlohmann::json j;
  j["experiment"] = kName;
  j["seed"] = p.seeds.front();
  j["x"] = "r_sh_a, r_sh_b, r_sh_c, r_elbow potentiometer angles (rad)";
  j["y"] = "the point the eyes fixate, in " + p.recording.camera + "'s frame (m: right, up, forward), head and eyes fixed";
  j["pairs"] = p.recording.samples;
  j["junk_share"] = p.junk_share;
  j["junk_realised"] = first.junk_realised;
  j["robot_s_babbling"] = first.robot_s;
  j["showings"] = p.showings;
  j["success_cm"] = 100 * p.success_m;
  j["reach_success"] = em["reach_success"];
  j["reach_time_s"] = em["reach_time_s"];
  j["median_miss_cm"] = em["median_miss_cm"];
  j["miss_cm"] = em["miss_cm"];
  j["converged_seeds"] = converged;
  j["seeds"] = p.seeds;
  j["model"] = {{"share", first.em.share}, {"rms_cm", 100 * first.em_rms_m}, {"good_enough", first.converged}};
  j["baseline"] = {{"what", "the same chain fitted to the tracking pairs only (labelled)"},
                   {"reach_success", base["reach_success"]}, {"reach_time_s", base["reach_time_s"]},
                   {"median_miss_cm", base["median_miss_cm"]}, {"rms_cm", 100 * first.labelled_rms_m}};
  j["goals"] = {{"reach_success_min", 0.9}, {"converged_seeds_of", p.seeds.size()},
                {"met", em["reach_success"].get<double>() >= 0.9 && converged == static_cast<int>(p.seeds.size())}};
  // The same at further junk shares (learning and reaching; the baseline is the same data's tracking pairs).
  double more_robot_s = 0;
  for (double share : p.more_junk) {
    auto q = p;
    q.junk_share = share;
    int conv = 0;
    std::vector<Learned> more;
    for (auto s : q.seeds) {
      more.push_back(learn(q, s, progress));
      conv += more.back().converged;
      more_robot_s += more.back().robot_s + 2 * static_cast<double>(q.showings) * (q.reach_s + q.rest_s) / static_cast<double>(q.seeds.size());
    }
    const auto e = score(q, reach_with(q, more.front().em.f, q.seeds.front()));
    const auto b = score(q, reach_with(q, more.front().labelled, q.seeds.front()));
    j["at_junk"].push_back({{"junk_share", share}, {"reach_success", e["reach_success"]}, {"reach_time_s", e["reach_time_s"]},
                            {"median_miss_cm", e["median_miss_cm"]}, {"converged_seeds", conv},
                            {"model_rms_cm", 100 * more.front().em_rms_m}, {"share", more.front().em.share},
                            {"baseline", {{"reach_success", b["reach_success"]}, {"median_miss_cm", b["median_miss_cm"]}}}});
  }
  // What `cog demo`'s table reads: the body, robot time, the criteria.
  j["body"] = "cog";
  double robot_s = 2 * static_cast<double>(p.showings) * (p.reach_s + p.rest_s) + more_robot_s;
  for (const auto& r : runs) robot_s += r.robot_s;
  j["robot_time_s"] = robot_s;
  j["criteria"] = {{"reach_success >= 0.9", em["reach_success"].get<double>() >= 0.9},
                   {"converged in every seed", converged == static_cast<int>(p.seeds.size())}};
  const std::string dir = out_dir + "/" + kName;
  std::filesystem::create_directories(dir);
  SvgChart chart("reach: the hand's distance from the ball after each showing", "showing", "miss (cm)");
  for (const auto* which : {"unsupervised", "labelled"}) {
    SvgSeries s;
    s.label = std::string(which) + (std::string(which) == "unsupervised" ? " (EM)" : " (baseline)");
    s.color = std::string(which) == "unsupervised" ? "#d62728" : "#1f77b4";
    s.scatter = true;
    const auto& m = std::string(which) == "unsupervised" ? em["miss_cm"] : base["miss_cm"];
    for (std::size_t i = 0; i < m.size(); ++i) s.points.emplace_back(static_cast<double>(i + 1), m[i].get<double>());
    chart.add(std::move(s));
  }
  SvgSeries line;
  line.label = "success";
  line.color = "#2ca02c";
  line.points = {{1.0, 100 * p.success_m}, {static_cast<double>(p.showings), 100 * p.success_m}};
  chart.add(std::move(line));
  chart.write(dir + "/miss.svg");
  j["figures"] = {dir + "/miss.svg"};
  return j;
}

nlohmann::json reach_experiment(const ExperimentContext& ctx) {
  auto j = run_reach(reach_params(ctx.fast, ctx.seed), ctx.out_dir, ctx.progress);
  j["fast"] = ctx.fast;
  return j;
}

}  // namespace cog::pamet
