#pragma once
// Reading Cog's 17 joint angles from the two streams meso's modules listen to: the arm
// and hand pots (STATE.theta, 14, from glue/uei) and the torso encoders (STATE.torso, 3,
// from glue/mei), in meso's joint order (= devices' kTorqueJoints). Header-only helper.
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "actors/body.hpp"
#include "messages/payloads.pb.h"

namespace cog::meso {

inline constexpr int kPotJoints = 14;
inline constexpr int kTorsoJoints = 3;

/// The latest joint angles (rad) and their sample times (s), if both streams have spoken
/// with the right sizes and finite values; false otherwise (theta untouched).
inline bool read_joints(const actors::BodyContext& ctx, std::size_t pots_port, std::size_t torso_port,
                        Eigen::VectorXd& theta, double& t_pots, double& t_torso) {
  const auto* a = ctx.latest(pots_port).as<msg::Vector>();
  const auto* b = ctx.latest(torso_port).as<msg::Vector>();
  if (!a || !b || a->v_size() != kPotJoints || b->v_size() != kTorsoJoints) return false;
  Eigen::VectorXd th(kPotJoints + kTorsoJoints);
  for (int i = 0; i < kPotJoints; ++i) th[i] = a->v(i);
  for (int i = 0; i < kTorsoJoints; ++i) th[kPotJoints + i] = b->v(i);
  if (!th.allFinite()) return false;
  theta = th;
  t_pots = a->t();
  t_torso = b->t();
  return true;
}

/// A timestamped vector payload.
inline actors::Payload vector_payload(double t, const Eigen::VectorXd& v) {
  msg::Vector m;
  m.set_t(t);
  m.mutable_v()->Add(v.data(), v.data() + v.size());
  return actors::make_payload(std::move(m));
}

/// Labels "r_sh_a", ... for the 14 pot joints / 3 torso joints / 17 joints, and the 18 muscles.
std::vector<std::string> pot_labels();
std::vector<std::string> torso_labels();
std::vector<std::string> joint_labels();
std::vector<std::string> muscle_labels();

}  // namespace cog::meso
