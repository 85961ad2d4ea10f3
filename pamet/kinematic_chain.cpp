#include "pamet/kinematic_chain.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace cog::pamet::chain {

Matrix3d rot(const Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
Matrix3d skew(const Vector3d& v) {
  Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

void Chain::prepare() {
  offset_cs.resize(2 * offset.size());
  for (std::size_t k = 0; k < offset.size(); ++k) {
    offset_cs[2 * k] = std::cos(offset[k]);
    offset_cs[2 * k + 1] = std::sin(offset[k]);
  }
}

std::vector<double> trig_table(const SampleSet& s) {
  std::vector<double> cs(2 * s.x.size());
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    cs[2 * i] = std::cos(s.x[i]);
    cs[2 * i + 1] = std::sin(s.x[i]);
  }
  return cs;
}

Matrix3d rodrigues(const Vector3d& u, double c, double s) {
  return c * Matrix3d::Identity() + s * skew(u) + (1 - c) * u * u.transpose();
}

namespace {

std::size_t n_params(const KinematicParams& p) {
  return 6 + 4 * p.axes.size() + (p.output == KinematicOutput::kPixels ? 1 : 0);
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

}  // namespace

// Forward kinematics at joint angles given by their cosines and sines (cs: 2n values);
// if given, also each joint's world axis ω_k, position o_k and the frame G_k it turns.
Vector3d forward(const KinematicParams& p, const Chain& c, const double* cs, std::vector<Vector3d>* omega,
                 std::vector<Vector3d>* origin, std::vector<Matrix3d>* frame) {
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
                    std::vector<Vector3d>* omega, std::vector<Vector3d>* origin) {
  SampleSet one;
  one.dx = x.size();
  one.x = x;
  const auto cs = trig_table(one);
  return forward(p, c, cs.data(), omega, origin);
}

// Whether the observation of p is defined (in front of the camera, off the gaze pole).
bool observable(KinematicOutput o, const Vector3d& p) {
  if (o == KinematicOutput::kPixels) return p.z() > 1e-6;
  if (o == KinematicOutput::kGaze || o == KinematicOutput::kGazeDistance) return std::hypot(p.x(), p.y()) > 1e-9;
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
    case KinematicOutput::kGaze:
    case KinematicOutput::kGazeDistance: {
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
      if (prm.output == KinematicOutput::kGazeDistance) {  // the third output: |p|
        const double q = std::sqrt(q2);
        y[2] = q;
        if (dp)
          for (int k = 0; k < 3; ++k) (*dp)(2, k) = p(k) / q;
      }
      return;
    }
    case KinematicOutput::kPoint:
      for (int k = 0; k < 3; ++k) y[k] = p(k);
      if (dp) *dp = Matrix3d::Identity();
      return;
  }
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

}  // namespace cog::pamet::chain
