#include "pamet/kinematic_approximator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/check.hpp"
#include "common/rng.hpp"
#include "pamet/stats.hpp"

namespace cog::pamet {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d rot(const Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }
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
Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
Matrix3d skew(const Vector3d& v) {
  Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// The chain in working form.
struct Chain {
  Matrix3d r_base = Matrix3d::Identity();
  Vector3d base = Vector3d::Zero();
  std::vector<Vector3d> link;
  std::vector<double> offset;
  double focal = 0;
  std::vector<double> offset_cs;  // cos φ_k, sin φ_k (kept by prepare())
  void prepare() {
    offset_cs.resize(2 * offset.size());
    for (std::size_t k = 0; k < offset.size(); ++k) {
      offset_cs[2 * k] = std::cos(offset[k]);
      offset_cs[2 * k + 1] = std::sin(offset[k]);
    }
  }
};

// cos x_k, sin x_k of each sample's joint angles (2n per sample), computed once per fit.
std::vector<double> trig_table(const SampleSet& s) {
  std::vector<double> cs(2 * s.x.size());
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    cs[2 * i] = std::cos(s.x[i]);
    cs[2 * i + 1] = std::sin(s.x[i]);
  }
  return cs;
}

// Rodrigues: the rotation by the angle of cosine c and sine s about the unit axis u.
Matrix3d rodrigues(const Vector3d& u, double c, double s) {
  return c * Matrix3d::Identity() + s * skew(u) + (1 - c) * u * u.transpose();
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

// Forward kinematics at joint angles given by their cosines and sines (cs: 2n values);
// if given, also each joint's world axis ω_k, position o_k and the frame G_k it turns.
Vector3d forward(const KinematicParams& p, const Chain& c, const double* cs, std::vector<Vector3d>* omega = nullptr,
                 std::vector<Vector3d>* origin = nullptr, std::vector<Matrix3d>* frame = nullptr) {
  Matrix3d g = c.r_base;
  Vector3d pos = c.base;
  for (std::size_t k = 0; k < p.axes.size(); ++k) {
    const Vector3d u = vec(p.axes[k]);
    if (omega) (*omega)[k] = g * u;
    if (origin) (*origin)[k] = pos;
    // cos and sin of x_k + φ_k by the angle-sum rules.
    const double cx = cs[2 * k], sx = cs[2 * k + 1], cp = c.offset_cs[2 * k], sp = c.offset_cs[2 * k + 1];
    g = g * rodrigues(u, cx * cp - sx * sp, sx * cp + cx * sp);
    if (frame) (*frame)[k] = g;
    pos += g * c.link[k];
  }
  return pos;
}

// The same at joint angles x.
Vector3d forward_at(const KinematicParams& p, const Chain& c, const std::vector<double>& x,
                    std::vector<Vector3d>* omega = nullptr, std::vector<Vector3d>* origin = nullptr) {
  SampleSet one;
  one.dx = x.size();
  one.x = x;
  const auto cs = trig_table(one);
  return forward(p, c, cs.data(), omega, origin);
}

// Whether the observation of p is defined (in front of the camera, off the gaze pole).
bool observable(KinematicOutput o, const Vector3d& p) {
  if (o == KinematicOutput::kPixels) return p.z() > 1e-6;
  if (o == KinematicOutput::kGaze) return std::hypot(p.x(), p.y()) > 1e-9;
  return true;
}

// y = h(p); optionally ∂y/∂p (dy × 3) and ∂y/∂f (pixels).
void observe(const KinematicParams& prm, double focal, const Vector3d& p, double* y, Eigen::Matrix<double, 3, 3>* dp,
             double* df) {
  switch (prm.output) {
    case KinematicOutput::kPixels: {
      const double z = std::max(p.z(), 1e-9);
      y[0] = prm.cx + focal * p.x() / z;
      y[1] = prm.cy + focal * p.y() / z;
      if (dp) {
        dp->setZero();
        (*dp)(0, 0) = focal / z;
        (*dp)(0, 2) = -focal * p.x() / (z * z);
        (*dp)(1, 1) = focal / z;
        (*dp)(1, 2) = -focal * p.y() / (z * z);
      }
      if (df) {
        df[0] = p.x() / z;
        df[1] = p.y() / z;
      }
      return;
    }
    case KinematicOutput::kGaze: {
      const double r2 = std::max(p.x() * p.x() + p.y() * p.y(), 1e-18), r = std::sqrt(r2);
      const double q2 = r2 + p.z() * p.z();
      y[0] = std::atan2(p.y(), p.x());
      y[1] = std::atan2(p.z(), r);
      if (dp) {
        dp->setZero();
        (*dp)(0, 0) = -p.y() / r2;
        (*dp)(0, 1) = p.x() / r2;
        (*dp)(1, 0) = -p.z() * p.x() / (r * q2);
        (*dp)(1, 1) = -p.z() * p.y() / (r * q2);
        (*dp)(1, 2) = r / q2;
      }
      return;
    }
    case KinematicOutput::kPoint:
      for (int k = 0; k < 3; ++k) y[k] = p(k);
      if (dp) *dp = Matrix3d::Identity();
      return;
  }
}

std::size_t n_params(const KinematicParams& p) {
  return 6 + 4 * p.axes.size() + (p.output == KinematicOutput::kPixels ? 1 : 0);
}

// Weighted squared error over the samples idx; +inf where an observation is undefined,
// there or at any sample of `visible` (so that no accepted step, fitted on a subsample or
// weighting a sample 0, hides a sample behind the camera).
double cost(const KinematicParams& p, const Chain& c, const SampleSet& s, const std::vector<double>& cs,
            const std::vector<double>& w, const std::vector<std::size_t>& idx, const std::vector<std::size_t>& visible) {
  const auto point = [&](std::size_t i) { return forward(p, c, cs.data() + 2 * i * s.dx); };
  if (&visible != &idx)
    for (std::size_t i : visible)
      if (!observable(p.output, point(i))) return std::numeric_limits<double>::infinity();
  double e = 0;
  double y[3];
  for (std::size_t i : idx) {
    const Vector3d pt = point(i);
    if (!observable(p.output, pt)) return std::numeric_limits<double>::infinity();
    if (w[i] <= 0) continue;
    observe(p, c.focal, pt, y, nullptr, nullptr);
    for (std::size_t j = 0; j < s.dy; ++j) e += w[i] * (s.y_row(i)[j] - y[j]) * (s.y_row(i)[j] - y[j]);
  }
  return e;
}

// Gauss-Newton normal equations H = Σ w JᵀJ, g = Σ w Jᵀr at c (J = ∂ŷ/∂params, r = y − ŷ),
// from all rows √w·J stacked into one matrix (one matrix product instead of N small ones).
void normal_equations(const KinematicParams& p, const Chain& c, const SampleSet& s, const std::vector<double>& cs,
                      const std::vector<double>& w, const std::vector<std::size_t>& idx, Eigen::MatrixXd& h,
                      Eigen::VectorXd& g) {
  const auto n = p.axes.size();
  const auto np = static_cast<Eigen::Index>(n_params(p)), dy = static_cast<Eigen::Index>(s.dy);
  std::size_t rows = 0;
  for (std::size_t i : idx) rows += w[i] > 0 ? s.dy : 0;
  Eigen::MatrixXd jall(static_cast<Eigen::Index>(rows), np);
  Eigen::VectorXd rall(static_cast<Eigen::Index>(rows));
  std::vector<Vector3d> omega(n), origin(n);
  std::vector<Matrix3d> frame(n);
  Eigen::Matrix<double, 3, 3> dp;
  double y[3], df[3] = {0, 0, 0};
  Eigen::Index row = 0;
  for (std::size_t i : idx) {
    if (w[i] <= 0) continue;
    const double sw = std::sqrt(w[i]);
    const Vector3d pt = forward(p, c, cs.data() + 2 * i * s.dx, &omega, &origin, &frame);
    observe(p, c.focal, pt, y, &dp, df);
    auto j = jall.middleRows(row, dy);
    const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 3, 3> dpy = sw * dp.topRows(dy);
    j.leftCols<3>() = dpy * (-skew(pt - c.base));
    j.middleCols<3>(3) = dpy;
    for (std::size_t k = 0; k < n; ++k) {
      j.middleCols<3>(static_cast<Eigen::Index>(6 + 3 * k)) = dpy * frame[k];
      j.col(static_cast<Eigen::Index>(6 + 3 * n + k)) = dpy * omega[k].cross(pt - origin[k]);
    }
    for (Eigen::Index q = 0; q < dy; ++q) {
      if (p.output == KinematicOutput::kPixels) j(q, np - 1) = sw * df[q];
      rall(row + q) = sw * (s.y_row(i)[q] - y[q]);
    }
    row += dy;
  }
  h.setZero(np, np);
  h.selfadjointView<Eigen::Lower>().rankUpdate(jall.transpose());
  h = h.selfadjointView<Eigen::Lower>();
  g = jall.transpose() * rall;
}

Chain apply(const KinematicParams& p, const Chain& c, const Eigen::VectorXd& d) {
  const std::size_t n = p.axes.size();
  Chain out = c;
  const Vector3d dr = d.head<3>();
  const double a = dr.norm();
  if (a > 0) out.r_base = rot(dr / a, a) * c.r_base;
  out.base += d.segment<3>(3);
  for (std::size_t k = 0; k < n; ++k) {
    out.link[k] += d.segment<3>(static_cast<Eigen::Index>(6 + 3 * k));
    out.offset[k] += d(static_cast<Eigen::Index>(6 + 3 * n + k));
  }
  if (p.output == KinematicOutput::kPixels) out.focal += d(d.size() - 1);
  out.prepare();
  return out;
}

// Levenberg-Marquardt (Marquardt's diagonal scaling) from c; returns the final cost.
double levenberg_marquardt(const KinematicParams& p, Chain& c, const SampleSet& s, const std::vector<double>& cs,
                           const std::vector<double>& w, const std::vector<std::size_t>& idx,
                           const std::vector<std::size_t>& visible, int iterations) {
  double e = cost(p, c, s, cs, w, idx, visible), mu = 1e-3;
  Eigen::MatrixXd h;
  Eigen::VectorXd g;
  for (int it = 0; it < iterations && std::isfinite(e) && e > 0; ++it) {
    normal_equations(p, c, s, cs, w, idx, h, g);
    Eigen::VectorXd dgn = h.diagonal();
    const double floor = std::max(1e-12, 1e-9 * dgn.maxCoeff());
    for (Eigen::Index k = 0; k < dgn.size(); ++k) dgn(k) = std::max(dgn(k), floor);
    bool accepted = false;
    double e_new = e;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      Eigen::MatrixXd a = h;
      a.diagonal() += mu * dgn;
      const Eigen::VectorXd d = a.ldlt().solve(g);
      if (!d.allFinite()) { mu *= 4; continue; }
      Chain cand = apply(p, c, d);
      if (p.output == KinematicOutput::kPixels && !(cand.focal > 0)) { mu *= 4; continue; }
      e_new = cost(p, cand, s, cs, w, idx, visible);
      if (e_new < e) {
        c = std::move(cand);
        accepted = true;
        mu = std::max(mu / 3, 1e-12);
      } else {
        mu *= 4;
      }
    }
    if (!accepted) break;
    const double gain = e - e_new;
    e = e_new;
    if (gain <= 1e-12 * e) break;
  }
  return e;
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
  if (p.output == KinematicOutput::kGaze) c.base = Vector3d(d, 0, 0);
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

std::size_t output_dim(KinematicOutput o) { return o == KinematicOutput::kPoint ? 3 : 2; }

void validate(const KinematicParams& p) {
  COG_REQUIRE(!p.axes.empty() && p.axes.size() <= 10, "kinematic approximator: needs 1..10 joint axes");
  for (const auto& u : p.axes) {
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    COG_REQUIRE(std::isfinite(n) && std::abs(n - 1) < 1e-6, "kinematic approximator: joint axes must be unit vectors");
  }
  COG_REQUIRE(static_cast<std::uint8_t>(p.output) <= 2, "kinematic approximator: unknown output kind");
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
