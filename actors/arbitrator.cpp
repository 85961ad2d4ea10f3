#include "actors/arbitrator.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "common/check.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {
namespace {

double param_double(const ParamMap& p, const std::string& key, double dflt) {
  auto it = p.find(key);
  if (it == p.end()) return dflt;
  try {
    size_t pos = 0;
    double v = std::stod(it->second, &pos);
    COG_REQUIRE(pos == it->second.size() && std::isfinite(v), "");
    return v;
  } catch (...) {
    throw InputError("arbitrator parameter " + key + "=" + it->second + " is not a number");
  }
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

class Pigeonhole : public Arbitrator {
 public:
  std::string kind() const override { return "pigeonhole"; }
  std::optional<Payload> offer(std::uint64_t, const Payload& p, double) override { return p; }
};

class Accumulate : public Arbitrator {
 public:
  std::string kind() const override { return "accumulate"; }
  std::optional<Payload> offer(std::uint64_t, const Payload& p, double) override {
    double t;
    std::vector<double> v;
    if (!payload_values(p, t, v) || !all_finite(v) || (!sum_.empty() && v.size() != sum_.size())) {
      ++refused_;
      return std::nullopt;
    }
    if (sum_.empty()) sum_.assign(v.size(), 0.0);
    for (size_t i = 0; i < v.size(); ++i) sum_[i] += v[i];
    return payload_with_values(p.type_name(), t, sum_);
  }

 private:
  std::vector<double> sum_;
};

class Filter : public Arbitrator {
 public:
  explicit Filter(const ParamMap& p) : tau_(param_double(p, "tau", 0.1)) {
    COG_REQUIRE(tau_ > 0, "filter tau must be positive, got " << tau_);
  }
  std::string kind() const override { return "filter"; }
  void disconnected(std::uint64_t conn) override { state_.erase(conn); }
  std::optional<Payload> offer(std::uint64_t conn, const Payload& p, double) override {
    double t;
    std::vector<double> v;
    if (!payload_values(p, t, v) || !all_finite(v)) {
      ++refused_;
      return std::nullopt;
    }
    auto& s = state_[conn];
    if (s.y.size() != v.size()) {
      s.y = v;
    } else {
      const double dt = std::max(0.0, t - s.t);
      const double a = 1.0 - std::exp(-dt / tau_);
      for (size_t i = 0; i < v.size(); ++i) s.y[i] += a * (v[i] - s.y[i]);
    }
    s.t = t;
    return payload_with_values(p.type_name(), t, s.y);
  }

 private:
  struct S {
    double t = 0;
    std::vector<double> y;
  };
  double tau_;
  std::map<std::uint64_t, S> state_;
};

class Subsumption : public Arbitrator {
 public:
  explicit Subsumption(const ParamMap& p) : inhibit_(param_double(p, "inhibit", 0.1)) {
    COG_REQUIRE(inhibit_ >= 0, "subsumption inhibit must be >= 0");
    auto it = p.find("order");
    if (it != p.end()) {
      std::stringstream ss(it->second);
      std::string item;
      while (std::getline(ss, item, ',')) order_.push_back(item);
    }
  }
  std::string kind() const override { return "subsumption"; }
  void connected(std::uint64_t conn, const std::string& source) override {
    int rank = static_cast<int>(order_.size());  // unlisted: weakest
    for (size_t i = 0; i < order_.size(); ++i)
      if (order_[i] == source) rank = static_cast<int>(i);
    rank_[conn] = rank;
  }
  void disconnected(std::uint64_t conn) override { rank_.erase(conn); }
  std::optional<Payload> offer(std::uint64_t conn, const Payload& p, double now) override {
    const int r = rank_.count(conn) ? rank_[conn] : static_cast<int>(order_.size());
    if (r > holder_rank_ && now < inhibited_until_) return std::nullopt;  // inhibited
    holder_rank_ = r;
    inhibited_until_ = now + inhibit_;
    return p;
  }

 private:
  double inhibit_;
  std::vector<std::string> order_;
  std::map<std::uint64_t, int> rank_;
  int holder_rank_ = 1 << 30;
  double inhibited_until_ = -1e300;
};

class WeightedSum : public Arbitrator {
 public:
  explicit WeightedSum(const ParamMap& p) : params_(p), stale_(param_double(p, "stale", 0.5)) {}
  std::string kind() const override { return "weighted_sum"; }
  void connected(std::uint64_t conn, const std::string& source) override {
    weight_[conn] = param_double(params_, "weight." + source, 1.0);
  }
  void disconnected(std::uint64_t conn) override {
    weight_.erase(conn);
    latest_.erase(conn);
  }
  std::optional<Payload> offer(std::uint64_t conn, const Payload& p, double now) override {
    double t;
    std::vector<double> v;
    if (!payload_values(p, t, v) || !all_finite(v)) {
      ++refused_;
      return std::nullopt;
    }
    latest_[conn] = {now, v};
    std::vector<double> sum(v.size(), 0.0);
    for (auto it = latest_.begin(); it != latest_.end();) {
      if (now - it->second.first > stale_) {
        it = latest_.erase(it);
        continue;
      }
      if (it->second.second.size() == v.size()) {
        const double w = weight_.count(it->first) ? weight_[it->first] : 1.0;
        for (size_t i = 0; i < v.size(); ++i) sum[i] += w * it->second.second[i];
      }
      ++it;
    }
    return payload_with_values(p.type_name(), t, sum);
  }

 private:
  ParamMap params_;
  double stale_;
  std::map<std::uint64_t, double> weight_;
  std::map<std::uint64_t, std::pair<double, std::vector<double>>> latest_;
};

class Grab : public Arbitrator {
 public:
  explicit Grab(const ParamMap& p) : timeout_(param_double(p, "timeout", 0.06)) {
    COG_REQUIRE(timeout_ > 0, "grab timeout must be positive");
  }
  std::string kind() const override { return "grab"; }
  void disconnected(std::uint64_t conn) override {
    if (holder_ == conn) has_holder_ = false;
  }
  std::optional<Payload> offer(std::uint64_t conn, const Payload& p, double now) override {
    if (has_holder_ && holder_ != conn && now - last_ < timeout_) return std::nullopt;
    has_holder_ = true;
    holder_ = conn;
    last_ = now;
    return p;
  }

 private:
  double timeout_;
  bool has_holder_ = false;
  std::uint64_t holder_ = 0;
  double last_ = 0;
};

class MaskedMerge : public Arbitrator {
 public:
  explicit MaskedMerge(const ParamMap& p) : stale_(param_double(p, "stale", 0.2)) {}
  std::string kind() const override { return "masked_merge"; }
  void disconnected(std::uint64_t conn) override { latest_.erase(conn); }
  std::optional<Payload> offer(std::uint64_t conn, const Payload& p, double now) override {
    auto m = p.as<msg::MaskedCommand>();
    if (!m || m->velocity_size() > 64 || m->stiffness_size() > 64 ||
        (m->stiffness_size() != 0 && m->stiffness_size() != m->velocity_size())) {
      ++refused_;
      return std::nullopt;
    }
    latest_[conn] = {now, std::static_pointer_cast<const msg::MaskedCommand>(p.msg)};
    // Merge: newest sender wins each bit.
    std::vector<std::pair<double, const msg::MaskedCommand*>> live;
    for (auto it = latest_.begin(); it != latest_.end();) {
      if (now - it->second.first > stale_) {
        it = latest_.erase(it);
      } else {
        live.emplace_back(it->second.first, it->second.second.get());
        ++it;
      }
    }
    std::sort(live.begin(), live.end(), [](auto& a, auto& b) { return a.first < b.first; });
    int n = 0;
    for (auto& [t, c] : live) n = std::max(n, c->velocity_size());
    msg::MaskedCommand out;
    out.set_t(m->t());
    out.mutable_velocity()->Resize(n, 0.0);
    out.mutable_stiffness()->Resize(n, 0.0);
    std::uint64_t mask = 0;
    for (auto& [t, c] : live) {
      for (int i = 0; i < c->velocity_size(); ++i) {
        if (!(c->mask() >> i & 1u)) continue;
        mask |= std::uint64_t{1} << i;
        out.set_velocity(i, c->velocity(i));
        if (c->stiffness_size()) out.set_stiffness(i, c->stiffness(i));
      }
    }
    out.set_mask(mask);
    return make_payload(std::move(out));
  }

 private:
  double stale_;
  std::map<std::uint64_t, std::pair<double, std::shared_ptr<const msg::MaskedCommand>>> latest_;
};

const char* const kKinds[] = {"pigeonhole", "accumulate", "filter", "subsumption",
                              "weighted_sum", "grab", "masked_merge", nullptr};
}  // namespace

const char* const* arbitrator_kinds() { return kKinds; }

std::unique_ptr<Arbitrator> make_arbitrator(const std::string& kind, const ParamMap& params) {
  if (kind.empty() || kind == "pigeonhole") return std::make_unique<Pigeonhole>();
  if (kind == "accumulate") return std::make_unique<Accumulate>();
  if (kind == "filter") return std::make_unique<Filter>(params);
  if (kind == "subsumption") return std::make_unique<Subsumption>(params);
  if (kind == "weighted_sum") return std::make_unique<WeightedSum>(params);
  if (kind == "grab") return std::make_unique<Grab>(params);
  if (kind == "masked_merge") return std::make_unique<MaskedMerge>(params);
  std::string known;
  for (auto k = kKinds; *k; ++k) known += std::string(known.empty() ? "" : ", ") + *k;
  throw InputError("unknown arbitrator '" + kind + "' (known: " + known + ")");
}

}  // namespace cog::actors
