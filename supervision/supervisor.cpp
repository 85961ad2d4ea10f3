#include "supervision/supervisor.hpp"

#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <unordered_map>
#include <utility>

#include <caf/all.hpp>

#include "common/check.hpp"
#include "supervision/restart_intensity.hpp"

namespace cog::supervision {

// -- errors ------------------------------------------------------------------------------

std::string to_string(SupError x) {
  switch (x) {
    case SupError::none: return "none";
    case SupError::duplicate_id: return "duplicate_id";
    case SupError::unknown_id: return "unknown_id";
    case SupError::already_running: return "already_running";
    case SupError::restarting: return "restarting";
    case SupError::invalid_spec: return "invalid_spec";
    case SupError::invalid_flags: return "invalid_flags";
    case SupError::not_supported: return "not_supported";
    case SupError::start_failed: return "start_failed";
    case SupError::max_restart_intensity: return "max_restart_intensity";
  }
  return "?";
}

caf::error make_error(SupError x) { return caf::error{static_cast<uint8_t>(x), sup_error_category}; }

caf::error make_error(SupError x, std::string text) {
  return caf::error{static_cast<uint8_t>(x), sup_error_category, caf::make_message(std::move(text))};
}

bool is_error(const caf::error& err, SupError x) {
  if (!err) return x == SupError::none;
  return err.category() == sup_error_category && err.code() == static_cast<uint8_t>(x);
}

std::string error_text(const caf::error& err) {
  if (!err) return {};
  const auto& ctx = err.context();
  if (ctx.size() == 1 && ctx.match_element<std::string>(0)) return ctx.get_as<std::string>(0);
  return {};
}

ExitKind classify_exit(const caf::error& reason) {
  if (!reason) return ExitKind::normal;
  if (reason == caf::exit_reason::user_shutdown) return ExitKind::shutdown;
  return ExitKind::crash;
}

// -- specs -------------------------------------------------------------------------------

void validate(const ChildSpec& spec, bool dynamic_template) {
  COG_REQUIRE(!spec.id.empty(), "child spec: id must not be empty");
  if (dynamic_template)
    COG_REQUIRE(static_cast<bool>(spec.start_with_args),
                "child spec '" << spec.id << "': a simple_one_for_one template needs start_with_args");
  else
    COG_REQUIRE(static_cast<bool>(spec.start), "child spec '" << spec.id << "': start function missing");
  if (spec.shutdown.mode == ShutdownMode::timeout)
    COG_REQUIRE(spec.shutdown.timeout.count() > 0,
                "child spec '" << spec.id << "': shutdown timeout must be > 0 (use brutal_kill or infinity)");
}

ChildSpec worker(std::string id, StartFn start, RestartType restart, ShutdownPolicy shutdown) {
  ChildSpec s;
  s.id = std::move(id);
  s.start = std::move(start);
  s.restart = restart;
  s.shutdown = shutdown;
  s.type = ChildType::worker;
  return s;
}

namespace {

void validate_all(const SupervisorFlags& flags, const std::vector<ChildSpec>& children) {
  validate(flags);
  if (flags.strategy == Strategy::simple_one_for_one) {
    COG_REQUIRE(children.size() == 1, "supervisor '" << flags.name
                                                     << "': simple_one_for_one needs exactly one template spec, got "
                                                     << children.size());
    validate(children.front(), true);
    return;
  }
  for (std::size_t i = 0; i < children.size(); ++i) {
    validate(children[i]);
    for (std::size_t j = 0; j < i; ++j)
      COG_REQUIRE(children[j].id != children[i].id,
                  "supervisor '" << flags.name << "': duplicate child id '" << children[i].id << "'");
  }
}

// Internal messages.
using shutdown_timeout_atom = caf::atom_constant<caf::atom("sdtimeout")>;
using try_again_atom = caf::atom_constant<caf::atom("tryagain")>;
using init_failed_atom = caf::atom_constant<caf::atom("initfailed")>;

/// One child as the supervisor tracks it.
struct Slot {
  ChildSpec spec;
  caf::message args;        // simple_one_for_one: arguments of start_child
  caf::actor actor;         // invalid while not running
  uint32_t restarts = 0;
  uint64_t generation = 0;  // increments on every start
  bool restarting = false;  // a retry of a failed restart is pending
  bool stopping = false;    // we asked it to exit and wait for its exit message
  bool dynamic = false;     // made from the simple_one_for_one template
};

struct PendingDeath {
  uint64_t seq;
  uint64_t generation;
  caf::error reason;
};

class Supervisor : public caf::event_based_actor {
 public:
  Supervisor(caf::actor_config& cfg, SupervisorFlags flags, std::vector<ChildSpec> children)
      : caf::event_based_actor(cfg),
        flags_(std::move(flags)),
        initial_(std::move(children)),
        intensity_(flags_.max_restarts, flags_.period_s) {}

  const char* name() const override { return "cog_supervisor"; }

  caf::behavior make_behavior() override {
    set_exit_handler([this](caf::exit_msg& m) { on_exit(m); });
    set_down_handler([this](caf::down_msg& m) { on_down(m); });
    // Children are monitored, not linked (a link vanishes when we send the child an exit).
    // Whatever ends this supervisor, even an untrappable kill, takes the children along.
    attach_functor([live = live_](const caf::error& reason) {
      auto why = reason ? reason : caf::error{caf::exit_reason::user_shutdown};
      for (const auto& [addr, seq] : *live)
        if (auto ptr = caf::actor_cast<caf::strong_actor_ptr>(addr))
          ptr->enqueue(nullptr, caf::make_message_id(), caf::make_message(caf::exit_msg{caf::actor_addr{}, why}),
                       nullptr);
    });
    if (flags_.strategy == Strategy::simple_one_for_one) {
      template_ = std::move(initial_.front());
    } else {
      for (auto& spec : initial_) {
        auto seq = next_seq_++;
        Slot slot;
        slot.spec = std::move(spec);
        auto started = invoke_start(slot);
        if (!started) {
          init_error_ = make_error(SupError::start_failed, "supervisor '" + flags_.name + "': initial child '" +
                                                               slot.spec.id + "' failed to start: " +
                                                               error_text(started.error()));
          send<caf::message_priority::high>(me(), init_failed_atom::value);
          break;
        }
        auto& s = slots_.emplace(seq, std::move(slot)).first->second;
        by_id_.emplace(s.spec.id, seq);
        adopt(seq, s, std::move(*started));
      }
    }
    initial_.clear();
    idle_ = idle_behavior();
    stopping_ = stopping_behavior();
    return idle_;
  }

 private:
  // -- behaviors ---------------------------------------------------------------------------

  caf::behavior idle_behavior() {
    return {
      [this](start_child_atom, ChildSpec& spec) -> caf::result<std::string, caf::actor> {
        return start_static(std::move(spec));
      },
      [this](start_child_atom, caf::message& args) -> caf::result<std::string, caf::actor> {
        return start_dynamic(std::string{}, std::move(args));
      },
      [this](start_child_atom, std::string& id, caf::message& args) -> caf::result<std::string, caf::actor> {
        return start_dynamic(std::move(id), std::move(args));
      },
      [this](terminate_child_atom, const std::string& id) -> caf::result<caf::ok_atom> {
        return terminate_child(id);
      },
      [this](restart_child_atom, const std::string& id) -> caf::result<caf::actor> { return restart_child(id); },
      [this](delete_child_atom, const std::string& id) -> caf::result<caf::ok_atom> { return delete_child(id); },
      [this](which_children_atom) { return which_children(); },
      [this](count_children_atom) { return count_children(); },
      [this](tree_atom) -> caf::result<TreeNode> { return tree(); },
      [this](shutdown_timeout_atom, uint64_t token) { on_shutdown_timeout(token); },
      [this](try_again_atom, uint64_t seq) { on_try_again(seq); },
      [this](init_failed_atom) { begin_shutdown(init_error_); },
    };
  }

  // While stopping children only the stop timeouts are handled; everything else waits.
  caf::behavior stopping_behavior() {
    return {
      [this](shutdown_timeout_atom, uint64_t token) { on_shutdown_timeout(token); },
    };
  }

  // -- helpers -----------------------------------------------------------------------------

  caf::actor me() { return caf::actor_cast<caf::actor>(this); }

  double now_s() { return std::chrono::duration<double>(clock().now().time_since_epoch()).count(); }

  Slot* find(uint64_t seq) {
    auto it = slots_.find(seq);
    return it == slots_.end() ? nullptr : &it->second;
  }

  // Calls the start function; nothing is changed here.
  caf::expected<caf::actor> invoke_start(const Slot& slot) {
    caf::actor child;
    try {
      child = slot.dynamic ? slot.spec.start_with_args(this, slot.args) : slot.spec.start(this);
    } catch (const std::exception& e) {
      return make_error(SupError::start_failed, "start of '" + slot.spec.id + "' threw: " + e.what());
    } catch (...) {
      return make_error(SupError::start_failed, "start of '" + slot.spec.id + "' threw a non-standard exception");
    }
    if (!child)
      return make_error(SupError::start_failed, "start of '" + slot.spec.id + "' returned an invalid actor");
    if (child.address() == address() || live_->count(child.address()) != 0)
      return make_error(SupError::start_failed,
                        "start of '" + slot.spec.id + "' returned an actor that is already supervised here");
    return child;
  }

  // Makes `child` the running actor of slot `seq`.
  void adopt(uint64_t seq, Slot& slot, caf::actor child) {
    live_->emplace(child.address(), seq);
    monitor(child);
    unlink_from(child);  // in case the start function linked it: a link would turn its death into a shutdown order
    slot.actor = std::move(child);
    slot.generation++;
    slot.restarting = false;
  }

  void remove(uint64_t seq) {
    auto it = slots_.find(seq);
    if (it == slots_.end()) return;
    if (it->second.actor) {
      demonitor(it->second.actor);
      live_->erase(it->second.actor.address());
    }
    by_id_.erase(it->second.spec.id);
    slots_.erase(it);
  }

  // Views in start order plus the seq of each position.
  std::vector<ChildView> views(std::vector<uint64_t>& seqs) const {
    std::vector<ChildView> v;
    v.reserve(slots_.size());
    seqs.clear();
    for (const auto& [seq, slot] : slots_) {
      v.push_back({slot.spec.restart, static_cast<bool>(slot.actor)});
      seqs.push_back(seq);
    }
    return v;
  }

  // -- requests ----------------------------------------------------------------------------

  caf::result<std::string, caf::actor> start_static(ChildSpec spec) {
    if (flags_.strategy == Strategy::simple_one_for_one)
      return make_error(SupError::not_supported, "supervisor '" + flags_.name +
                                                     "' is simple_one_for_one: start_child takes arguments, not a spec");
    try {
      validate(spec);
    } catch (const InputError& e) {
      return make_error(SupError::invalid_spec, e.what());
    }
    if (by_id_.count(spec.id) != 0)
      return make_error(SupError::duplicate_id,
                        "supervisor '" + flags_.name + "' has a child '" + spec.id + "' already");
    Slot slot;
    slot.spec = std::move(spec);
    auto started = invoke_start(slot);
    if (!started) return std::move(started.error());
    auto seq = next_seq_++;
    auto& s = slots_.emplace(seq, std::move(slot)).first->second;
    by_id_.emplace(s.spec.id, seq);
    adopt(seq, s, *started);
    return {s.spec.id, s.actor};
  }

  // `id` empty: "<template id>/<n>".
  caf::result<std::string, caf::actor> start_dynamic(std::string id, caf::message args) {
    if (flags_.strategy != Strategy::simple_one_for_one)
      return make_error(SupError::not_supported, "supervisor '" + flags_.name + "' is " +
                                                     to_string(flags_.strategy) +
                                                     ": start_child takes a ChildSpec, not arguments");
    const bool named = !id.empty();
    if (!named) id = template_.id + "/" + std::to_string(dynamic_count_ + 1);
    if (by_id_.count(id) != 0)
      return make_error(SupError::duplicate_id, "supervisor '" + flags_.name + "' has a child '" + id + "' already");
    Slot slot;
    slot.spec = template_;
    slot.spec.id = std::move(id);
    slot.args = std::move(args);
    slot.dynamic = true;
    auto started = invoke_start(slot);
    if (!started) return std::move(started.error());
    if (!named) ++dynamic_count_;
    auto seq = next_seq_++;
    auto& s = slots_.emplace(seq, std::move(slot)).first->second;
    by_id_.emplace(s.spec.id, seq);
    adopt(seq, s, *started);
    return {s.spec.id, s.actor};
  }

  caf::error unknown(const std::string& id) {
    return make_error(SupError::unknown_id, "supervisor '" + flags_.name + "' has no child '" + id + "'");
  }

  caf::result<caf::ok_atom> terminate_child(const std::string& id) {
    auto it = by_id_.find(id);
    if (it == by_id_.end()) return unknown(id);
    auto seq = it->second;
    auto& slot = slots_.at(seq);
    const bool drop = slot.dynamic || slot.spec.restart == RestartType::temporary;
    slot.restarting = false;
    if (!slot.actor) {
      if (drop) remove(seq);
      return caf::ok_atom::value;
    }
    auto rp = make_response_promise<caf::ok_atom>();
    stop_then({seq}, [this, seq, drop, rp]() mutable {
      if (drop) remove(seq);
      rp.deliver(caf::ok_atom::value);
    });
    return rp;
  }

  caf::result<caf::actor> restart_child(const std::string& id) {
    if (flags_.strategy == Strategy::simple_one_for_one)
      return make_error(SupError::not_supported,
                        "supervisor '" + flags_.name + "' is simple_one_for_one: restart_child does not apply");
    auto it = by_id_.find(id);
    if (it == by_id_.end()) return unknown(id);
    auto seq = it->second;
    auto& slot = slots_.at(seq);
    if (slot.actor) return make_error(SupError::already_running, "child '" + id + "' is running");
    auto started = invoke_start(slot);
    if (!started) return std::move(started.error());
    adopt(seq, slot, *started);
    slot.restarts++;
    return slot.actor;
  }

  caf::result<caf::ok_atom> delete_child(const std::string& id) {
    if (flags_.strategy == Strategy::simple_one_for_one)
      return make_error(SupError::not_supported,
                        "supervisor '" + flags_.name + "' is simple_one_for_one: delete_child does not apply");
    auto it = by_id_.find(id);
    if (it == by_id_.end()) return unknown(id);
    auto& slot = slots_.at(it->second);
    if (slot.actor) return make_error(SupError::already_running, "child '" + id + "' is running");
    if (slot.restarting) return make_error(SupError::restarting, "child '" + id + "' is being restarted");
    remove(it->second);
    return caf::ok_atom::value;
  }

  std::vector<ChildInfo> which_children() const {
    std::vector<ChildInfo> out;
    out.reserve(slots_.size());
    for (const auto& [seq, s] : slots_) out.push_back({s.spec.id, s.actor, s.spec.type, s.spec.restart, s.restarts});
    return out;
  }

  ChildCounts count_children() const {
    ChildCounts c;
    for (const auto& [seq, s] : slots_) {
      c.specs++;
      if (s.actor) c.active++;
      if (s.spec.type == ChildType::supervisor) c.supervisors++;
      else c.workers++;
    }
    return c;
  }

  TreeNode leaf(const Slot& s) const {
    TreeNode n;
    n.id = s.spec.id;
    n.kind = to_string(s.spec.type);
    n.restart = to_string(s.spec.restart);
    n.restarts = s.restarts;
    n.running = static_cast<bool>(s.actor);
    return n;
  }

  caf::result<TreeNode> tree() {
    struct Gather {
      TreeNode root;
      std::size_t pending = 0;
    };
    auto g = std::make_shared<Gather>();
    g->root.id = flags_.name;
    g->root.kind = "supervisor";
    g->root.strategy = to_string(flags_.strategy);
    g->root.running = true;
    std::vector<std::pair<std::size_t, caf::actor>> ask;
    for (const auto& [seq, s] : slots_) {
      g->root.children.push_back(leaf(s));
      if (s.spec.type == ChildType::supervisor && s.actor) ask.emplace_back(g->root.children.size() - 1, s.actor);
    }
    if (ask.empty()) return g->root;
    auto rp = make_response_promise<TreeNode>();
    g->pending = ask.size();
    auto timeout = std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(flags_.tree_timeout_s));
    for (auto& [idx, child] : ask) {
      auto i = idx;
      request(child, timeout, tree_atom::value)
          .then(
              [g, i, rp](TreeNode& sub) mutable {
                auto& n = g->root.children[i];
                n.strategy = sub.strategy;
                n.children = std::move(sub.children);
                if (--g->pending == 0) rp.deliver(std::move(g->root));
              },
              [this, g, i, rp](caf::error& err) mutable {
                g->root.children[i].note = "no tree: " + home_system().render(err);
                if (--g->pending == 0) rp.deliver(std::move(g->root));
              });
    }
    return rp;
  }

  // -- child exits -------------------------------------------------------------------------

  // An exit message: from the parent, a link or send_exit. Non-normal means shut down.
  // (A child wrongly spawned linked to us also sends one; its down message counts.)
  void on_exit(caf::exit_msg& m) {
    if (!m.reason || live_->count(m.source) != 0) return;
    request_shutdown(std::move(m.reason));
  }

  // A child ended (down messages arrive exactly once per monitored child).
  void on_down(caf::down_msg& m) {
    auto it = live_->find(m.source);
    if (it == live_->end()) return;  // removed meanwhile
    auto seq = it->second;
    live_->erase(it);
    auto& slot = slots_.at(seq);
    slot.actor = nullptr;
    if (slot.stopping) {
      slot.stopping = false;
      if (have_current_ && current_ == seq) {
        have_current_ = false;
        advance_stop();
      }
      return;
    }
    if (shutting_down_) return;
    if (in_phase_) {
      pending_deaths_.push_back({seq, slot.generation, std::move(m.reason)});
      return;
    }
    handle_death(seq, classify_exit(m.reason));
  }

  void handle_death(uint64_t seq, ExitKind kind) {
    if (flags_.strategy == Strategy::one_for_one || flags_.strategy == Strategy::simple_one_for_one) {
      // Fast path, the same decision as plan_restart without building views.
      auto& slot = slots_.at(seq);
      if (!should_restart(slot.spec.restart, kind)) {
        if (slot.dynamic || slot.spec.restart == RestartType::temporary) remove(seq);
        return;
      }
      if (!intensity_.record(now_s())) {
        give_up();
        return;
      }
      start_one(seq);
      return;
    }
    std::vector<uint64_t> seqs;
    auto v = views(seqs);
    std::size_t idx = 0;
    while (seqs[idx] != seq) ++idx;
    auto plan = plan_restart(flags_.strategy, v, idx, kind);
    if (!plan.restart) {
      for (auto i : plan.remove) remove(seqs[i]);
      if (auto* s = find(seq); s != nullptr && s->dynamic) remove(seq);  // dynamic children are dropped once down
      return;
    }
    if (!intensity_.record(now_s())) {
      give_up();
      return;
    }
    execute(plan, seqs);
  }

  void give_up() {
    begin_shutdown(make_error(SupError::max_restart_intensity,
                              "supervisor '" + flags_.name + "': more than " + std::to_string(flags_.max_restarts) +
                                  " restarts within " + std::to_string(flags_.period_s) + " s"));
  }

  void execute(const RestartPlan& plan, const std::vector<uint64_t>& seqs) {
    std::vector<uint64_t> start;
    start.reserve(plan.start.size());
    for (auto i : plan.start) start.push_back(seqs[i]);
    if (plan.stop.empty()) {
      for (auto i : plan.remove) remove(seqs[i]);
      start_in_order(start);
      return;
    }
    std::vector<uint64_t> stop, drop;
    for (auto i : plan.stop) stop.push_back(seqs[i]);
    for (auto i : plan.remove) drop.push_back(seqs[i]);
    stop_then(std::move(stop), [this, start = std::move(start), drop = std::move(drop)] {
      for (auto s : drop) remove(s);
      if (shutdown_requested_) return;
      start_in_order(start);
    });
  }

  // Starts the given children in order; the first failure is retried later (OTP's
  // try_again_restart) and the rest wait for that retry.
  void start_in_order(const std::vector<uint64_t>& seqs) {
    for (auto seq : seqs)
      if (!start_one(seq)) return;
  }

  // (Re)starts one child if it is not running; false if its start failed (retry scheduled).
  bool start_one(uint64_t seq) {
    auto* slot = find(seq);
    if (slot == nullptr || slot->actor) return true;
    auto started = invoke_start(*slot);
    if (!started) {
      slot->restarting = true;
      send(me(), try_again_atom::value, seq);
      return false;
    }
    adopt(seq, *slot, std::move(*started));
    slot->restarts++;
    return true;
  }

  void on_try_again(uint64_t seq) {
    auto* slot = find(seq);
    if (shutting_down_ || slot == nullptr || !slot->restarting || slot->actor) return;
    if (!intensity_.record(now_s())) {
      give_up();
      return;
    }
    std::vector<uint64_t> seqs;
    auto v = views(seqs);
    std::size_t idx = 0;
    while (seqs[idx] != seq) ++idx;
    execute(plan_restart(flags_.strategy, v, idx, ExitKind::crash), seqs);
  }

  // -- stopping children -------------------------------------------------------------------

  // Stops `seqs` one at a time in the given order, then calls `done`.
  void stop_then(std::vector<uint64_t> seqs, std::function<void()> done) {
    COG_CHECK(!in_phase_, "supervisor '" << flags_.name << "': nested stop phase");
    in_phase_ = true;
    stop_queue_.assign(seqs.begin(), seqs.end());
    on_stopped_ = std::move(done);
    become(stopping_);
    set_default_handler(caf::skip);
    advance_stop();
  }

  void advance_stop() {
    while (!stop_queue_.empty()) {
      auto seq = stop_queue_.front();
      stop_queue_.pop_front();
      auto* slot = find(seq);
      if (slot == nullptr || !slot->actor) continue;
      slot->stopping = true;
      slot->restarting = false;
      current_ = seq;
      have_current_ = true;
      ++stop_token_;
      switch (slot->spec.shutdown.mode) {
        case ShutdownMode::brutal_kill: send_exit(slot->actor, caf::exit_reason::kill); break;
        case ShutdownMode::timeout:
          send_exit(slot->actor, caf::exit_reason::user_shutdown);
          delayed_send(me(), slot->spec.shutdown.timeout, shutdown_timeout_atom::value, stop_token_);
          break;
        case ShutdownMode::infinity: send_exit(slot->actor, caf::exit_reason::user_shutdown); break;
      }
      return;
    }
    finish_phase();
  }

  void on_shutdown_timeout(uint64_t token) {
    if (!have_current_ || token != stop_token_) return;  // that child exited in time
    auto* slot = find(current_);
    if (slot != nullptr && slot->actor) send_exit(slot->actor, caf::exit_reason::kill);
  }

  void finish_phase() {
    in_phase_ = false;
    set_default_handler(caf::print_and_drop);
    become(idle_);  // a behavior change makes CAF retry the skipped messages
    auto done = std::move(on_stopped_);
    on_stopped_ = nullptr;
    if (done) done();
    // What arrived meanwhile, in order; any of it may open a new phase.
    if (shutdown_requested_ && !shutting_down_) {
      begin_shutdown(std::move(shutdown_reason_));
      return;
    }
    while (!in_phase_ && !shutting_down_ && !pending_deaths_.empty()) {
      auto d = std::move(pending_deaths_.front());
      pending_deaths_.pop_front();
      auto* slot = find(d.seq);
      if (slot == nullptr || slot->actor || slot->generation != d.generation) continue;  // restarted or dropped since
      handle_death(d.seq, classify_exit(d.reason));
    }
  }

  void request_shutdown(caf::error reason) {
    if (shutting_down_) return;
    if (in_phase_) {
      if (!shutdown_requested_) {
        shutdown_requested_ = true;
        shutdown_reason_ = std::move(reason);
      }
      return;
    }
    begin_shutdown(std::move(reason));
  }

  void begin_shutdown(caf::error reason) {
    shutting_down_ = true;
    std::vector<uint64_t> seqs;
    auto v = views(seqs);
    std::vector<uint64_t> order;
    for (auto i : shutdown_order(v)) order.push_back(seqs[i]);
    stop_then(std::move(order), [this, reason = std::move(reason)]() mutable { quit(std::move(reason)); });
  }

  // -- state -------------------------------------------------------------------------------

  SupervisorFlags flags_;
  std::vector<ChildSpec> initial_;
  ChildSpec template_;  // simple_one_for_one
  RestartIntensity intensity_;
  caf::error init_error_;
  caf::behavior idle_;      // normal operation
  caf::behavior stopping_;  // while children are being stopped

  std::map<uint64_t, Slot> slots_;  // start order
  std::unordered_map<std::string, uint64_t> by_id_;
  // Running children by address; shared with the cleanup functor.
  std::shared_ptr<std::unordered_map<caf::actor_addr, uint64_t>> live_ =
      std::make_shared<std::unordered_map<caf::actor_addr, uint64_t>>();
  uint64_t next_seq_ = 0;
  uint64_t dynamic_count_ = 0;

  // Stop phase.
  bool in_phase_ = false;
  std::deque<uint64_t> stop_queue_;
  std::function<void()> on_stopped_;
  uint64_t current_ = 0;
  bool have_current_ = false;
  uint64_t stop_token_ = 0;
  std::deque<PendingDeath> pending_deaths_;
  bool shutdown_requested_ = false;
  caf::error shutdown_reason_;
  bool shutting_down_ = false;
};

}  // namespace

// -- spawning ----------------------------------------------------------------------------

caf::actor spawn_supervisor(caf::actor_system& sys, SupervisorFlags flags, std::vector<ChildSpec> children) {
  validate_all(flags, children);
  return sys.spawn<Supervisor>(std::move(flags), std::move(children));
}

caf::actor spawn_supervisor(caf::local_actor* parent, SupervisorFlags flags, std::vector<ChildSpec> children) {
  COG_REQUIRE(parent != nullptr, "spawn_supervisor: parent actor is null");
  validate_all(flags, children);
  return parent->spawn<Supervisor>(std::move(flags), std::move(children));
}

ChildSpec supervisor_child(std::string id, SupervisorFlags flags, std::vector<ChildSpec> children,
                           RestartType restart) {
  flags.name = id;
  validate_all(flags, children);
  ChildSpec s;
  s.id = std::move(id);
  s.restart = restart;
  s.shutdown = ShutdownPolicy::infinity();
  s.type = ChildType::supervisor;
  s.start = [flags = std::move(flags), children = std::move(children)](caf::local_actor* parent) {
    return spawn_supervisor(parent, flags, children);
  };
  return s;
}

void add_supervision_types(caf::actor_system_config& cfg) {
  cfg.add_error_category(sup_error_category, [](uint8_t code, caf::atom_value, const caf::message& ctx) {
    std::string out = "cogsup: " + to_string(static_cast<SupError>(code));
    if (ctx.size() == 1 && ctx.match_element<std::string>(0)) out += " (" + ctx.get_as<std::string>(0) + ")";
    return out;
  });
  cfg.add_message_type<ChildInfo>("cog::supervision::ChildInfo");
  cfg.add_message_type<std::vector<ChildInfo>>("std::vector<cog::supervision::ChildInfo>");
  cfg.add_message_type<TreeNode>("cog::supervision::TreeNode");
  cfg.add_message_type<ChildCounts>("cog::supervision::ChildCounts");
}

}  // namespace cog::supervision
