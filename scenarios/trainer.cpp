#include "scenarios/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/check.hpp"

namespace cog::pamet {

bool axis_counted(const scenario::Posture& p, int j) {
  if (p.axes_size() == 0) return true;
  for (auto a : p.axes())
    if (static_cast<int>(a) == j) return true;
  return false;
}

bool near_posture(const scenario::Posture& p, const std::vector<double>& q) {
  if (q.size() != static_cast<std::size_t>(p.joints_size())) return false;
  const double tol = p.tolerance() > 0 ? p.tolerance() : 0.15;
  for (int j = 0; j < p.joints_size(); ++j)
    if (axis_counted(p, j) && std::fabs(q[static_cast<std::size_t>(j)] - p.joints(j)) >= tol) return false;
  return true;
}

bool is_squeeze(const scenario::Touch& tc) { return tc.kind().empty() || tc.kind() == "squeeze"; }

double touch_duration(const scenario::Touch& tc) {
  return tc.duration_s() > 0 ? tc.duration_s() : (is_squeeze(tc) ? 0.5 : 1.0);
}

scenario::Posture lerp_posture(const scenario::Posture& a, const scenario::Posture& b, double f) {
  scenario::Posture out = a;
  if (b.joints_size() != a.joints_size()) return out;
  f = std::clamp(f, 0.0, 1.0);
  for (int j = 0; j < a.joints_size(); ++j) out.set_joints(j, a.joints(j) + f * (b.joints(j) - a.joints(j)));
  return out;
}

void ScenarioTrainer::begin_phase(int index, const scenario::Phase& p, double t, double duration_s) {
  phase_ = p;
  index_ = index;
  start_ = t;
  duration_ = std::max(duration_s, 1e-9);
  next_periodic_.assign(static_cast<std::size_t>(p.rules_size()), 0.0);
  guide_next_.assign(static_cast<std::size_t>(p.rules_size()), 0.0);
  guide_sent_.assign(static_cast<std::size_t>(p.rules_size()), false);
  guide_ok_.assign(static_cast<std::size_t>(p.rules_size()), false);
  guide_squeezed_.assign(static_cast<std::size_t>(p.rules_size()), false);
  near_since_.assign(static_cast<std::size_t>(p.rules_size()), std::nan(""));
  guide_target_.assign(static_cast<std::size_t>(p.rules_size()), scenario::Posture());
  for (int i = 0; i < p.rules_size(); ++i) {
    const auto& r = p.rules(i);
    if (r.has_periodic_touch()) next_periodic_[i] = t + r.periodic_touch().offset_s();
    if (r.has_present() && r.present().when() == scenario::PresentObject::PERIODIC)
      next_periodic_[i] = t + r.present().offset_s();
    if (r.has_guide())
      guide_next_[i] = r.guide().after_action() ? std::numeric_limits<double>::infinity()
                                                : t + (r.guide().offset_s() > 0 ? r.guide().offset_s() : 1.0);
  }
}

bool ScenarioTrainer::touch(const scenario::Touch& tc, bool reward, double now) {
  const bool squeeze = is_squeeze(tc);
  Touching t;
  t.channels = squeeze ? std::vector<std::size_t>{0, 2} : std::vector<std::size_t>{tc.channel()};
  t.level = tc.level() > 0 ? tc.level() : (squeeze ? 1.0 : 0.6);
  const double dur = touch_duration(tc);
  t.until = now + dur;
  if (effector_ && !effector_->touch(t.channels, std::min(1.0, t.level), dur, now)) return false;
  touching_.push_back(t);
  events.push_back({now, reward ? "reward" : (squeeze ? "touch" : "tap"), index_});
  if (reward)
    for (int i = 0; i < phase_.rules_size(); ++i) {
      const auto& r = phase_.rules(i);
      if (r.has_present() && r.present().when() == scenario::PresentObject::WITH_REWARD)
        present(r.present(), now + r.present().delay_s(), now);
    }
  return true;
}

void ScenarioTrainer::present(const scenario::PresentObject& p, double from, double now) {
  const auto& object = p.object();
  const double duration = p.duration_s() > 0 ? p.duration_s() : 1.5;
  if (effector_ && touch_cue_channel(object) < 0) {
    from = p.has_place() ? effector_->present_at(object, p.place(), from, duration, now)
                         : effector_->present(object, from, duration, now);
    if (!std::isfinite(from)) return;
  }
  Showing s{object, from, from + duration, false};
  if (p.has_place() && touch_cue_channel(object) < 0) {
    s.reach = static_cast<int>(reaches.size());
    s.next_sample = from;
    reaches.push_back({object, index_, from, from + duration, {}});
  }
  showing_.push_back(s);
}

bool ScenarioTrainer::shown_within(const std::string& object, double t, double window_s) const {
  const double win = window_s > 0 ? window_s : 5.0;
  for (const auto& s : showing_)
    if (s.object == object && s.from <= t && s.from > t - win) return true;
  return false;
}

TrainerOutput ScenarioTrainer::step(const TrainerInput& in) {
  const double t = in.t;
  TrainerOutput out;
  bool acting = false;
  for (auto& [name, a] : reg_->actors) {
    acting = acting || (a.active && !a.expired);
    auto& g = goals[name];
    if (g.version != a.version && !a.model.axes.empty()) {
      const auto goal = goal_offset(a.model);
      if (g.first.empty()) {
        g.first = goal;
        g.group = a.state_ref.find("hand") != std::string::npos ? "hand" : "arm";
      }
      g.last = goal;
      g.last_t = t;
      g.version = a.version;
    }
  }
  if (acting) last_acting_t_ = t;
  const bool onset = acting && !acting_prev_, end = !acting && acting_prev_;
  for (const auto& [name, a] : reg_->actors) {  // each actor's onsets (others may be active)
    bool& was = actor_active_[name];
    if (a.active && !a.expired && !was) events.push_back({t, "onset:" + name, index_});
    was = a.active && !a.expired;
  }
  acting_prev_ = acting;
  if (index_ >= 0) {
    const double f = (t - start_) / duration_;
    for (int i = 0; i < phase_.rules_size(); ++i) {
      const auto& r = phase_.rules(i);
      if (r.has_reward_at_posture()) {
        const auto& rp = r.reward_at_posture();
        const auto target = rp.has_posture_end() ? lerp_posture(rp.posture(), rp.posture_end(), f) : rp.posture();
        const auto& q = target.group() == "hand" ? in.hand : in.arm;
        const bool near = near_posture(target, q);
        double& since = near_since_[static_cast<std::size_t>(i)];
        if (!near) since = std::nan("");
        else if (std::isnan(since)) since = t;
        bool ok = t >= cooldown_until_ && near && t - since >= rp.dwell_s();
        if (ok && rp.only_when_acting()) ok = t - last_acting_t_ < 2.0;
        if (ok && rp.after_action()) ok = !acting && t - last_acting_t_ < 2.0;
        if (ok && !rp.only_after().empty()) ok = shown_within(rp.only_after(), t, rp.cue_window_s());
        if (ok && touch(rp.touch(), true, t)) cooldown_until_ = t + (rp.cooldown_s() > 0 ? rp.cooldown_s() : 5.0);
      } else if (r.has_periodic_touch()) {
        const auto& pt = r.periodic_touch();
        if (pt.period_s() > 0 && t >= next_periodic_[i]) {
          touch(pt.touch(), false, t);
          next_periodic_[i] += pt.period_s();
        }
      } else if (r.has_guide()) {
        const auto& g = r.guide();
        const double every = g.every_s() > 0 ? g.every_s() : 20.0, move = g.move_s() > 0 ? g.move_s() : 2.0,
                     hold = g.hold_s() > 0 ? g.hold_s() : 1.0;
        // The trainer holds the arm there through the squeeze and lets go after it: a
        // spring-driven arm (Cog's) springs back at once, and the reward's window would
        // catch the way back.
        const double let_go = move + hold + touch_duration(g.touch());
        auto& posture = guide_target_[static_cast<std::size_t>(i)];
        const bool cued = g.only_after().empty() || shown_within(g.only_after(), t, g.cue_window_s());
        const bool wanted = !g.ended_near() || near_posture(g.posture(), g.posture().group() == "hand" ? in.hand : in.arm);
        if (g.after_action() && end && cued && wanted && !(t >= guide_next_[i] && t < guide_next_[i] + let_go)) {
          guide_next_[i] = t;  // the action just ended: take the arm from here
          posture = g.posture();
          const auto& q = g.posture().group() == "hand" ? in.hand : in.arm;
          if (g.has_posture_end() && g.stretch_rad() > 0 && q.size() == static_cast<std::size_t>(posture.joints_size()))
            for (int j = 0; j < posture.joints_size(); ++j) {  // a little further than the robot went
              const double from = q[static_cast<std::size_t>(j)], to = g.posture_end().joints(j);
              posture.set_joints(j, from + std::clamp(to - from, -g.stretch_rad(), g.stretch_rad()));
            }
        }
        if (!g.after_action() || g.stretch_rad() <= 0)
          posture = g.has_posture_end() ? lerp_posture(g.posture(), g.posture_end(), f) : g.posture();
        const double c0 = guide_next_[i];
        if (effector_ && t >= c0 && !guide_sent_[i]) {  // the trainer's hand takes the arm there
          std::vector<double> target = in.arm;
          for (int j = 0; j < posture.joints_size() && target.size() == 6; ++j)
            if (axis_counted(posture, j)) target[static_cast<std::size_t>(j)] = posture.joints(j);
          guide_sent_[i] = true;
          guide_ok_[i] = target.size() == 6 && effector_->guide(target, move, let_go - move, t);
        }
        if (!effector_ && t >= c0 && t < c0 + let_go) {
          std::vector<double> target(8, 0.0), w(8, 0.0);
          const std::size_t off = posture.group() == "hand" ? 6 : 0;
          for (int j = 0; j < posture.joints_size(); ++j) {  // only the posture's axes are guided
            target[off + static_cast<std::size_t>(j)] = posture.joints(j);
            w[off + static_cast<std::size_t>(j)] = axis_counted(posture, j) ? 1.0 : 0.0;
          }
          out.guide_target = target;
          out.guide_weight = w;
        }
        if (t >= c0 + move + hold && !guide_squeezed_[i]) {
          if (!effector_ || guide_ok_[i]) {
            events.push_back({t, "guide", index_});
            touch(g.touch(), true, t);
          }
          guide_squeezed_[i] = true;
        }
        if (t >= c0 + let_go) {
          guide_next_[i] = g.after_action() ? std::numeric_limits<double>::infinity() : c0 + every;
          guide_sent_[i] = false;
          guide_squeezed_[i] = false;
        }
      } else if (r.has_present()) {
        const auto& p = r.present();
        switch (p.when()) {
          case scenario::PresentObject::PERIODIC:
            if (p.period_s() > 0 && t >= next_periodic_[i]) {
              const double j = p.jitter_s() > 0 ? rng_.uniform(-p.jitter_s(), p.jitter_s()) : 0.0;
              present(p, t + std::max(0.0, j + p.jitter_s()), t);
              next_periodic_[i] += p.period_s();
            }
            break;
          case scenario::PresentObject::ACTION_ONSET:
            if (onset) present(p, t + p.delay_s(), t);
            break;
          case scenario::PresentObject::ACTION_END:
            if (end) present(p, t + p.delay_s(), t);
            break;
          default:
            break;
        }
      }
    }
  }
  // Senses.
  for (auto& v : out.tactile) v = 0.01 * rng_.uniform();
  for (const auto& tc : touching_)
    if (t < tc.until)
      for (auto c : tc.channels) out.tactile[c] = std::max(out.tactile[c], tc.level);
  touching_.erase(std::remove_if(touching_.begin(), touching_.end(), [&](const Touching& x) { return t >= x.until; }),
                  touching_.end());
  out.visual = object_features("none");
  for (auto& s : showing_)
    if (t >= s.from && t < s.until) {
      const int cue = touch_cue_channel(s.object);
      if (cue >= 0) {  // a touch cue: the trainer taps the channel (logged as a "tap")
        if (!s.logged) {
          scenario::Touch tap;
          tap.set_kind("tap");
          tap.set_channel(static_cast<std::uint32_t>(cue));
          tap.set_duration_s(s.until - s.from);
          touch(tap, false, t);
          s.logged = true;
        }
        continue;
      }
      out.visual = object_features(s.object);
      if (s.reach >= 0 && effector_ && t >= s.next_sample) {  // where the hand is, against the truth
        const double d = effector_->hand_distance(s.object);
        if (std::isfinite(d)) reaches[static_cast<std::size_t>(s.reach)].distance.emplace_back(t, d);
        s.next_sample = t + 0.1;
      }
      if (!s.logged) {
        events.push_back({t, "present:" + s.object, index_});
        s.logged = true;
      }
    }
  showing_.erase(std::remove_if(showing_.begin(), showing_.end(), [&](const Showing& x) { return t >= x.until + 10.0; }),
                 showing_.end());
  for (auto& v : out.visual) v += 0.02 * rng_.uniform();
  if (index_ >= 0 && phase_.has_mover_rate_scale()) out.mover_rate_scale = phase_.mover_rate_scale();
  if (t >= next_log_) {
    samples.push_back({t, in.arm, in.hand, acting, index_});
    next_log_ = t + 0.1;
  }
  return out;
}

}  // namespace cog::pamet
