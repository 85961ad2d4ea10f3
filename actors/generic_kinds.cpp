#include "actors/generic_kinds.hpp"

#include <google/protobuf/descriptor.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "actors/sequence_tally.hpp"
#include "common/check.hpp"
#include "messages/payloads.pb.h"

namespace cog::actors {
namespace {

double read_double_param(const std::string& bytes, double dflt) {
  if (bytes.size() != sizeof(double)) return dflt;
  double v;
  std::memcpy(&v, bytes.data(), sizeof v);
  return std::isfinite(v) ? v : dflt;
}
std::string write_double_param(double v) { return std::string(reinterpret_cast<const char*>(&v), sizeof v); }

std::vector<double> read_vector_param(const std::string& bytes) {
  std::vector<double> v(bytes.size() / sizeof(double));
  if (!v.empty()) std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
  return v;
}
std::string write_vector_param(const std::vector<double>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

msg::Vector make_vector(double t, const std::vector<double>& v) {
  msg::Vector out;
  out.set_t(t);
  out.mutable_v()->Add(v.begin(), v.end());
  return out;
}

// ------------------------------------------------------------------ signal
class SignalBody : public Body {
 public:
  explicit SignalBody(const msg::ModuleSpec& s)
      : shape_(param_string(s, "shape", "sine")),
        freq_(param_double(s, "freq", 1.0)),
        amp_(param_double(s, "amp", 1.0)),
        offset_(param_double(s, "offset", 0.0)),
        dim_(static_cast<int>(param_int(s, "dim", 1))) {}
  void on_tick(BodyContext& ctx) override {
    const double t = ctx.now();
    std::vector<double> v(dim_);
    for (int i = 0; i < dim_; ++i) {
      const double phase = 2 * M_PI * freq_ * t + i * M_PI / 2;
      double x = 0;
      if (shape_ == "sine") x = std::sin(phase);
      else if (shape_ == "square") x = std::sin(phase) >= 0 ? 1.0 : -1.0;
      else if (shape_ == "ramp") x = 2.0 * (freq_ * t - std::floor(freq_ * t)) - 1.0;
      else if (shape_ == "noise") x = ctx.rng().normal();
      else x = 1.0;
      v[i] = offset_ + amp_ * x;
    }
    ctx.emit(out_, make_payload(make_vector(t, v)));
  }
  void start(BodyContext& ctx) override { out_ = ctx.port("STATE.out"); }

 private:
  std::string shape_;
  double freq_, amp_, offset_;
  int dim_;
  std::size_t out_ = 0;
};

ModuleDecl declare_signal(const msg::ModuleSpec& s) {
  const auto shape = param_string(s, "shape", "sine");
  COG_REQUIRE(shape == "sine" || shape == "square" || shape == "ramp" || shape == "noise" || shape == "constant",
              s.name() << ": unknown shape '" << shape << "' (sine, square, ramp, noise, constant)");
  const long dim = param_int(s, "dim", 1);
  COG_REQUIRE(dim >= 1 && dim <= 4096, s.name() << ": dim must be 1..4096, got " << dim);
  const double rate = param_double(s, "rate", 50.0);
  COG_REQUIRE(rate > 0 && rate <= 10000, s.name() << ": rate must be in (0, 10000] Hz, got " << rate);
  param_double(s, "freq", 1.0);
  param_double(s, "amp", 1.0);
  param_double(s, "offset", 0.0);
  ModuleDecl d;
  d.ports.push_back(outport("STATE.out", vector_type(static_cast<std::uint32_t>(dim))));
  d.rate_hz = rate;
  return d;
}

// ------------------------------------------------------------ relay, lag
std::string message_type(const msg::ModuleSpec& s) {
  const auto t = param_string(s, "type", "cog.msg.Vector");
  COG_REQUIRE(google::protobuf::DescriptorPool::generated_pool()->FindMessageTypeByName(t) != nullptr,
              s.name() << ": unknown message type '" << t << "'");
  return t;
}

class RelayBody : public Body {
 public:
  void start(BodyContext& ctx) override { out_ = ctx.port("STATE.out"); }
  void on_input(BodyContext& ctx, std::size_t port) override { ctx.emit(out_, ctx.take(port)); }

 private:
  std::size_t out_ = 0;
};

ModuleDecl declare_relay(const msg::ModuleSpec& s) {
  const auto t = message_type(s);
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", type_of(t)));
  d.ports.push_back(outport("STATE.out", type_of(t)));
  return d;
}

class LagBody : public Body {
 public:
  void on_input(BodyContext& ctx, std::size_t port) override {
    const double now = ctx.now(), t = payload_time(ctx.take(port));
    if (!std::isfinite(t)) return;
    ++n_;
    arrivals_.push_back(now);
    while (!arrivals_.empty() && arrivals_.front() < now - kWindow) arrivals_.pop_front();
    lags_[static_cast<std::size_t>(n_ - 1) % lags_.size()] = now - t;
    if (n_ % 25 != 0) return;
    const std::size_t have = static_cast<std::size_t>(std::min<long>(n_, static_cast<long>(lags_.size())));
    std::vector<double> l(lags_.begin(), lags_.begin() + static_cast<std::ptrdiff_t>(have));
    std::sort(l.begin(), l.end());
    const double span = std::min(kWindow, now - first_);
    char buf[160];
    std::snprintf(buf, sizeof buf, "n=%ld rate=%.1fHz lag p50=%.3fms p99=%.3fms max=%.3fms", n_,
                  span > 0 ? static_cast<double>(arrivals_.size()) / span : 0.0, 1e3 * l[have / 2],
                  1e3 * l[std::min(have - 1, have * 99 / 100)], 1e3 * l.back());
    ctx.set_status(buf);
  }
  void start(BodyContext& ctx) override { first_ = ctx.now(); }

 private:
  static constexpr double kWindow = 5.0;  // s of arrivals the rate is over
  long n_ = 0;
  double first_ = 0;
  std::deque<double> arrivals_;
  std::vector<double> lags_ = std::vector<double>(2000, 0.0);  // the last 2000 lags (s)
};

ModuleDecl declare_lag(const msg::ModuleSpec& s) {
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", type_of(message_type(s))));
  return d;
}

// --------------------------------------------------------------- activator
class ActivatorBody : public Body {
 public:
  explicit ActivatorBody(const msg::ModuleSpec& s)
      : level_(param_double(s, "level", 1.0)), from_(param_double(s, "from", 0.0)), for_(param_double(s, "for_s", 0.0)) {}
  void start(BodyContext& ctx) override { out_ = ctx.port("AOUT.out"); }
  void on_tick(BodyContext& ctx) override {
    const double t = ctx.now();
    if (t < from_ || (for_ > 0 && t >= from_ + for_)) return;  // silence is "off"
    msg::Activation a;
    a.set_t(t);
    a.set_a(level_);
    ctx.emit(out_, make_payload(std::move(a)));
  }

 private:
  double level_, from_, for_;
  std::size_t out_ = 0;
};

ModuleDecl declare_activator(const msg::ModuleSpec& s) {
  const double level = param_double(s, "level", 1.0), from = param_double(s, "from", 0.0), dur = param_double(s, "for_s", 0.0);
  COG_REQUIRE(std::isfinite(level) && std::isfinite(from) && std::isfinite(dur) && dur >= 0,
              s.name() << ": level, from and for_s must be finite, for_s >= 0");
  ModuleDecl d;
  d.ports.push_back(outport("AOUT.out", type_of("cog.msg.Activation")));
  d.rate_hz = 50;
  return d;
}

// ------------------------------------------------------------------- pulse
// A person's touch from the page (web/): `values` (comma-separated) at 50 Hz for for_s
// robot seconds from its first tick, then one vector of zeros, then silence.
std::vector<double> pulse_values(const msg::ModuleSpec& s) {
  const auto text = param_string(s, "values", "");
  std::vector<double> v;
  std::size_t pos = 0;
  while (pos <= text.size() && !text.empty()) {
    const auto comma = std::min(text.find(',', pos), text.size());
    const auto word = text.substr(pos, comma - pos);
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    COG_REQUIRE(!word.empty() && end == word.c_str() + word.size() && std::isfinite(x),
                s.name() << ": values is a comma-separated list of numbers, got '" << text << "'");
    v.push_back(x);
    pos = comma + 1;
  }
  COG_REQUIRE(!v.empty() && v.size() <= 4096, s.name() << ": values holds 1..4096 numbers");
  return v;
}

class PulseBody : public Body {
 public:
  explicit PulseBody(const msg::ModuleSpec& s)
      : v_(pulse_values(s)), ticks_(std::max(1L, std::lround(param_double(s, "for_s", 0.5) * kPulseHz))) {}
  void start(BodyContext& ctx) override { out_ = ctx.port("STATE.out"); }
  void on_tick(BodyContext& ctx) override {
    if (sent_ > ticks_) return;
    const bool on = sent_++ < ticks_;
    ctx.emit(out_, make_payload(make_vector(ctx.now(), on ? v_ : std::vector<double>(v_.size(), 0.0))));
  }

 private:
  static constexpr double kPulseHz = 50;
  std::vector<double> v_;
  long ticks_, sent_ = 0;
  std::size_t out_ = 0;
};

ModuleDecl declare_pulse(const msg::ModuleSpec& s) {
  const auto v = pulse_values(s);
  const double dur = param_double(s, "for_s", 0.5);
  COG_REQUIRE(std::isfinite(dur) && dur > 0 && dur <= 60, s.name() << ": for_s is 0..60 s, got " << dur);
  ModuleDecl d;
  d.ports.push_back(outport("STATE.out", vector_type(static_cast<std::uint32_t>(v.size()))));
  d.rate_hz = 50;
  return d;
}

// ----------------------------------------------------------------- lowpass
class LowpassBody : public Body {
 public:
  explicit LowpassBody(const msg::ModuleSpec& s) : tau_(param_double(s, "tau", 0.2)) {}
  void start(BodyContext& ctx) override {
    in_ = ctx.port("STATE.in");
    out_ = ctx.port("STATE.out");
    y_ = read_vector_param(ctx.params());
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    if (!payload_values(ctx.take(port), t, v)) return;
    if (y_.size() != v.size()) {
      y_ = v;
    } else {
      const double a = 1.0 - std::exp(-std::max(0.0, t - t_) / tau_);
      for (size_t i = 0; i < v.size(); ++i) y_[i] += a * (v[i] - y_[i]);
    }
    t_ = t;
    ctx.emit(out_, make_payload(make_vector(t, y_)));
  }

 private:
  double tau_;
  double t_ = 0;
  std::vector<double> y_;
  std::size_t in_ = 0, out_ = 0;
};

ModuleDecl declare_lowpass(const msg::ModuleSpec& s) {
  const double tau = param_double(s, "tau", 0.2);
  COG_REQUIRE(tau > 0, s.name() << ": tau must be positive, got " << tau);
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(0)));
  d.ports.push_back(outport("STATE.out", vector_type(0)));
  return d;
}

// ------------------------------------------------------------- accumulator
class AccumulatorBody : public Body {
 public:
  void start(BodyContext& ctx) override {
    out_ = ctx.port("STATE.sum");
    sum_ = read_vector_param(ctx.params());
    report(ctx);
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    if (!payload_values(ctx.take(port), t, v)) return;
    if (sum_.size() != v.size()) sum_.assign(v.size(), 0.0);
    for (size_t i = 0; i < v.size(); ++i) sum_[i] += v[i];
    ctx.save_params(write_vector_param(sum_));
    report(ctx);
    ctx.emit(out_, make_payload(make_vector(t, sum_)));
  }

 private:
  void report(BodyContext& ctx) {
    std::string s = "sum=";
    for (size_t i = 0; i < sum_.size(); ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.6g", i ? "," : "", sum_[i]);
      s += buf;
    }
    ctx.set_status(s);
  }
  std::vector<double> sum_;
  std::size_t out_ = 0;
};

ModuleDecl declare_accumulator(const msg::ModuleSpec&) {
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(0)));
  d.ports.push_back(outport("STATE.sum", vector_type(0)));
  return d;
}

// ---------------------------------------------------------------- recorder
class RecorderBody : public Body {
 public:
  explicit RecorderBody(const msg::ModuleSpec& s) : path_(param_string(s, "file", "")) {}
  void start(BodyContext& ctx) override {
    f_.open(path_, std::ios::app);
    COG_REQUIRE(f_, ctx.spec().name() << ": cannot open " << path_ << " for writing");
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    const Payload& p = ctx.take(port);
    if (payload_values(p, t, v)) {
      f_ << t;
      for (double x : v) f_ << ',' << x;
      f_ << '\n';
    } else {
      f_ << payload_time(p) << ",\"" << payload_to_text(p) << "\"\n";
    }
    f_.flush();
  }

 private:
  std::string path_;
  std::ofstream f_;
};

ModuleDecl declare_recorder(const msg::ModuleSpec& s) {
  COG_REQUIRE(!param_string(s, "file", "").empty(), s.name() << ": recorder needs file=PATH");
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(0)));
  d.detached = true;  // blocking file I/O stays off the shared scheduler
  return d;
}

// --------------------------------------------------------------------- age
class AgeBody : public Body {
 public:
  explicit AgeBody(const msg::ModuleSpec& s)
      : rate_(param_double(s, "rate", 1.0)), start_days_(param_double(s, "start_days", 0.0)) {}
  void start(BodyContext& ctx) override {
    out_ = ctx.port("STATE.age");
    adjust_ = ctx.port("CTL.adjust");
    age_days_ = ctx.params().empty() ? start_days_ : read_double_param(ctx.params(), start_days_);
    last_t_ = ctx.now();
  }
  void on_tick(BodyContext& ctx) override {
    advance(ctx);
    msg::Vector v;
    v.set_t(ctx.now());
    v.add_v(age_days_);
    ctx.emit(out_, make_payload(std::move(v)));
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    if (port != adjust_ || !payload_values(ctx.take(port), t, v) || v.size() != 1 || !std::isfinite(v[0])) return;
    advance(ctx);
    age_days_ = std::max(0.0, age_days_ + v[0]);
    remember(ctx);
  }

 private:
  void advance(BodyContext& ctx) {
    const double t = ctx.now();
    age_days_ += rate_ * (t - last_t_) / 86400.0;
    last_t_ = t;
    remember(ctx);
  }
  void remember(BodyContext& ctx) {
    ctx.save_params(write_double_param(age_days_));
    char buf[48];
    std::snprintf(buf, sizeof buf, "age=%.6f days", age_days_);
    ctx.set_status(buf);
  }
  double rate_, start_days_;
  double age_days_ = 0, last_t_ = 0;
  std::size_t out_ = 0, adjust_ = 0;
};

ModuleDecl declare_age(const msg::ModuleSpec& s) {
  const double rate = param_double(s, "rate", 1.0);
  COG_REQUIRE(rate >= 0 && rate <= 1e7, s.name() << ": rate must be in [0, 1e7], got " << rate);
  COG_REQUIRE(param_double(s, "start_days", 0.0) >= 0, s.name() << ": start_days must be >= 0");
  ModuleDecl d;
  d.ports.push_back(outport("STATE.age", vector_type(1, {"days"})));
  d.ports.push_back(inport("CTL.adjust", vector_type(1, {"days"})));
  d.rate_hz = 1.0;
  return d;
}

// ---------------------------------------------------------------- sequence
// The next number is kept in parameter memory: a restarted body goes on from it.
class SequenceBody : public Body {
 public:
  void start(BodyContext& ctx) override {
    out_ = ctx.port("STATE.out");
    next_ = read_double_param(ctx.params(), 0.0);
  }
  void on_tick(BodyContext& ctx) override {
    ctx.emit(out_, make_payload(make_vector(ctx.now(), {next_})));
    next_ += 1;
    ctx.save_params(write_double_param(next_));
    ctx.set_status("next=" + std::to_string(static_cast<std::uint64_t>(next_)));
  }

 private:
  double next_ = 0;
  std::size_t out_ = 0;
};

ModuleDecl declare_sequence(const msg::ModuleSpec& s) {
  const double rate = param_double(s, "rate", 50.0);
  COG_REQUIRE(rate > 0 && rate <= 10000, s.name() << ": rate must be in (0, 10000] Hz, got " << rate);
  ModuleDecl d;
  d.ports.push_back(outport("STATE.out", vector_type(1, {"seq"})));
  d.rate_hz = rate;
  return d;
}

// ---------------------------------------------------------- sequence_check
// Values that are not whole numbers in [0, 2^53] are ignored (counted as refused). With
// file=PATH each number received is also appended to PATH as a line, written straight to
// the kernel (O_APPEND, no user-space buffer): a record of the arrivals that outlives a
// SIGKILL of the node and the roll-back of its tally to a checkpoint (the chaos run).
class SequenceCheckBody : public Body {
 public:
  explicit SequenceCheckBody(const msg::ModuleSpec& s) : path_(param_string(s, "file", "")) {}
  ~SequenceCheckBody() override {
    if (fd_ >= 0) ::close(fd_);
  }
  void start(BodyContext& ctx) override {
    if (!path_.empty()) {
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
      COG_REQUIRE(fd_ >= 0, ctx.spec().name() << ": cannot open " << path_ << " for appending");
    }
    in_ = ctx.port("STATE.in");
    out_ = ctx.port("STATE.stats");
    const auto kept = read_vector_param(ctx.params());
    if (kept.size() == SequenceTally::Counts{}.size() + 1) {
      SequenceTally::Counts c;
      for (std::size_t i = 0; i < c.size(); ++i) c[i] = static_cast<std::uint64_t>(kept[i]);
      tally_ = SequenceTally::resume(c);
      refused_ = static_cast<std::uint64_t>(kept.back());
    }
    report(ctx);
  }
  void on_input(BodyContext& ctx, std::size_t port) override {
    double t;
    std::vector<double> v;
    if (port != in_ || !payload_values(ctx.take(port), t, v)) return;
    if (v.size() == 1 && v[0] >= 0 && v[0] <= 9007199254740992.0 && v[0] == std::floor(v[0])) {
      tally_.see(static_cast<std::uint64_t>(v[0]));
      if (fd_ >= 0) {
        const auto line = std::to_string(static_cast<std::uint64_t>(v[0])) + "\n";
        (void)!::write(fd_, line.data(), line.size());  // one write: whole lines only
      }
    } else
      ++refused_;
    std::vector<double> kept;
    for (auto c : tally_.counts()) kept.push_back(static_cast<double>(c));
    kept.push_back(static_cast<double>(refused_));
    ctx.save_params(write_vector_param(kept));
    report(ctx);
    kept.pop_back();
    ctx.emit(out_, make_payload(make_vector(t, kept)));
  }

 private:
  void report(BodyContext& ctx) { ctx.set_status(tally_.summary() + " refused=" + std::to_string(refused_)); }
  SequenceTally tally_;
  std::uint64_t refused_ = 0;
  std::size_t in_ = 0, out_ = 0;
  std::string path_;
  int fd_ = -1;
};

ModuleDecl declare_sequence_check(const msg::ModuleSpec& s) {
  const std::filesystem::path file = param_string(s, "file", "");
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  COG_REQUIRE(file.empty() || std::filesystem::is_directory(dir),
              s.name() << ": file=" << file.string() << ": no folder " << dir.string());
  ModuleDecl d;
  d.ports.push_back(inport("STATE.in", vector_type(1, {"seq"})));
  d.ports.push_back(outport("STATE.stats", vector_type(5, {"received", "lost", "duplicated", "reordered", "highest"})));
  return d;
}

template <class B>
ModuleKind kind(std::string name, std::string desc, ModuleDecl (*declare)(const msg::ModuleSpec&)) {
  return ModuleKind{std::move(name), std::move(desc), declare,
                    [](const msg::ModuleSpec& s) -> std::unique_ptr<Body> {
                      if constexpr (std::is_constructible_v<B, const msg::ModuleSpec&>)
                        return std::make_unique<B>(s);
                      else
                        return std::make_unique<B>();
                    }};
}

}  // namespace

void register_generic_kinds(KindRegistry& reg) {
  reg.add(kind<SignalBody>("signal", "signal source: sine, square, ramp, noise or constant", declare_signal));
  reg.add(kind<LowpassBody>("lowpass", "first-order low-pass filter (tau s)", declare_lowpass));
  reg.add(kind<AccumulatorBody>("accumulator", "running sum kept in parameter memory", declare_accumulator));
  reg.add(kind<RecorderBody>("recorder", "writes port streams to a file", declare_recorder));
  reg.add(kind<AgeBody>("age", "the robot's age in days, broadcast each robot-second", declare_age));
  reg.add(kind<RelayBody>("relay", "passes STATE.in to STATE.out unchanged (type=MESSAGE)", declare_relay));
  reg.add(kind<LagBody>("lag", "arrival rate and age of a stream's messages (type=MESSAGE)", declare_lag));
  reg.add(kind<ActivatorBody>("activator", "a 50 Hz Activation while on (drive an actor's ACT.in by hand)", declare_activator));
  reg.add(kind<PulseBody>("pulse", "values for for_s seconds, then zeros (a touch from the page)", declare_pulse));
  reg.add(kind<SequenceBody>("sequence", "numbers 0, 1, 2, ... at a fixed rate (loss accounting)", declare_sequence));
  reg.add(kind<SequenceCheckBody>("sequence_check", "counts received, lost, duplicated, reordered numbers (file=PATH: appends each)",
                                  declare_sequence_check));
}

std::vector<msg::ModuleSpec> example_network_modules() {
  auto spec = [](std::string kind, std::string name, std::map<std::string, std::string> params) {
    msg::ModuleSpec s;
    s.set_kind(std::move(kind));
    s.set_name(std::move(name));
    for (auto& [k, v] : params) (*s.mutable_params())[k] = v;
    return s;
  };
  return {
      spec("signal", "example/sine", {{"shape", "sine"}, {"freq", "0.5"}, {"dim", "2"}, {"rate", "50"}}),
      spec("signal", "example/noise", {{"shape", "noise"}, {"amp", "0.1"}, {"dim", "2"}, {"rate", "20"}}),
      spec("lowpass", "example/smooth", {{"tau", "0.3"}}),
      spec("accumulator", "example/sum", {}),
      spec("age", "age", {{"rate", "1"}}),
  };
}

std::vector<msg::Connection> example_network_connections() {
  auto conn = [](std::string sm, std::string sp, std::string dm, std::string dp) {
    msg::Connection c;
    c.set_src_module(std::move(sm));
    c.set_src_port(std::move(sp));
    c.set_dst_module(std::move(dm));
    c.set_dst_port(std::move(dp));
    return c;
  };
  return {
      conn("example/sine", "STATE.out", "example/smooth", "STATE.in"),
      conn("example/smooth", "STATE.out", "example/sum", "STATE.in"),
      conn("example/noise", "STATE.out", "example/sum", "STATE.in"),
  };
}

}  // namespace cog::actors
