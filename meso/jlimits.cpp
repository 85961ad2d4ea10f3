#include "meso/jlimits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/check.hpp"
#include "common/hash.hpp"

namespace cog::meso {
namespace {
constexpr char kMagic[8] = {'C', 'O', 'G', 'J', 'L', 'I', 'M', '1'};

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}
template <class T>
T get(const std::string& in, std::size_t& pos) {
  T v;
  std::memcpy(&v, in.data() + pos, sizeof(T));
  pos += sizeof(T);
  return v;
}
}  // namespace

JlimitsParams jlimits_params(int num_joints, double band_fraction) {
  COG_REQUIRE(num_joints > 0, "jlimits: num_joints must be > 0");
  JlimitsParams p;
  p.num_joints = num_joints;
  p.band_low = Eigen::VectorXd::Constant(num_joints, band_fraction);
  p.band_high = Eigen::VectorXd::Constant(num_joints, band_fraction);
  validate(p);
  return p;
}

void validate(const JlimitsParams& p) {
  COG_REQUIRE(p.num_joints > 0 && p.band_low.size() == p.num_joints && p.band_high.size() == p.num_joints,
              "jlimits params: band_low/band_high must have num_joints entries");
  for (int j = 0; j < p.num_joints; ++j) {
    COG_REQUIRE(std::isfinite(p.band_low[j]) && p.band_low[j] >= 0 && p.band_low[j] <= 0.5 &&
                    std::isfinite(p.band_high[j]) && p.band_high[j] >= 0 && p.band_high[j] <= 0.5,
                "jlimits params: pain band fractions must be in [0, 0.5] (joint " << j << ")");
  }
  COG_REQUIRE(std::isfinite(p.decay_tau_s) && p.decay_tau_s > 0, "jlimits params: decay_tau_s must be > 0");
  COG_REQUIRE(std::isfinite(p.min_range_rad) && p.min_range_rad > 0, "jlimits params: min_range_rad must be > 0");
}

JlimitsState jlimits_init(const JlimitsParams& p) {
  JlimitsState s;
  s.lo = Eigen::VectorXd::Zero(p.num_joints);
  s.hi = Eigen::VectorXd::Zero(p.num_joints);
  s.known.assign(p.num_joints, false);
  return s;
}

void jlimits_update(const JlimitsParams& p, JlimitsState& s, const Eigen::VectorXd& theta, double dt) {
  COG_REQUIRE(theta.size() == p.num_joints,
              "jlimits_update: expected " << p.num_joints << " joint angles, got " << theta.size());
  COG_REQUIRE(theta.allFinite(), "jlimits_update: joint angles must be finite");
  COG_REQUIRE(std::isfinite(dt) && dt >= 0, "jlimits_update: dt must be finite and >= 0");
  const double keep = std::exp(-dt / p.decay_tau_s);
  for (int j = 0; j < p.num_joints; ++j) {
    if (!s.known[j]) {
      s.lo[j] = s.hi[j] = theta[j];
      s.known[j] = true;
      continue;
    }
    const double mid = 0.5 * (s.lo[j] + s.hi[j]);
    s.lo[j] = mid + (s.lo[j] - mid) * keep;
    s.hi[j] = mid + (s.hi[j] - mid) * keep;
    s.lo[j] = std::min(s.lo[j], theta[j]);
    s.hi[j] = std::max(s.hi[j], theta[j]);
  }
}

double pain_boundary_low(const JlimitsParams& p, const JlimitsState& s, int j) {
  COG_REQUIRE(j >= 0 && j < p.num_joints, "jlimits: joint index out of range: " << j);
  return s.lo[j] + p.band_low[j] * (s.hi[j] - s.lo[j]);
}

double pain_boundary_high(const JlimitsParams& p, const JlimitsState& s, int j) {
  COG_REQUIRE(j >= 0 && j < p.num_joints, "jlimits: joint index out of range: " << j);
  return s.hi[j] - p.band_high[j] * (s.hi[j] - s.lo[j]);
}

double joint_pain(const JlimitsParams& p, const JlimitsState& s, int j, double theta) {
  COG_REQUIRE(j >= 0 && j < p.num_joints, "jlimits: joint index out of range: " << j);
  COG_REQUIRE(std::isfinite(theta), "joint_pain: angle must be finite");
  if (!s.known[j] || s.hi[j] - s.lo[j] < p.min_range_rad) return 0.0;
  const double l0 = pain_boundary_low(p, s, j), h0 = pain_boundary_high(p, s, j);
  double d = 0.0;
  if (theta < l0 && l0 > s.lo[j]) d = (theta - l0) / (s.lo[j] - l0);
  else if (theta > h0 && h0 < s.hi[j]) d = (theta - h0) / (s.hi[j] - h0);
  d = std::min(d, 1.0);  // an angle past a limit hurts as much as the limit
  return d * d;
}

Eigen::VectorXd joint_pain(const JlimitsParams& p, const JlimitsState& s, const Eigen::VectorXd& theta) {
  COG_REQUIRE(theta.size() == p.num_joints,
              "joint_pain: expected " << p.num_joints << " joint angles, got " << theta.size());
  COG_REQUIRE(theta.allFinite(), "joint_pain: joint angles must be finite");
  Eigen::VectorXd d(p.num_joints);
  for (int j = 0; j < p.num_joints; ++j) d[j] = joint_pain(p, s, j, theta[j]);
  return d;
}

std::string jlimits_save(const JlimitsState& s) {
  std::string body;
  body.append(kMagic, sizeof(kMagic));
  put<std::uint32_t>(body, static_cast<std::uint32_t>(s.lo.size()));
  for (int j = 0; j < s.lo.size(); ++j) {
    put<std::uint8_t>(body, s.known[j] ? 1 : 0);
    put<double>(body, s.lo[j]);
    put<double>(body, s.hi[j]);
  }
  put<std::uint64_t>(body, cog::fnv1a64(body));
  return body;
}

void jlimits_load(const JlimitsParams& p, JlimitsState& s, const std::string& blob) {
  const std::size_t per = 1 + 2 * sizeof(double);
  const std::size_t expect = sizeof(kMagic) + 4 + per * static_cast<std::size_t>(p.num_joints) + 8;
  COG_REQUIRE(blob.size() >= sizeof(kMagic) && std::memcmp(blob.data(), kMagic, sizeof(kMagic)) == 0,
              "jlimits_load: not a joint-limits blob (bad magic)");
  COG_REQUIRE(blob.size() == expect,
              "jlimits_load: blob has " << blob.size() << " bytes, expected " << expect << " for "
                                        << p.num_joints << " joints");
  std::size_t pos = expect - 8;
  const auto sum = get<std::uint64_t>(blob, pos);
  COG_REQUIRE(sum == cog::fnv1a64(std::string_view(blob.data(), expect - 8)),
              "jlimits_load: checksum mismatch (corrupt blob)");
  pos = sizeof(kMagic);
  const auto n = get<std::uint32_t>(blob, pos);
  COG_REQUIRE(n == static_cast<std::uint32_t>(p.num_joints),
              "jlimits_load: blob holds " << n << " joints, expected " << p.num_joints);
  JlimitsState t = jlimits_init(p);
  for (int j = 0; j < p.num_joints; ++j) {
    const auto k = get<std::uint8_t>(blob, pos);
    const double lo = get<double>(blob, pos), hi = get<double>(blob, pos);
    COG_REQUIRE(k <= 1, "jlimits_load: bad flag for joint " << j);
    COG_REQUIRE(std::isfinite(lo) && std::isfinite(hi) && lo <= hi,
                "jlimits_load: limits of joint " << j << " are non-finite or inverted");
    t.known[j] = k == 1;
    t.lo[j] = lo;
    t.hi[j] = hi;
  }
  s = std::move(t);
}

}  // namespace cog::meso
