#include "meso/experiments.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "common/check.hpp"
#include "common/svg_plot.hpp"
#include "meso/cog_body.hpp"
#include "meso/jlimits.hpp"
#include "meso/msprings.hpp"
#include "meso/simple_coupling.hpp"

namespace cog::meso {
namespace {

MspringsParams one_muscle_params(const FatigueParams& f) {
  MspringsParams p;
  p.skeleton = std::make_shared<SimpleCoupling>(Eigen::MatrixXd::Ones(1, 1), Eigen::VectorXd::Zero(1));
  p.muscle_names = {"El"};
  p.damping = Eigen::VectorXd::Constant(1, 0.3);
  p.max_damping = Eigen::VectorXd::Constant(1, 3.0);
  p.max_stiffness = Eigen::VectorXd::Constant(1, 30.0);
  p.max_velocity = Eigen::VectorXd::Constant(1, 10.0);
  p.max_bias = Eigen::VectorXd::Constant(1, 10.0);
  p.torque_limit = Eigen::VectorXd::Constant(1, 10.0);
  p.fatigue = f;
  return p;
}

MaskedCommand one_command(double t, double v, double k) {
  MaskedCommand c;
  c.t = t;
  c.mask = 1;
  c.velocity = Eigen::VectorXd::Constant(1, v);
  c.stiffness = Eigen::VectorXd::Constant(1, k);
  return c;
}

SvgSeries series(std::string label, std::string color) {
  SvgSeries s;
  s.label = std::move(label);
  s.color = std::move(color);
  return s;
}

}  // namespace

// ---- fatigue -------------------------------------------------------------------------

nlohmann::json FatigueResult::to_json() const {
  return {{"exhaustion_s", exhaustion_s},   {"recovery_s", recovery_s},   {"t_hold", t_hold},
          {"t_short_empty", t_short_empty}, {"t_exhausted", t_exhausted}, {"t_relax", t_relax},
          {"t_recovered", t_recovered},     {"p_avail", p_avail},         {"max_power_light", max_power_light},
          {"power_hold", power_hold},       {"light_unaffected", light_unaffected}};
}

FatigueResult fatigue_experiment(const std::string& svg_path, const FatigueExperimentConfig& cfg) {
  validate(cfg.fatigue);
  COG_REQUIRE(cfg.dt > 0 && cfg.dt <= 0.01 && cfg.sample_s >= cfg.dt && cfg.light_s > 0 && cfg.raise_s > 0 &&
                  cfg.hold_stiffness > 0 && cfg.light_stiffness >= 0,
              "fatigue experiment: bad configuration");
  const MspringsParams p = one_muscle_params(cfg.fatigue);
  ForearmState arm{0.0, 0.0};
  MspringsState s = msprings_init(p, Eigen::VectorXd::Constant(1, arm.theta));
  FatigueResult r;
  r.p_avail = cfg.fatigue.p_avail;
  r.t_hold = cfg.light_s;
  // Set point that balances gravity at 90° with the hold stiffness.
  const double target = M_PI / 2 - forearm_gravity_torque(cfg.arm, M_PI / 2) / cfg.hold_stiffness;
  double raise_v = 0;
  const int cmd_every = std::max(1, static_cast<int>(std::lround(0.02 / cfg.dt)));      // 50 Hz
  const int sample_every = std::max(1, static_cast<int>(std::lround(cfg.sample_s / cfg.dt)));
  const double t_end_max = cfg.light_s + cfg.max_hold_s + cfg.max_recovery_s;
  Eigen::VectorXd th(1), thd(1);
  for (long i = 1;; ++i) {
    const double t = i * cfg.dt;
    if (t > t_end_max) break;
    const bool commanding = r.t_relax < 0;
    if (commanding && i % cmd_every == 0) {
      double v = 0, k = cfg.light_stiffness;
      if (t >= cfg.light_s) {
        if (raise_v == 0) raise_v = (target - s.l0[0]) / cfg.raise_s;
        v = t < cfg.light_s + cfg.raise_s ? raise_v : 0.0;
        k = cfg.hold_stiffness;
      }
      COG_CHECK(msprings_command(p, s, one_command(t, v, k)), s.last_rejection);
    }
    th[0] = arm.theta;
    thd[0] = arm.theta_dot;
    const double tau = msprings_step(p, s, th, thd, t, cfg.dt)[0];
    forearm_step(cfg.arm, arm, tau, cfg.dt);
    const FatigueState& st = s.stores[0];
    if (t < cfg.light_s) {
      r.max_power_light = std::max(r.max_power_light, s.power[0]);
      r.light_unaffected = st.s_s == cfg.fatigue.s_s0 && st.s_l == cfg.fatigue.s_l0;
    }
    if (r.power_hold == 0 && t >= cfg.light_s + 1.0) r.power_hold = s.power[0];
    if (t >= cfg.light_s && r.t_short_empty < 0 && st.s_s <= 0) r.t_short_empty = t;
    if (t >= cfg.light_s && r.t_exhausted < 0 && st.s_l <= 0) r.t_exhausted = t;
    if (commanding && ((r.t_exhausted >= 0 && t >= r.t_exhausted + cfg.after_exhaustion_s) ||
                       t >= cfg.light_s + cfg.max_hold_s))
      r.t_relax = t;
    const bool full = st.s_s >= cfg.fatigue.s_s0 && st.s_l >= cfg.fatigue.s_l0;
    if (i % sample_every == 0 || (r.t_relax >= 0 && full))
      r.trace.push_back({t, arm.theta, st.s_s, st.s_l, s.discomfort[0], s.efficiency[0], s.force_required[0],
                         s.force[0], s.power[0]});
    if (r.t_relax >= 0 && t > r.t_relax && full) {
      r.t_recovered = t;
      break;
    }
  }
  if (r.t_exhausted >= 0) r.exhaustion_s = r.t_exhausted - r.t_hold;
  if (r.t_recovered >= 0) r.recovery_s = r.t_recovered - r.t_relax;

  if (!svg_path.empty()) {
    SvgChart chart("Virtual muscle fatigue holding the forearm at 90 deg (Figure 3-11)", "robot time (s)",
                   "fraction of full scale");
    double fmax = 1e-9, pmax = 1e-9;
    for (const auto& x : r.trace) {
      fmax = std::max(fmax, std::abs(x.force_required));
      pmax = std::max(pmax, x.power);
    }
    auto sd = series("discomfort", "#d62728"), se = series("efficiency", "#2ca02c"),
         ss = series("S_S / S_S0", "#9467bd"), sl = series("S_L / S_L0", "#1f77b4"),
         fr = series("F required / max", "#7f7f7f"), fp = series("F produced / max", "#ff7f0e"),
         pw = series("P required / max", "#8c564b"), an = series("elbow angle / 90 deg", "#17becf");
    for (const auto& x : r.trace) {
      sd.points.emplace_back(x.t, x.discomfort);
      se.points.emplace_back(x.t, x.efficiency);
      ss.points.emplace_back(x.t, x.s_s / cfg.fatigue.s_s0);
      sl.points.emplace_back(x.t, x.s_l / cfg.fatigue.s_l0);
      fr.points.emplace_back(x.t, std::abs(x.force_required) / fmax);
      fp.points.emplace_back(x.t, std::abs(x.force) / fmax);
      pw.points.emplace_back(x.t, x.power / pmax);
      an.points.emplace_back(x.t, x.theta / (M_PI / 2));
    }
    for (auto* x : {&sd, &se, &ss, &sl, &fr, &fp, &pw, &an}) chart.add(*x);
    chart.marker(0.0, "a");
    chart.marker(r.t_hold, "b");
    if (r.t_short_empty >= 0) chart.marker(r.t_short_empty, "c");
    if (r.t_exhausted >= 0) chart.marker(r.t_exhausted, "exhausted");
    if (r.t_relax >= 0) chart.marker(r.t_relax, "d");
    if (r.t_recovered >= 0) chart.marker(r.t_recovered, "recovered");
    chart.write(svg_path, 960, 480);
  }
  return r;
}

// ---- joint pain ----------------------------------------------------------------------

nlohmann::json JointPainResult::to_json() const {
  return {{"learned_low", learned_low},
          {"learned_high", learned_high},
          {"pain_low_boundary", pain_low_boundary},
          {"pain_high_boundary", pain_high_boundary},
          {"pain_at_low", pain_at_low},
          {"pain_at_high", pain_at_high},
          {"pain_at_middle", pain_at_middle},
          {"pain_half_band", pain_half_band},
          {"decayed_low", decayed_low},
          {"decayed_high", decayed_high},
          {"restored_high", restored_high},
          {"blob_roundtrip", blob_roundtrip}};
}

JointPainResult joint_pain_experiment(const std::string& svg_path) {
  const JlimitsParams p = jlimits_params(1);
  JlimitsState s = jlimits_init(p);
  const auto range = cog_joint_ranges()[cog_joint("r_elbow")];
  const double mid = 0.5 * (range[0] + range[1]), half = 0.5 * (range[1] - range[0]);
  Eigen::VectorXd th(1);
  // Exercise: a slow full-range swing (period 4 s) observed at 50 Hz for 8 s.
  for (int i = 0; i <= 400; ++i) {
    th[0] = mid - half * std::cos(2 * M_PI * (i * 0.02) / 4.0);
    jlimits_update(p, s, th, i == 0 ? 0.0 : 0.02);
  }
  JointPainResult r;
  r.learned_low = s.lo[0];
  r.learned_high = s.hi[0];
  r.pain_low_boundary = pain_boundary_low(p, s, 0);
  r.pain_high_boundary = pain_boundary_high(p, s, 0);
  r.pain_at_low = joint_pain(p, s, 0, s.lo[0]);
  r.pain_at_high = joint_pain(p, s, 0, s.hi[0]);
  r.pain_at_middle = joint_pain(p, s, 0, 0.5 * (s.lo[0] + s.hi[0]));
  r.pain_half_band = joint_pain(p, s, 0, 0.5 * (r.pain_high_boundary + s.hi[0]));
  for (int i = 0; i <= 260; ++i) {
    const double x = s.lo[0] + (s.hi[0] - s.lo[0]) * i / 260.0;
    r.curve.emplace_back(x, joint_pain(p, s, 0, x));
  }
  const std::string blob = jlimits_save(s);
  JlimitsState back = jlimits_init(p);
  jlimits_load(p, back, blob);
  r.blob_roundtrip = back.lo == s.lo && back.hi == s.hi && back.known == s.known;
  const JlimitsState learned = s;
  // Two robot-hours of small motions (±0.2 rad) around the middle, observed at 1 Hz.
  for (int i = 1; i <= 7200; ++i) {
    th[0] = mid + 0.2 * std::sin(0.01 * i);
    jlimits_update(p, s, th, 1.0);
  }
  r.decayed_low = s.lo[0];
  r.decayed_high = s.hi[0];
  std::vector<std::pair<double, double>> decayed;
  for (int i = 0; i <= 260; ++i) {
    const double x = learned.lo[0] + (learned.hi[0] - learned.lo[0]) * i / 260.0;
    decayed.emplace_back(x, joint_pain(p, s, 0, x));
  }
  th[0] = range[1];
  jlimits_update(p, s, th, 0.02);
  r.restored_high = s.hi[0];

  if (!svg_path.empty()) {
    SvgChart chart("Joint pain through the range of r_elbow (Figure 3-10)", "elbow angle (rad)", "pain (unitless, 0 = none)");
    auto a = series("learned limits", "#d62728");
    a.points = r.curve;
    auto b = series("after 2 h without stretching", "#1f77b4");
    b.points = decayed;
    chart.add(a).add(b);
    chart.marker(r.learned_low, "L1").marker(r.pain_low_boundary, "L0");
    chart.marker(r.pain_high_boundary, "H0").marker(r.learned_high, "H1");
    chart.write(svg_path);
  }
  return r;
}

// ---- coupling ------------------------------------------------------------------------

nlohmann::json CouplingResult::to_json() const {
  return {{"complex_reverses", complex_reverses}, {"simple_reverses", simple_reverses},
          {"reversal_angle_rad", reversal_angle_rad}, {"force", force},
          {"samples", elbow.size()}};
}

CouplingResult coupling_experiment(const std::string& svg_path, int samples) {
  COG_REQUIRE(samples >= 2, "coupling experiment: need at least 2 samples");
  const auto simple = cog_simple_coupling();
  const auto complex = cog_complex_coupling();
  const int bi = cog_muscle("Biceps"), el = cog_joint("r_elbow");
  const auto range = cog_joint_ranges()[el];
  CouplingResult r;
  r.force = -1.0;  // the spring pulling the muscle shorter
  Eigen::VectorXd f = Eigen::VectorXd::Zero(kCogMuscles), l;
  f[bi] = r.force;
  Eigen::MatrixXd R;
  for (int i = 0; i < samples; ++i) {
    Eigen::VectorXd th = Eigen::VectorXd::Zero(kCogJoints);
    th[el] = range[0] + (range[1] - range[0]) * i / (samples - 1.0);
    r.elbow.push_back(th[el]);
    simple->evaluate(th, l, R);
    r.tau_simple.push_back(joint_torques(R, f)[el]);
    complex->evaluate(th, l, R);
    r.tau_complex.push_back(joint_torques(R, f)[el]);
  }
  auto first_sign_change = [&](const std::vector<double>& y) {
    for (std::size_t i = 1; i < y.size(); ++i)
      if ((y[i - 1] < 0) != (y[i] < 0) && y[i - 1] != 0)
        return r.elbow[i - 1] + (r.elbow[i] - r.elbow[i - 1]) * y[i - 1] / (y[i - 1] - y[i]);
    return -1.0;
  };
  r.reversal_angle_rad = first_sign_change(r.tau_complex);
  r.complex_reverses = r.reversal_angle_rad >= 0;
  r.simple_reverses = first_sign_change(r.tau_simple) >= 0;

  if (!svg_path.empty()) {
    SvgChart chart("Elbow torque of the two-joint Biceps at constant force (Figure 3-7)", "elbow angle (rad)",
                   "elbow torque (N m)");
    auto a = series("simple coupling", "#1f77b4"), b = series("complex coupling", "#d62728");
    for (int i = 0; i < samples; ++i) {
      a.points.emplace_back(r.elbow[i], r.tau_simple[i]);
      b.points.emplace_back(r.elbow[i], r.tau_complex[i]);
    }
    auto zero = series("zero", "#7f7f7f");
    zero.points = {{range[0], 0.0}, {range[1], 0.0}};
    chart.add(a).add(b).add(zero);
    if (r.complex_reverses) chart.marker(r.reversal_angle_rad, "torque reverses");
    chart.write(svg_path);
  }
  return r;
}

// ---- stiffness -----------------------------------------------------------------------

namespace {

struct PlanarArm {
  Eigen::Matrix2d jacobian;  // d(x, z)/d(θ_sh, θ_el)
  Eigen::Vector2d elbow, hand;
  Eigen::Matrix<double, 3, 2> radii;  // rows ShA, El, Biceps; columns r_sh_a, r_elbow
};

PlanarArm planar_arm(double sh, double el) {
  const double l1 = kCogUpperArmM, l2 = kCogForearmM + kCogHandM;
  PlanarArm a;
  a.elbow = Eigen::Vector2d(l1 * std::sin(sh), -l1 * std::cos(sh));
  a.hand = a.elbow + Eigen::Vector2d(l2 * std::sin(sh + el), -l2 * std::cos(sh + el));
  a.jacobian << l1 * std::cos(sh) + l2 * std::cos(sh + el), l2 * std::cos(sh + el),
      l1 * std::sin(sh) + l2 * std::sin(sh + el), l2 * std::sin(sh + el);
  Eigen::VectorXd th = Eigen::VectorXd::Zero(kCogJoints), l;
  th[cog_joint("r_sh_a")] = sh;
  th[cog_joint("r_elbow")] = el;
  Eigen::MatrixXd R;
  cog_simple_coupling()->evaluate(th, l, R);
  const int rows[3] = {cog_muscle("ShA"), cog_muscle("El"), cog_muscle("Biceps")};
  for (int m = 0; m < 3; ++m) {
    a.radii(m, 0) = R(rows[m], cog_joint("r_sh_a"));
    a.radii(m, 1) = R(rows[m], cog_joint("r_elbow"));
  }
  return a;
}

// Endpoint stiffness K_x = J^-T (Σ k_m r_m r_mᵀ) J^-1 for muscle stiffnesses k.
Eigen::Matrix2d endpoint_stiffness(const PlanarArm& a, const Eigen::Vector3d& k) {
  Eigen::Matrix2d kj = Eigen::Matrix2d::Zero();
  for (int m = 0; m < 3; ++m) kj += k[m] * a.radii.row(m).transpose() * a.radii.row(m);
  const Eigen::Matrix2d jinv = a.jacobian.inverse();
  return jinv.transpose() * kj * jinv;
}

StiffnessEllipse ellipse_of(const Eigen::Matrix2d& kx) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (kx + kx.transpose()));
  StiffnessEllipse e;
  e.minor = es.eigenvalues()[0];
  e.major = es.eigenvalues()[1];
  e.angle_rad = std::atan2(es.eigenvectors()(1, 1), es.eigenvectors()(0, 1));
  return e;
}

double anisotropy(const StiffnessEllipse& e) {
  return e.minor > 1e-12 ? e.major / e.minor : std::numeric_limits<double>::infinity();
}

struct Tuned {
  Eigen::Vector3d k;
  double aniso;
  bool exact;
};

// Best monoarticulate ratio k_el/k_sh on a log grid; the largest stiffness is 20 N·m/rad.
Tuned tune_mono(const PlanarArm& a) {
  Tuned best{Eigen::Vector3d(20, 20, 0), std::numeric_limits<double>::infinity(), false};
  for (int i = 0; i <= 6000; ++i) {
    const double ratio = std::pow(10.0, -3.0 + i / 1000.0);
    const Eigen::Vector3d k = ratio <= 1 ? Eigen::Vector3d(20, 20 * ratio, 0) : Eigen::Vector3d(20 / ratio, 20, 0);
    const double an = anisotropy(ellipse_of(endpoint_stiffness(a, k)));
    if (an < best.aniso) best = {k, an, false};
  }
  return best;
}

// With the Biceps: solve Σ k_m r_m r_mᵀ = c·JᵀJ (isotropic K_x) exactly if the solution
// is non-negative, otherwise search the two ratios on a grid.
Tuned tune_poly(const PlanarArm& a) {
  const Eigen::Matrix2d t = a.jacobian.transpose() * a.jacobian;
  const auto& r = a.radii;
  Tuned out{Eigen::Vector3d::Zero(), std::numeric_limits<double>::infinity(), false};
  if (std::abs(r(2, 0) * r(2, 1)) > 1e-12 && std::abs(r(0, 0)) > 1e-12 && std::abs(r(1, 1)) > 1e-12 &&
      r(0, 1) == 0 && r(1, 0) == 0) {
    const double kb = t(0, 1) / (r(2, 0) * r(2, 1));
    const double ks = (t(0, 0) - kb * r(2, 0) * r(2, 0)) / (r(0, 0) * r(0, 0));
    const double ke = (t(1, 1) - kb * r(2, 1) * r(2, 1)) / (r(1, 1) * r(1, 1));
    if (kb >= 0 && ks >= 0 && ke >= 0) {
      Eigen::Vector3d k(ks, ke, kb);
      k *= 20.0 / k.maxCoeff();
      out = {k, anisotropy(ellipse_of(endpoint_stiffness(a, k))), true};
      return out;
    }
  }
  for (int i = 0; i <= 300; ++i)
    for (int j = 0; j <= 300; ++j) {
      const Eigen::Vector3d k(20.0, 20.0 * std::pow(10.0, -3.0 + i / 50.0), 20.0 * std::pow(10.0, -3.0 + j / 50.0));
      const double an = anisotropy(ellipse_of(endpoint_stiffness(a, k)));
      if (an < out.aniso) out = {k, an, false};
    }
  out.k *= 20.0 / out.k.maxCoeff();
  return out;
}

}  // namespace

nlohmann::json StiffnessResult::to_json() const {
  auto ell = [](const StiffnessEllipse& e) {
    return nlohmann::json{{"major", e.major}, {"minor", e.minor}, {"angle_rad", e.angle_rad}};
  };
  return {{"anisotropy_mono", anisotropy_mono},
          {"anisotropy_poly", anisotropy_poly},
          {"poly_exact", poly_exact},
          {"shoulder", shoulder},
          {"elbow", elbow},
          {"k_mono", {{"ShA", k_sh_mono}, {"El", k_el_mono}}},
          {"k_poly", {{"ShA", k_sh_poly}, {"El", k_el_poly}, {"Biceps", k_bi_poly}}},
          {"ellipse_mono", ell(mono)},
          {"ellipse_poly", ell(poly)}};
}

StiffnessResult stiffness_experiment(const std::string& svg_path, double shoulder, double elbow) {
  COG_REQUIRE(std::isfinite(shoulder) && std::isfinite(elbow), "stiffness experiment: posture must be finite");
  const double l1 = kCogUpperArmM, l2 = kCogForearmM + kCogHandM;
  const PlanarArm a = planar_arm(shoulder, elbow);
  COG_REQUIRE(std::abs(a.jacobian.determinant()) > 1e-3 * l1 * l2,
              "stiffness experiment: posture is singular (arm straight)");
  const Tuned mono = tune_mono(a), poly = tune_poly(a);
  StiffnessResult r;
  r.shoulder = shoulder;
  r.elbow = elbow;
  r.mono = ellipse_of(endpoint_stiffness(a, mono.k));
  r.poly = ellipse_of(endpoint_stiffness(a, poly.k));
  r.anisotropy_mono = anisotropy(r.mono);
  r.anisotropy_poly = anisotropy(r.poly);
  r.poly_exact = poly.exact;
  r.k_sh_mono = mono.k[0];
  r.k_el_mono = mono.k[1];
  r.k_sh_poly = poly.k[0];
  r.k_el_poly = poly.k[1];
  r.k_bi_poly = poly.k[2];

  if (!svg_path.empty()) {
    SvgChart chart("Endpoint stiffness of the right arm, sagittal plane (section 3.1)", "forward x (m)", "up z (m)");
    chart.equal_aspect(true);
    // The same muscle stiffnesses at two more postures show how the ellipse turns.
    const double postures[3][2] = {{shoulder, elbow}, {shoulder + 0.4, elbow - 0.4}, {shoulder - 0.3, elbow + 0.5}};
    for (int i = 0; i < 3; ++i) {
      const PlanarArm b = planar_arm(postures[i][0], postures[i][1]);
      auto arm = series(i == 0 ? "arm" : "", "#444444");
      arm.points = {{0.0, 0.0}, {b.elbow.x(), b.elbow.y()}, {b.hand.x(), b.hand.y()}};
      chart.add(arm);
      const StiffnessEllipse em = ellipse_of(endpoint_stiffness(b, mono.k));
      const StiffnessEllipse ep = ellipse_of(endpoint_stiffness(b, poly.k));
      // Axes drawn proportional to stiffness, scaled so their geometric mean is 4 cm.
      for (const auto& [e, color, label] : {std::tuple{em, "#1f77b4", "ShA + El"},
                                            std::tuple{ep, "#d62728", "ShA + El + Biceps"}}) {
        if (e.minor <= 0) continue;
        const double s = 0.04 / std::sqrt(e.major * e.minor);
        SvgEllipse el;
        el.cx = b.hand.x();
        el.cy = b.hand.y();
        el.rx = e.major * s;
        el.ry = e.minor * s;
        el.angle_rad = e.angle_rad;
        el.color = color;
        el.label = i == 0 ? label : "";
        chart.add(el);
      }
    }
    chart.write(svg_path, 720, 720);
  }
  return r;
}

std::vector<std::string> experiment_names() { return {"fatigue", "joint-pain", "coupling", "stiffness"}; }

nlohmann::json run_experiment(const std::string& name, const std::string& svg_path) {
  if (name == "fatigue") return fatigue_experiment(svg_path).to_json();
  if (name == "joint-pain") return joint_pain_experiment(svg_path).to_json();
  if (name == "coupling") return coupling_experiment(svg_path).to_json();
  if (name == "stiffness") return stiffness_experiment(svg_path).to_json();
  COG_REQUIRE(false, "unknown meso experiment '" << name << "' (known: fatigue, joint-pain, coupling, stiffness)");
  return {};
}

}  // namespace cog::meso

#include "common/experiment.hpp"

namespace cog {

void register_meso_experiments(ExperimentRegistry& reg) {
  const std::pair<const char*, const char*> items[] = {
      {"fatigue", "Figure 3-11: a muscle holds the elbow at 90 degrees until exhausted, then recovers"},
      {"joint-pain", "Figure 3-10: learned joint limits and the pain band near each"},
      {"coupling", "Figure 3-7: torque of a two-joint muscle over the elbow's range, simple vs complex model"},
      {"stiffness", "Section 3.1: endpoint stiffness ellipses with and without the two-joint muscle"},
  };
  for (const auto& [name, desc] : items) {
    const std::string n = name;
    reg.add(Experiment{n, desc, [n](const ExperimentContext& ctx) {
                         const std::string svg = ctx.out_dir + "/" + n + "/" + n + ".svg";
                         auto j = meso::run_experiment(n, svg);
                         j["figure"] = svg;
                         return j;
                       }});
  }
}

}  // namespace cog
