#include "pamet/kinematic_approximator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "pamet/kinematic_chain.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

using namespace chain;

namespace {

Matrix3d from_rotvec(const std::array<double, 3>& r) {
  const Vector3d v(r[0], r[1], r[2]);
  const double a = v.norm();
  return a > 0 ? rot(v / a, a) : Matrix3d::Identity();
}
std::array<double, 3> to_rotvec(const Matrix3d& m) {
  const Eigen::AngleAxisd aa(m);
  const Vector3d v = aa.axis() * aa.angle();
  return {v.x(), v.y(), v.z()};
}

Chain chain_of(const KinematicApprox& a) {
  Chain c;
  c.r_base = from_rotvec(a.base_rot);
  c.base = vec(a.base_pos);
  for (const auto& t : a.link) c.link.push_back(vec(t));
  c.offset = a.offset;
  c.focal = a.focal;
  c.prepare();
  return c;
}

void store(KinematicApprox& a, const Chain& c) {
  a.base_rot = to_rotvec(c.r_base);
  a.base_pos = {c.base.x(), c.base.y(), c.base.z()};
  a.link.clear();
  for (const auto& t : c.link) a.link.push_back({t.x(), t.y(), t.z()});
  a.offset = c.offset;
  a.focal = c.focal;
}

// A random start: a random base orientation, the base ahead at a random distance, random
// links that cannot reach back past the origin, zero offsets.
Chain random_start(const KinematicParams& p, Rng& rng) {
  Chain c;
  Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  q.normalize();
  c.r_base = q.toRotationMatrix();
  const double d = rng.uniform(p.distance_min, p.distance_max);
  if (p.output == KinematicOutput::kPixels) c.base = Vector3d(0, 0, d);
  if (p.output == KinematicOutput::kGaze || p.output == KinematicOutput::kGazeDistance) c.base = Vector3d(d, 0, 0);
  double reach = 0;
  for (std::size_t k = 0; k < p.axes.size(); ++k) {
    Vector3d dir(rng.normal(), rng.normal(), rng.normal());
    dir.normalize();
    c.link.push_back(dir * rng.uniform(p.link_min, p.link_max));
    reach += c.link.back().norm();
  }
  if (p.output != KinematicOutput::kPoint && reach > 0.9 * d)
    for (auto& t : c.link) t *= 0.9 * d / reach;
  c.offset.assign(p.axes.size(), 0.0);
  c.focal = p.focal_start_px;
  c.prepare();
  return c;
}

void require_query(const KinematicApprox& a, const std::vector<double>& x) {
  COG_REQUIRE(a.fitted, "kinematic approximator: asked to predict before it has data");
  COG_REQUIRE(x.size() == a.params.axes.size(),
              "kinematic approximator: expected " << a.params.axes.size() << " joint angles, got " << x.size());
  require_finite(x, "kinematic approximator joint angles");
}

}  // namespace

std::size_t output_dim(KinematicOutput o) {
  return o == KinematicOutput::kPoint || o == KinematicOutput::kGazeDistance ? 3 : 2;
}

void validate(const KinematicParams& p) {
  COG_REQUIRE(!p.axes.empty() && p.axes.size() <= 10, "kinematic approximator: needs 1..10 joint axes");
  for (const auto& u : p.axes) {
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    COG_REQUIRE(std::isfinite(n) && std::abs(n - 1) < 1e-6, "kinematic approximator: joint axes must be unit vectors");
  }
  COG_REQUIRE(static_cast<std::uint8_t>(p.output) <= 3, "kinematic approximator: unknown output kind");
  COG_REQUIRE(std::isfinite(p.cx) && std::isfinite(p.cy), "kinematic approximator: principal point must be finite");
  COG_REQUIRE(std::isfinite(p.focal_start_px) && p.focal_start_px > 0, "kinematic approximator: focal_start_px must be > 0");
  COG_REQUIRE(p.starts >= 1 && p.start_iterations >= 1 && p.iterations >= 1 && p.refit_iterations >= 1 &&
                  p.start_samples >= 10,
              "kinematic approximator: starts, iterations >= 1 and start_samples >= 10");
  COG_REQUIRE(std::isfinite(p.link_min) && p.link_min > 0 && std::isfinite(p.link_max) && p.link_max >= p.link_min,
              "kinematic approximator: link range must satisfy 0 < min <= max");
  COG_REQUIRE(std::isfinite(p.distance_min) && p.distance_min > 0 && std::isfinite(p.distance_max) &&
                  p.distance_max >= p.distance_min,
              "kinematic approximator: distance range must satisfy 0 < min <= max");
}

KinematicApprox make_kinematic_approx(const KinematicParams& p) {
  validate(p);
  KinematicApprox a;
  a.params = p;
  return a;
}

bool is_fitted(const KinematicApprox& a) { return a.fitted; }

void validate(const KinematicApprox& a) {
  validate(a.params);
  if (!a.fitted) return;
  const std::size_t n = a.params.axes.size();
  COG_REQUIRE(a.offset.size() == n && a.link.size() == n, "kinematic approximator: learned chain has the wrong length");
  require_finite(a.offset, "kinematic approximator offsets");
  for (const auto& t : a.link) require_finite({t.begin(), t.end()}, "kinematic approximator links");
  require_finite({a.base_rot.begin(), a.base_rot.end()}, "kinematic approximator base rotation");
  require_finite({a.base_pos.begin(), a.base_pos.end()}, "kinematic approximator base position");
  if (a.params.output == KinematicOutput::kPixels)
    COG_REQUIRE(std::isfinite(a.focal) && a.focal > 0, "kinematic approximator: focal length must be > 0");
}

void fit(KinematicApprox& a, const SampleSet& s, const std::vector<double>& w) {
  validate(a);
  validate(s, "kinematic approximator samples");
  validate_weights(s, w, "kinematic approximator");
  const KinematicParams& p = a.params;
  COG_REQUIRE(s.dx == p.axes.size() && s.dy == output_dim(p.output),
              "kinematic approximator: samples are " << s.dx << "→" << s.dy << ", the chain is " << p.axes.size() << "→"
                                                     << output_dim(p.output));
  const auto cs = trig_table(s);
  std::vector<std::size_t> all(s.size()), weighted;
  for (std::size_t i = 0; i < s.size(); ++i) {
    all[i] = i;
    if (w[i] > 0) weighted.push_back(i);
  }
  Chain best;
  // A warm start must see every sample (a round trip through the stored rotation vector
  // can move a point that sat at the edge of the view); if it cannot, start afresh.
  if (a.fitted) best = chain_of(a);
  const bool warm = a.fitted && std::isfinite(cost(p, best, s, cs, w, all, all));
  if (!warm) {
    // Each start is fitted on evenly spread weighted samples; the best on all samples wins.
    // Fitted seeing only the subsample, a start may hide other samples behind the camera;
    // if every start does, they are fitted again seeing all samples (slower, rarely needed).
    std::vector<std::size_t> sub;
    const std::size_t m = std::min(p.start_samples, weighted.size());
    for (std::size_t k = 0; k < m; ++k) sub.push_back(weighted[k * weighted.size() / m]);
    Rng rng(p.seed);
    std::vector<Chain> starts;
    for (int st = 0; st < p.starts; ++st) starts.push_back(random_start(p, rng));
    double best_e = std::numeric_limits<double>::infinity();
    for (const auto* visible : {&sub, &all}) {
      for (const Chain& start : starts) {
        Chain c = start;
        levenberg_marquardt(p, c, s, cs, w, sub, *visible, p.start_iterations);
        const double e = cost(p, c, s, cs, w, all, all);
        if (e < best_e) {
          best_e = e;
          best = std::move(c);
        }
      }
      if (std::isfinite(best_e)) break;
    }
    COG_REQUIRE(std::isfinite(best_e), "kinematic approximator: no start could see all the samples");
  }
  const double e = levenberg_marquardt(p, best, s, cs, w, all, all, warm ? p.refit_iterations : p.iterations);
  COG_REQUIRE(std::isfinite(e), "kinematic approximator: fit left the observable region");
  double sw = 0;
  for (double v : w) sw += v;
  KinematicApprox next = a;
  store(next, best);
  next.fitted = true;
  next.rms = std::sqrt(e / (sw * static_cast<double>(s.dy)));
  validate(next);
  a = std::move(next);
}

std::array<double, 3> chain_point(const KinematicApprox& a, const std::vector<double>& x) {
  require_query(a, x);
  const Vector3d p = forward_at(a.params, chain_of(a), x);
  return {p.x(), p.y(), p.z()};
}

std::vector<double> predict(const KinematicApprox& a, const std::vector<double>& x) {
  require_query(a, x);
  const Vector3d pt = forward_at(a.params, chain_of(a), x);
  std::vector<double> y(output_dim(a.params.output));
  observe(a.params, a.focal, pt, y.data(), nullptr, nullptr);
  return y;
}

std::vector<double> jacobian(const KinematicApprox& a, const std::vector<double>& x) {
  require_query(a, x);
  const std::size_t n = a.params.axes.size(), dy = output_dim(a.params.output);
  const Chain c = chain_of(a);
  std::vector<Vector3d> omega(n), origin(n);
  const Vector3d pt = forward_at(a.params, c, x, &omega, &origin);
  double y[3];
  Eigen::Matrix<double, 3, 3> dp;
  observe(a.params, a.focal, pt, y, &dp, nullptr);
  std::vector<double> jac(dy * n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vector3d col = dp * omega[k].cross(pt - origin[k]);
    for (std::size_t r = 0; r < dy; ++r) jac[r * n + k] = col(static_cast<Eigen::Index>(r));
  }
  return jac;
}

}  // namespace cog::pamet
