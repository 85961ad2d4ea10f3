#include "meso/complex_coupling.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/check.hpp"

namespace cog::meso {
namespace {

constexpr int kMaxSpan = 5;
constexpr int kMaxCoeff = 243;  // 3^5

// Contracts a 3^n tensor (index Σ d_k 3^k) with one 3-vector per mode.
double contract(const double* w, int n, const std::array<double, 3>* vec) {
  std::array<double, kMaxCoeff> buf;
  int size = 1;
  for (int k = 0; k < n; ++k) size *= 3;
  std::copy(w, w + size, buf.begin());
  for (int k = n - 1; k >= 0; --k) {
    size /= 3;
    const auto& v = vec[k];
    for (int i = 0; i < size; ++i) buf[i] = buf[i] * v[0] + buf[i + size] * v[1] + buf[i + 2 * size] * v[2];
  }
  return buf[0];
}

std::vector<int> ancestors(const Skeleton& sk, int link) {
  std::vector<int> out;
  for (int l = link; l >= 0; l = sk.links[l].parent) out.push_back(l);
  out.push_back(-1);
  return out;
}

}  // namespace

Eigen::Matrix3d link_rotation(double alpha, double beta, double theta) {
  return (Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

void forward_kinematics(const Skeleton& sk, const Eigen::VectorXd& theta, std::vector<Eigen::Matrix3d>& rot,
                        std::vector<Eigen::Vector3d>& origin) {
  COG_CHECK(theta.size() == sk.num_joints, "forward_kinematics: wrong joint count");
  const std::size_t n = sk.links.size();
  rot.resize(n);
  origin.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Link& L = sk.links[i];
    const Eigen::Matrix3d r = link_rotation(L.alpha, L.beta, L.joint >= 0 ? theta[L.joint] : 0.0);
    if (L.parent < 0) {
      rot[i] = r;
      origin[i] = L.q;
    } else {
      rot[i] = rot[L.parent] * r;
      origin[i] = origin[L.parent] + rot[L.parent] * L.q;
    }
  }
}

SkeletonBuilder::SkeletonBuilder(int num_joints) {
  COG_REQUIRE(num_joints > 0, "skeleton builder: num_joints must be > 0");
  sk_.num_joints = num_joints;
}

int SkeletonBuilder::add_link(const std::string& name, int parent, int joint, const Eigen::Vector3d& origin_w,
                              const Eigen::Vector3d& axis_w) {
  const int n = static_cast<int>(sk_.links.size());
  COG_REQUIRE(parent >= -1 && parent < n, "skeleton builder: link '" << name << "' has unknown parent " << parent);
  COG_REQUIRE(joint >= -1 && joint < sk_.num_joints, "skeleton builder: link '" << name << "' has bad joint " << joint);
  COG_REQUIRE(origin_w.allFinite() && axis_w.allFinite() && axis_w.norm() > 1e-9,
              "skeleton builder: link '" << name << "' needs a finite origin and non-zero axis");
  const Eigen::Matrix3d pr = parent < 0 ? Eigen::Matrix3d::Identity() : rot_[parent];
  const Eigen::Vector3d po = parent < 0 ? Eigen::Vector3d::Zero() : org_[parent];
  Link L;
  L.name = name;
  L.parent = parent;
  L.joint = joint;
  L.q = pr.transpose() * (origin_w - po);
  const Eigen::Vector3d u = (pr.transpose() * axis_w).normalized();
  // Ry(β)Rx(α) ẑ = (sβ cα, −sα, cβ cα).
  L.alpha = -std::asin(std::clamp(u.y(), -1.0, 1.0));
  L.beta = std::atan2(u.x(), u.z());
  sk_.links.push_back(L);
  rot_.push_back(pr * link_rotation(L.alpha, L.beta, 0.0));
  org_.push_back(origin_w);
  return n;
}

Anchor SkeletonBuilder::anchor(int link, const Eigen::Vector3d& p_w) const {
  COG_REQUIRE(link >= -1 && link < static_cast<int>(sk_.links.size()), "skeleton builder: bad anchor link " << link);
  if (link < 0) return Anchor{-1, p_w};
  return Anchor{link, rot_[link].transpose() * (p_w - org_[link])};
}

int SkeletonBuilder::link(const std::string& name) const {
  for (std::size_t i = 0; i < sk_.links.size(); ++i)
    if (sk_.links[i].name == name) return static_cast<int>(i);
  COG_REQUIRE(false, "skeleton builder: no link named '" << name << "'");
  return -1;
}

ComplexCoupling::ComplexCoupling(Skeleton sk, std::vector<ComplexMuscle> muscles)
    : sk_(std::move(sk)), muscles_(std::move(muscles)) {
  const int nl = static_cast<int>(sk_.links.size());
  COG_REQUIRE(sk_.num_joints > 0 && nl > 0, "complex coupling: empty skeleton");
  COG_REQUIRE(!muscles_.empty(), "complex coupling: no muscles");
  std::vector<int> used(sk_.num_joints, 0);
  for (int i = 0; i < nl; ++i) {
    const Link& L = sk_.links[i];
    COG_REQUIRE(L.parent >= -1 && L.parent < i, "complex coupling: link " << i << " must come after its parent");
    COG_REQUIRE(L.joint >= -1 && L.joint < sk_.num_joints, "complex coupling: link " << i << " has bad joint");
    COG_REQUIRE(L.q.allFinite() && std::isfinite(L.alpha) && std::isfinite(L.beta),
                "complex coupling: link " << i << " has non-finite parameters");
    if (L.joint >= 0) {
      COG_REQUIRE(used[L.joint] == 0, "complex coupling: joint " << L.joint << " drives two links");
      used[L.joint] = 1;
    }
  }
  for (const auto& m : muscles_) {
    COG_REQUIRE(m.a.link >= -1 && m.a.link < nl && m.b.link >= -1 && m.b.link < nl && m.a.link != m.b.link,
                "complex coupling: muscle '" << m.name << "' needs anchors on two different links");
    COG_REQUIRE(m.a.p.allFinite() && m.b.p.allFinite() && std::isfinite(m.length_unit_m) && m.length_unit_m > 0,
                "complex coupling: muscle '" << m.name << "' has non-finite anchors or a bad length unit");
    const auto pa = ancestors(sk_, m.a.link), pb = ancestors(sk_, m.b.link);
    int common = -1;
    for (int l : pb)
      if (std::find(pa.begin(), pa.end(), l) != pa.end()) {
        common = l;
        break;
      }
    std::vector<Span> spans;
    Compiled c;
    for (int l : pa) {
      if (l == common) break;
      if (sk_.links[l].joint >= 0) spans.push_back({l, true});
    }
    for (int l : pb) {
      if (l == common) break;
      if (sk_.links[l].joint >= 0) spans.push_back({l, false});
    }
    COG_REQUIRE(!spans.empty(), "complex coupling: muscle '" << m.name << "' spans no joint");
    COG_REQUIRE(static_cast<int>(spans.size()) <= kMaxSpan,
                "complex coupling: muscle '" << m.name << "' spans " << spans.size() << " joints (max " << kMaxSpan
                                             << ")");
    for (const auto& s : spans) c.joints.push_back(sk_.links[s.link].joint);
    spans_.push_back(spans);
    compiled_.push_back(c);
  }
  // Fit the fast path: sample l² on the grid θ_j ∈ {0, 2π/3, 4π/3} and invert the
  // per-mode basis (1, cos, sin): a = (f0+f1+f2)/3, b = (2f0−f1−f2)/3, c = (f1−f2)/√3.
  const double grid[3] = {0.0, 2.0 * M_PI / 3.0, 4.0 * M_PI / 3.0};
  for (std::size_t mi = 0; mi < muscles_.size(); ++mi) {
    Compiled& c = compiled_[mi];
    const int n = static_cast<int>(c.joints.size());
    int size = 1;
    for (int k = 0; k < n; ++k) size *= 3;
    std::vector<double> f(size);
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(sk_.num_joints);
    for (int i = 0; i < size; ++i) {
      int rem = i;
      for (int k = 0; k < n; ++k) {
        theta[c.joints[k]] = grid[rem % 3];
        rem /= 3;
      }
      const auto [a, b] = anchors_world(static_cast<int>(mi), theta);
      f[i] = (a - b).squaredNorm();
    }
    int stride = 1;
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < size; ++i) {
        if ((i / stride) % 3 != 0) continue;
        const double f0 = f[i], f1 = f[i + stride], f2 = f[i + 2 * stride];
        f[i] = (f0 + f1 + f2) / 3.0;
        f[i + stride] = (2.0 * f0 - f1 - f2) / 3.0;
        f[i + 2 * stride] = (f1 - f2) / std::sqrt(3.0);
      }
      stride *= 3;
    }
    c.coeff = std::move(f);
  }
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> ComplexCoupling::anchors_world(int m, const Eigen::VectorXd& theta) const {
  COG_REQUIRE(m >= 0 && m < num_muscles(), "complex coupling: muscle index out of range: " << m);
  COG_REQUIRE(theta.size() == sk_.num_joints, "complex coupling: expected " << sk_.num_joints << " joint angles");
  std::vector<Eigen::Matrix3d> rot;
  std::vector<Eigen::Vector3d> org;
  forward_kinematics(sk_, theta, rot, org);
  const auto& mu = muscles_[m];
  auto world = [&](const Anchor& an) -> Eigen::Vector3d {
    return an.link < 0 ? an.p : Eigen::Vector3d(org[an.link] + rot[an.link] * an.p);
  };
  return {world(mu.a), world(mu.b)};
}

void ComplexCoupling::evaluate_direct(const Eigen::VectorXd& theta, Eigen::VectorXd& lengths,
                                      Eigen::MatrixXd& moment_arms) const {
  COG_CHECK(theta.size() == sk_.num_joints, "complex coupling: wrong joint count");
  std::vector<Eigen::Matrix3d> rot;
  std::vector<Eigen::Vector3d> org;
  forward_kinematics(sk_, theta, rot, org);
  lengths.resize(num_muscles());
  moment_arms.setZero(num_muscles(), sk_.num_joints);
  for (int m = 0; m < num_muscles(); ++m) {
    const auto& mu = muscles_[m];
    auto world = [&](const Anchor& an) -> Eigen::Vector3d {
      return an.link < 0 ? an.p : Eigen::Vector3d(org[an.link] + rot[an.link] * an.p);
    };
    const Eigen::Vector3d a = world(mu.a), b = world(mu.b);
    const double l = (a - b).norm();
    lengths[m] = l / mu.length_unit_m;
    if (l < 1e-12) continue;  // anchors touch: no line of force
    for (const Span& s : spans_[m]) {
      // Both anchors in the frame of the joint (its origin on the axis, z along it).
      const Eigen::Vector3d pa = rot[s.link].transpose() * (a - org[s.link]);
      const Eigen::Vector3d pb = rot[s.link].transpose() * (b - org[s.link]);
      const Eigen::Vector3d& prox = s.a_distal ? pb : pa;
      const Eigen::Vector3d& dist = s.a_distal ? pa : pb;
      const double cz = prox.x() * dist.y() - prox.y() * dist.x();
      moment_arms(m, sk_.links[s.link].joint) = cz / l / mu.length_unit_m;
    }
  }
}

void ComplexCoupling::evaluate(const Eigen::VectorXd& theta, Eigen::VectorXd& lengths,
                               Eigen::MatrixXd& moment_arms) const {
  COG_CHECK(theta.size() == sk_.num_joints, "complex coupling: wrong joint count");
  lengths.resize(num_muscles());
  moment_arms.setZero(num_muscles(), sk_.num_joints);
  std::array<std::array<double, 3>, kMaxSpan> z, zk;
  for (int m = 0; m < num_muscles(); ++m) {
    const Compiled& c = compiled_[m];
    const int n = static_cast<int>(c.joints.size());
    std::array<double, kMaxSpan> cs, sn;
    for (int k = 0; k < n; ++k) {
      cs[k] = std::cos(theta[c.joints[k]]);
      sn[k] = std::sin(theta[c.joints[k]]);
      z[k] = {1.0, cs[k], sn[k]};
    }
    const double l2 = contract(c.coeff.data(), n, z.data());
    const double l = std::sqrt(std::max(l2, 0.0));
    const double unit = muscles_[m].length_unit_m;
    lengths[m] = l / unit;
    if (l < 1e-12) continue;
    for (int k = 0; k < n; ++k) {
      zk = z;
      zk[k] = {0.0, -sn[k], cs[k]};  // d/dθ of (1, cos, sin)
      moment_arms(m, c.joints[k]) = contract(c.coeff.data(), n, zk.data()) / (2.0 * l) / unit;
    }
  }
}

}  // namespace cog::meso
