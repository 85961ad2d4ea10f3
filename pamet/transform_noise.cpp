#include "pamet/transform_noise.hpp"

#include "pamet/reach.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>

#include "common/check.hpp"
#include "common/svg_plot.hpp"
#include "pamet/approximator.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

namespace {

constexpr const char* kName = "transform-noise";

// One approximator's measurements at one junk share, over the folds.
struct Cell {
  std::vector<double> rms, corr;           // on the clean held-out recording
  std::vector<double> share, accuracy;     // EM only: estimated P(T), labels right on the training samples
  int converged = 0, good = 0;             // EM only: runs that converged / passed good_enough
};

struct Approximators {
  std::vector<std::string> names{"memory", "loose", "kinematic"};
  std::vector<Approximator> prototypes;
};

// The memory model's σ by leave-one-out on the clean training recordings of a fold.
double memory_sigma(const TransformNoiseParams& p, const SampleSet& clean_train) {
  MemoryParams mp;
  mp.sigma_candidates = p.memory_sigmas;
  auto m = make_memory_approx(mp);
  fit(m, clean_train, std::vector<double>(clean_train.size(), 1.0));
  return m.sigma;
}

Approximators prototypes(const TransformNoiseParams& p, const EyeArmRecording& rec, double sigma) {
  Approximators a;
  MemoryParams mp;
  mp.sigma = sigma;
  KinematicParams kp = p.kinematic;
  kp.axes = rec.axes;
  a.prototypes = {make_memory_approx(mp), make_loose_approx(p.loose), make_kinematic_approx(kp)};
  return a;
}

// Labels right: γ > ½ where the sample is tracking, γ ≤ ½ where it is junk.
double label_accuracy(const std::vector<double>& gamma, const std::vector<bool>& tracking,
                      const std::vector<std::size_t>& index) {
  std::size_t right = 0;
  for (std::size_t i = 0; i < gamma.size(); ++i) right += (gamma[i] > 0.5) == tracking[index[i]];
  return static_cast<double>(right) / static_cast<double>(gamma.size());
}

nlohmann::json curve(const std::vector<Cell>& cells, bool em) {
  nlohmann::json j;
  for (const char* key : {"rms_px", "rms_px_sd", "corr", "corr_sd", "rms_px_folds", "corr_folds"})
    j[key] = nlohmann::json::array();
  if (em)
    for (const char* key : {"share", "label_accuracy", "converged", "good_enough"}) j[key] = nlohmann::json::array();
  for (const Cell& c : cells) {
    const auto r = mean_sd(c.rms), q = mean_sd(c.corr);
    j["rms_px"].push_back(r.mean);
    j["rms_px_sd"].push_back(r.sd);
    j["corr"].push_back(q.mean);
    j["corr_sd"].push_back(q.sd);
    j["rms_px_folds"].push_back(c.rms);
    j["corr_folds"].push_back(c.corr);
    if (!em) continue;
    j["share"].push_back(mean_sd(c.share).mean);
    j["label_accuracy"].push_back(mean_sd(c.accuracy).mean);
    j["converged"].push_back(c.converged);
    j["good_enough"].push_back(c.good);
  }
  return j;
}

// RMS and correlation on the clean held-out recording, estimates clipped to the image.
FitQuality quality(const TransformNoiseParams& p, const Approximator& f, const SampleSet& test) {
  auto pred = predict_all(f, test);
  clip_to_box(pred, p.junk.lo, p.junk.hi);
  return fit_quality(pred, test);
}

std::size_t index_of(const std::vector<double>& v, double x) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i] - x) < 1e-9) return i;
  COG_REQUIRE(false, kName << ": junk shares must include " << x);
  return 0;
}

void plot(const std::string& path, const std::string& title, const std::string& y_label, const nlohmann::json& approx,
          const std::vector<double>& shares, const char* key) {
  const std::map<std::string, std::string> colour{{"memory", "#1f77b4"}, {"loose", "#2ca02c"}, {"kinematic", "#d62728"}};
  SvgChart chart(title, "junk share of the training samples (%)", y_label);
  for (const auto& [name, c] : colour) {
    for (const char* mode : {"em", "plain"}) {
      SvgSeries s;
      s.label = name + (std::string(mode) == "em" ? " (EM)" : " (plain fit)");
      s.color = c;
      s.scatter = std::string(mode) == "plain";
      const auto& ys = approx.at(name).at("curves").at(mode).at(key);
      for (std::size_t i = 0; i < shares.size(); ++i) s.points.emplace_back(100 * shares[i], ys.at(i).get<double>());
      chart.add(std::move(s));
    }
  }
  chart.write(path);
}

}  // namespace

TransformNoiseParams transform_noise_params(bool fast, std::uint64_t seed) {
  TransformNoiseParams p;
  p.recording.seed = seed;
  p.em.seed = seed;
  p.kinematic.seed = seed;
  if (fast) {
    p.recording.samples = 150;
    p.recording.frame_stride = 3;
    p.junk_shares = {0.0, 0.8};
    p.folds_evaluated = 4;
  } else {
    p.recording.samples = 2000;
    p.recording.frame_stride = 2;
    for (int k = 0; k <= 9; ++k) p.junk_shares.push_back(k / 10.0);
  }
  p.memory_sigmas = {0.04, 0.07, 0.1, 0.15, 0.25};
  return p;
}

nlohmann::json run_transform_noise(const TransformNoiseParams& p, const std::string& out_dir, std::ostream* progress) {
  index_of(p.junk_shares, 0.0);
  const std::size_t at80 = index_of(p.junk_shares, 0.8);
  COG_REQUIRE(p.recording.recordings >= 2, kName << ": cross-validation needs >= 2 recordings");
  const EyeArmRecording rec = record_eye_arm(p.recording);
  const SampleSet& clean = rec.pairs;
  if (progress) *progress << kName << ": " << clean.size() << " pairs in " << rec.robot_s << " robot-s" << std::endl;
  const std::size_t folds = p.recording.recordings;
  const std::size_t tested = p.folds_evaluated == 0 ? folds : std::min(p.folds_evaluated, folds);
  // Per fold: the clean split, the memory model's σ.
  std::vector<Fold> clean_folds;
  std::vector<double> sigmas;
  for (std::size_t k = 0; k < tested; ++k) {
    clean_folds.push_back(make_fold(clean, rec.start, k));
    sigmas.push_back(memory_sigma(p, clean_folds.back().train));
  }
  const std::vector<std::string> names{"memory", "loose", "kinematic"};
  std::map<std::string, std::vector<Cell>> em_cells, plain_cells;
  for (const auto& n : names) em_cells[n] = plain_cells[n] = std::vector<Cell>(p.junk_shares.size());
  std::vector<double> realised;
  for (std::size_t si = 0; si < p.junk_shares.size(); ++si) {
    // The same junk for every approximator: each recording gets exactly its share.
    SampleSet dirty = clean;
    std::vector<bool> tracking;
    Rng rng = Rng::for_module(p.recording.seed, "transform-noise.junk." + std::to_string(si));
    for (std::size_t r = 0; r < folds; ++r) {
      std::vector<std::size_t> idx;
      for (std::size_t i = rec.start[r]; i < rec.start[r + 1]; ++i) idx.push_back(i);
      SampleSet part = subset(clean, idx);
      const std::vector<double> t(rec.t.begin() + static_cast<std::ptrdiff_t>(rec.start[r]),
                                  rec.t.begin() + static_cast<std::ptrdiff_t>(rec.start[r + 1]));
      const auto tr = replace_with_junk(part, t, p.junk_shares[si], p.junk, rng);
      tracking.insert(tracking.end(), tr.begin(), tr.end());
      std::copy(part.y.begin(), part.y.end(), dirty.y.begin() + static_cast<std::ptrdiff_t>(rec.start[r] * clean.dy));
    }
    realised.push_back(1.0 - static_cast<double>(std::count(tracking.begin(), tracking.end(), true)) /
                                 static_cast<double>(tracking.size()));
    for (std::size_t k = 0; k < tested; ++k) {
      const Fold train = make_fold(dirty, rec.start, k);
      const SampleSet& test = clean_folds[k].test;
      const Approximators a = prototypes(p, rec, sigmas[k]);
      for (std::size_t m = 0; m < names.size(); ++m) {
        const auto st = run_em(p.em, a.prototypes[m], train.train);
        Cell& e = em_cells[names[m]][si];
        const auto q = quality(p, st.f, test);
        e.rms.push_back(q.rms);
        e.corr.push_back(q.corr);
        e.share.push_back(st.share);
        e.accuracy.push_back(label_accuracy(responsibilities(st, train.train), tracking, train.train_index));
        e.converged += st.converged ? 1 : 0;
        e.good += good_enough(p.em, st, train.test) ? 1 : 0;  // held out as the modeller has it, junk and all
        Approximator plain = a.prototypes[m];
        fit(plain, train.train, std::vector<double>(train.train.size(), 1.0));
        const auto pq = quality(p, plain, test);
        plain_cells[names[m]][si].rms.push_back(pq.rms);
        plain_cells[names[m]][si].corr.push_back(pq.corr);
      }
    }
    if (progress) {
      *progress << kName << ": junk " << 100 * p.junk_shares[si] << " %";
      for (const auto& n : names)
        *progress << "; " << n << " rms " << mean_sd(em_cells[n][si].rms).mean << " px, corr "
                  << mean_sd(em_cells[n][si].corr).mean;
      *progress << std::endl;
    }
  }
  nlohmann::json j;
  j["experiment"] = kName;
  j["seed"] = p.recording.seed;
  j["recordings"] = folds;
  j["folds_evaluated"] = tested;
  j["pair_hz"] = rec.frame_hz;
  j["samples_per_recording"] = p.recording.samples;
  j["robot_s"] = rec.robot_s;
  j["x"] = "r_sh_a, r_sh_b, r_sh_c, r_elbow potentiometer angles (rad)";
  j["y"] = "the tracked spot on the hand in " + p.recording.camera + "'s 128x128 image (px), head and eyes fixed";
  // The image spread of the clean data (the thesis': s.d. 36.3 px).
  j["image_sd_px"] = std::sqrt(0.5 * (variance(y_column(clean, 0)) + variance(y_column(clean, 1))));
  j["junk_shares"] = p.junk_shares;
  j["junk_realised"] = realised;
  j["memory_sigma_rad"] = sigmas;
  std::string best;
  double best_rms = 1e300;
  for (const auto& n : names) {
    nlohmann::json a;
    a["curves"]["em"] = curve(em_cells[n], true);
    a["curves"]["plain"] = curve(plain_cells[n], false);
    const auto r0 = mean_sd(em_cells[n][0].rms), c80 = mean_sd(em_cells[n][at80].corr);
    a["rms_px"] = r0.mean;
    a["rms_px_sd"] = r0.sd;
    a["corr_at_80"] = c80.mean;
    a["corr_at_80_sd"] = c80.sd;
    a["plain_rms_px"] = mean_sd(plain_cells[n][0].rms).mean;
    a["plain_corr_at_80"] = mean_sd(plain_cells[n][at80].corr).mean;
    if (r0.mean < best_rms) {
      best_rms = r0.mean;
      best = n;
    }
    j["approximators"][n] = a;
  }
  const auto& b = j["approximators"][best];
  j["best"] = {{"approximator", best}, {"rms_px", b["rms_px"]}, {"corr_at_80", b["corr_at_80"]}};
  j["goals"] = {{"rms_px_max", 5.0}, {"corr_at_80_min", 0.9},
                {"met", b["rms_px"].get<double>() <= 5.0 && b["corr_at_80"].get<double>() >= 0.9}};
  j["thesis"] = {{"memory", {{"rms_px", 21.3}, {"rms_px_sd", 2.7}, {"corr_at_0", 0.79}, {"corr_at_80", 0.19}}},
                 {"loose", {{"rms_px", 19.9}, {"rms_px_sd", 2.5}, {"corr_at_0", 0.82}, {"corr_at_80", 0.64}}},
                 {"image_sd_px", 36.3}};
  const std::string dir = out_dir + "/" + kName;
  std::filesystem::create_directories(dir);
  plot(dir + "/rms.svg", "Fig. 7-21: RMS error on the clean held-out recording", "RMS error (px)", j["approximators"],
       p.junk_shares, "rms_px");
  plot(dir + "/correlation.svg", "Fig. 7-22: correlation of the estimate with the held-out y", "correlation",
       j["approximators"], p.junk_shares, "corr");
  j["figures"] = {dir + "/rms.svg", dir + "/correlation.svg"};
  return j;
}

nlohmann::json transform_noise_experiment(const ExperimentContext& ctx) {
  auto j = run_transform_noise(transform_noise_params(ctx.fast, ctx.seed), ctx.out_dir, ctx.progress);
  j["fast"] = ctx.fast;
  return j;
}

void register_transform_experiments(ExperimentRegistry& reg) {
  reg.add(Experiment{kName,
                     "Figs. 7-21, 7-22: the eye-hand-arm transform learned through 0-90 % tracker junk, per approximator "
                     "(10-fold cross-validation on recordings from the simulated Cog)",
                     transform_noise_experiment});
  reg.add(Experiment{"reach",
                     "§5.3.5/§7.4: the arm-to-gaze transform learned without labels from babbling, then reaching to "
                     "where the eyes look (the ball at 20 places; baseline: labelled data)",
                     reach_experiment});
}

}  // namespace cog::pamet
