#include "actors/robot_clock.hpp"

#include <cmath>
#include <sstream>

#include "common/check.hpp"

namespace cog::actors {

double RobotClock::robot_at(double wall_s) const {
  return paused_ ? robot_at_since_ : robot_at_since_ + (wall_s - since_wall_s_) * scale_;
}

double RobotClock::robot_time(double wall_s) const {
  std::lock_guard<std::mutex> lk(m_);
  return robot_at(wall_s);
}

double RobotClock::scale() const {
  std::lock_guard<std::mutex> lk(m_);
  return scale_;
}

bool RobotClock::paused() const {
  std::lock_guard<std::mutex> lk(m_);
  return paused_;
}

double RobotClock::clock_seconds(double robot_s) const {
  std::lock_guard<std::mutex> lk(m_);
  return robot_s / scale_;
}

void RobotClock::set_scale(double scale, double wall_s) {
  COG_REQUIRE(std::isfinite(scale) && scale > 0 && scale <= kMaxTimeScale,
              "the time scale must be in (0, " << kMaxTimeScale << "] robot seconds per wall second, got " << scale);
  std::lock_guard<std::mutex> lk(m_);
  robot_at_since_ = robot_at(wall_s);
  since_wall_s_ = wall_s;
  scale_ = scale;
}

void RobotClock::pause(double wall_s) {
  std::lock_guard<std::mutex> lk(m_);
  if (paused_) return;
  robot_at_since_ = robot_at(wall_s);
  since_wall_s_ = wall_s;
  paused_ = true;
}

void RobotClock::run(double wall_s) {
  std::lock_guard<std::mutex> lk(m_);
  if (!paused_) return;
  since_wall_s_ = wall_s;
  paused_ = false;
}

void RobotClock::continue_from(double robot_s, double wall_s) {
  std::lock_guard<std::mutex> lk(m_);
  const double now = robot_at(wall_s);
  if (!(robot_s > now)) return;
  robot_at_since_ = robot_s;
  since_wall_s_ = wall_s;
}

std::string describe_clock(const RobotClock& c, double wall_s) {
  std::ostringstream o;
  o.precision(6);
  o << "robot time " << c.robot_time(wall_s) << " s, time scale x" << c.scale() << ", " << (c.paused() ? "paused" : "running");
  return o.str();
}

}  // namespace cog::actors
