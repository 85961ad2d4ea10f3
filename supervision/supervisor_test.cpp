// Supervisor actor tests, deterministic: CAF's test_coordinator driven from GoogleTest,
// virtual time only.
#include "supervision/supervisor.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <caf/all.hpp>
#include <gtest/gtest.h>

#include "common/check.hpp"

namespace cog::supervision {
namespace {

using namespace std::chrono_literals;

using exit_with_atom = caf::atom_constant<caf::atom("exitwith")>;

// What the test workers write down, in order: "start:<id>", "down:<id>:<kind>".
using Log = std::shared_ptr<std::vector<std::string>>;

/// Knobs shared between a test and its start functions.
struct Control {
  int fail_starts = 0;         // the next n starts (of fail_id, if set) throw
  std::string fail_id;
  bool die_on_start = false;   // started workers crash at once
  bool stubborn = false;       // started workers ignore user_shutdown (need a kill)
  int starts = 0;              // start function calls
};
using Ctl = std::shared_ptr<Control>;

std::string kind_name(const caf::error& reason) {
  if (reason == caf::exit_reason::kill) return "kill";
  return to_string(classify_exit(reason));
}

caf::behavior test_worker(caf::event_based_actor* self, std::string id, Log log, bool stubborn, bool die,
                          int arg) {
  self->attach_functor([id, log](const caf::error& reason) { log->push_back("down:" + id + ":" + kind_name(reason)); });
  if (stubborn) self->set_exit_handler([](caf::exit_msg&) {});
  if (die) self->quit(caf::sec::runtime_error);
  return {
    [](caf::ping_atom) { return caf::pong_atom::value; },
    [arg](caf::get_atom) { return arg; },
    [self](exit_with_atom, int kind) {
      if (kind == 0) self->quit();
      else if (kind == 1) self->quit(caf::exit_reason::user_shutdown);
      else throw std::runtime_error("test worker crash");
    },
  };
}

StartFn starter(std::string id, Log log, Ctl ctl) {
  return [id, log, ctl](caf::local_actor* parent) -> caf::actor {
    ctl->starts++;
    if (ctl->fail_starts > 0 && (ctl->fail_id.empty() || ctl->fail_id == id)) {
      ctl->fail_starts--;
      throw std::runtime_error("refusing to start " + id);
    }
    log->push_back("start:" + id);
    return parent->spawn(test_worker, id, log, ctl->stubborn, ctl->die_on_start, 0);
  };
}

/// A finished or pending reply to one request.
template <class... Rs>
struct Reply {
  bool done = false;
  caf::error err;
  std::tuple<Rs...> value;
};

class SupervisorTest : public ::testing::Test {
 protected:
  static caf::actor_system_config& prepare(caf::actor_system_config& cfg) {
    cfg.set("scheduler.policy", caf::atom("testing"));
    add_supervision_types(cfg);
    return cfg;
  }

  SupervisorTest() : sys(prepare(cfg)), sched(dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler())) {}

  void TearDown() override {
    for (auto& a : spawned) caf::anon_send_exit(a, caf::exit_reason::kill);
    sched.run();
  }

  /// Sends a request from a fresh client actor; run the scheduler to get the reply.
  template <class... Rs, class... Ts>
  std::shared_ptr<Reply<Rs...>> ask(const caf::actor& dest, Ts... xs) {
    auto r = std::make_shared<Reply<Rs...>>();
    sys.spawn([r, dest, xs...](caf::event_based_actor* self) {
      self->request(dest, caf::infinite, xs...)
          .then([r](Rs&... vs) { r->done = true; r->value = std::make_tuple(vs...); },
                [r](caf::error& e) {
                  r->done = true;
                  r->err = e;
                });
    });
    return r;
  }

  std::vector<ChildInfo> children_of(const caf::actor& sup) {
    auto r = ask<std::vector<ChildInfo>>(sup, which_children_atom::value);
    sched.run();
    EXPECT_TRUE(r->done);
    EXPECT_FALSE(r->err) << sys.render(r->err);
    return std::get<0>(r->value);
  }

  caf::actor actor_of(const caf::actor& sup, const std::string& id) {
    for (auto& c : children_of(sup))
      if (c.id == id) return c.actor;
    return {};
  }

  /// Watches `who` and stores its exit reason.
  std::shared_ptr<std::pair<bool, caf::error>> watch(const caf::actor& who) {
    auto r = std::make_shared<std::pair<bool, caf::error>>(false, caf::error{});
    // Kept in `spawned`: an actor nobody holds a handle to is collected, monitor or not.
    spawned.push_back(sys.spawn([r, who](caf::event_based_actor* self) -> caf::behavior {
      self->monitor(who);
      self->set_down_handler([r, self](caf::down_msg& m) {
        r->first = true;
        r->second = m.reason;
        self->quit();
      });
      return {[](int) {}};
    }));
    sched.run();
    return r;
  }

  caf::actor spawn_sup(SupervisorFlags flags, std::vector<ChildSpec> kids) {
    auto s = spawn_supervisor(sys, std::move(flags), std::move(kids));
    spawned.push_back(s);
    sched.run();
    return s;
  }

  /// A worker that ignores user_shutdown and must be killed.
  ChildSpec stubborn(const std::string& id, ShutdownPolicy shutdown) {
    auto spec = worker(id, starter(id, log, ctl), RestartType::permanent, shutdown);
    auto inner = spec.start;
    auto c = ctl;
    spec.start = [inner, c](caf::local_actor* p) {
      c->stubborn = true;
      auto h = inner(p);
      c->stubborn = false;
      return h;
    };
    return spec;
  }

  caf::actor_system_config cfg;
  caf::actor_system sys;
  caf::scheduler::test_coordinator& sched;
  Log log = std::make_shared<std::vector<std::string>>();
  Ctl ctl = std::make_shared<Control>();
  std::vector<caf::actor> spawned;
};

SupervisorFlags flags(Strategy s, int r = 10, double t = 10.0) {
  SupervisorFlags f;
  f.name = "sup";
  f.strategy = s;
  f.max_restarts = r;
  f.period_s = t;
  return f;
}

// -- the OTP matrix: strategy x restart type x exit reason --------------------------------

class Matrix : public SupervisorTest,
               public ::testing::WithParamInterface<std::tuple<Strategy, RestartType, int>> {};

TEST_P(Matrix, MiddleChildExits) {
  auto [strategy, restart, how] = GetParam();
  const ExitKind kind = how == 0 ? ExitKind::normal : how == 1 ? ExitKind::shutdown : ExitKind::crash;
  std::vector<ChildSpec> kids;
  for (std::string id : {"a", "b", "c"}) kids.push_back(worker(id, starter(id, log, ctl), restart));
  auto sup = spawn_sup(flags(strategy), std::move(kids));
  auto before = children_of(sup);
  ASSERT_EQ(before.size(), 3u);
  log->clear();

  caf::anon_send(before[1].actor, exit_with_atom::value, how);
  sched.run();
  auto after = children_of(sup);

  const bool restarted = should_restart(restart, kind);
  std::vector<std::string> expect{"down:b:" + to_string(kind)};
  if (!restarted) {
    EXPECT_EQ(after.size(), restart == RestartType::temporary ? 2u : 3u);
    EXPECT_EQ(after.front().actor, before[0].actor);
    EXPECT_EQ(after.back().actor, before[2].actor);
    if (restart != RestartType::temporary) {
      EXPECT_EQ(after[1].id, "b");
      EXPECT_FALSE(after[1].actor);
      EXPECT_EQ(after[1].restarts, 0u);
    }
  } else {
    ASSERT_EQ(after.size(), 3u);
    EXPECT_TRUE(after[1].actor);
    EXPECT_NE(after[1].actor, before[1].actor);
    EXPECT_EQ(after[1].restarts, 1u);
    if (strategy == Strategy::one_for_one) {
      EXPECT_EQ(after[0].actor, before[0].actor);
      EXPECT_EQ(after[2].actor, before[2].actor);
      expect.push_back("start:b");
    } else if (strategy == Strategy::one_for_all) {
      EXPECT_NE(after[0].actor, before[0].actor);
      EXPECT_NE(after[2].actor, before[2].actor);
      EXPECT_EQ(after[0].restarts, 1u);
      EXPECT_EQ(after[2].restarts, 1u);
      for (auto s : {"down:c:shutdown", "down:a:shutdown", "start:a", "start:b", "start:c"}) expect.push_back(s);
    } else {
      EXPECT_EQ(after[0].actor, before[0].actor);
      EXPECT_NE(after[2].actor, before[2].actor);
      EXPECT_EQ(after[0].restarts, 0u);
      for (auto s : {"down:c:shutdown", "start:b", "start:c"}) expect.push_back(s);
    }
  }
  EXPECT_EQ(*log, expect);
}

std::string matrix_name(const ::testing::TestParamInfo<std::tuple<Strategy, RestartType, int>>& info) {
  const char* how[] = {"normal", "shutdown", "crash"};
  return to_string(std::get<0>(info.param)) + "_" + to_string(std::get<1>(info.param)) + "_" +
         how[std::get<2>(info.param)];
}

INSTANTIATE_TEST_SUITE_P(
    Otp, Matrix,
    ::testing::Combine(::testing::Values(Strategy::one_for_one, Strategy::one_for_all, Strategy::rest_for_one),
                       ::testing::Values(RestartType::permanent, RestartType::transient, RestartType::temporary),
                       ::testing::Values(0, 1, 2)),
    matrix_name);

TEST_F(SupervisorTest, OneForAllDropsTemporarySiblingsAndRestartsTheRest) {
  auto sup = spawn_sup(flags(Strategy::one_for_all),
                       {worker("a", starter("a", log, ctl)), worker("t", starter("t", log, ctl), RestartType::temporary),
                        worker("c", starter("c", log, ctl), RestartType::transient)});
  log->clear();
  caf::anon_send(actor_of(sup, "a"), exit_with_atom::value, 2);
  sched.run();
  auto after = children_of(sup);
  ASSERT_EQ(after.size(), 2u);
  EXPECT_EQ(after[0].id, "a");
  EXPECT_EQ(after[1].id, "c");
  EXPECT_TRUE(after[0].actor && after[1].actor);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:a:crash", "down:c:shutdown", "down:t:shutdown", "start:a",
                                            "start:c"}));
}

// -- restart intensity and escalation -----------------------------------------------------

TEST_F(SupervisorTest, IntensityExceededStopsChildrenAndEscalatesToParent) {
  auto sub = supervisor_child("sub", flags(Strategy::one_for_one, 2, 10.0),
                              {worker("w1", starter("w1", log, ctl)), worker("w2", starter("w2", log, ctl))});
  auto root = spawn_sup(flags(Strategy::one_for_one, 5, 10.0), {std::move(sub)});
  auto sub1 = actor_of(root, "sub");
  ASSERT_TRUE(sub1);
  auto sub_down = watch(sub1);
  for (int i = 0; i < 2; ++i) {
    caf::anon_send(actor_of(sub1, "w1"), exit_with_atom::value, 2);
    sched.run();
  }
  EXPECT_FALSE(sub_down->first);  // two restarts: within R = 2
  log->clear();
  caf::anon_send(actor_of(sub1, "w1"), exit_with_atom::value, 2);  // the third
  sched.run();
  ASSERT_TRUE(sub_down->first);
  EXPECT_TRUE(is_error(sub_down->second, SupError::max_restart_intensity)) << sys.render(sub_down->second);
  // sub stopped w2 in an orderly way, then the root restarted sub, which started fresh children.
  EXPECT_EQ(*log, (std::vector<std::string>{"down:w1:crash", "down:w2:shutdown", "start:w1", "start:w2"}));
  auto rows = children_of(root);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NE(rows[0].actor, sub1);
  EXPECT_EQ(rows[0].restarts, 1u);
  EXPECT_EQ(rows[0].type, ChildType::supervisor);
}

TEST_F(SupervisorTest, RestartsOutsideTheWindowDoNotCount) {
  auto sup = spawn_sup(flags(Strategy::one_for_one, 1, 2.0), {worker("w", starter("w", log, ctl))});
  auto down = watch(sup);
  for (int i = 0; i < 4; ++i) {
    caf::anon_send(actor_of(sup, "w"), exit_with_atom::value, 2);
    sched.run();
    sched.advance_time(3s);  // more than T between crashes
    sched.run();
  }
  EXPECT_FALSE(down->first);
  EXPECT_EQ(children_of(sup)[0].restarts, 4u);
  caf::anon_send(actor_of(sup, "w"), exit_with_atom::value, 2);
  sched.run();
  caf::anon_send(actor_of(sup, "w"), exit_with_atom::value, 2);  // two within 2 s: R = 1 exceeded
  sched.run();
  EXPECT_TRUE(down->first);
  EXPECT_TRUE(is_error(down->second, SupError::max_restart_intensity));
}

TEST_F(SupervisorTest, RootWithZeroIntensityGivesUpAtTheFirstCrash) {
  auto sup = spawn_sup(flags(Strategy::one_for_one, 0, 1.0),
                       {worker("a", starter("a", log, ctl)), worker("b", starter("b", log, ctl))});
  auto down = watch(sup);
  log->clear();
  caf::anon_send(actor_of(sup, "a"), exit_with_atom::value, 2);
  sched.run();
  ASSERT_TRUE(down->first);
  EXPECT_TRUE(is_error(down->second, SupError::max_restart_intensity));
  EXPECT_NE(error_text(down->second).find("more than 0 restarts"), std::string::npos);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:a:crash", "down:b:shutdown"}));
}

// -- children that fail while being restarted ---------------------------------------------

TEST_F(SupervisorTest, FailedRestartIsRetriedAndCountedAgainstIntensity) {
  auto sup = spawn_sup(flags(Strategy::one_for_one, 5, 10.0), {worker("w", starter("w", log, ctl))});
  auto down = watch(sup);
  ctl->fail_starts = 2;  // the restart and its first retry throw
  caf::anon_send(actor_of(sup, "w"), exit_with_atom::value, 2);
  sched.run();
  EXPECT_FALSE(down->first);
  auto rows = children_of(sup);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].actor);
  EXPECT_EQ(ctl->starts, 4);  // initial, two failures, success
  EXPECT_EQ(rows[0].restarts, 1u);
}

TEST_F(SupervisorTest, ChildThatCannotStartEscalates) {
  auto sup = spawn_sup(flags(Strategy::one_for_one, 3, 10.0),
                       {worker("a", starter("a", log, ctl)), worker("w", starter("w", log, ctl))});
  auto down = watch(sup);
  ctl->fail_starts = 1000;
  log->clear();
  caf::anon_send(actor_of(sup, "w"), exit_with_atom::value, 2);
  sched.run();
  ASSERT_TRUE(down->first);
  EXPECT_TRUE(is_error(down->second, SupError::max_restart_intensity));
  EXPECT_EQ(ctl->starts, 2 + 3);  // 2 initial; the restart and 2 retries fit R = 3, the 4th record exceeds
  EXPECT_EQ(*log, (std::vector<std::string>{"down:w:crash", "down:a:shutdown"}));
}

TEST_F(SupervisorTest, ChildThatDiesAtOnceEscalates) {
  auto sup = spawn_sup(flags(Strategy::rest_for_one, 3, 10.0), {worker("w", starter("w", log, ctl))});
  auto down = watch(sup);
  ctl->die_on_start = true;
  caf::anon_send(actor_of(sup, "w"), exit_with_atom::value, 2);
  sched.run();  // terminates: each immediate death counts as one restart
  ASSERT_TRUE(down->first);
  EXPECT_TRUE(is_error(down->second, SupError::max_restart_intensity));
  EXPECT_EQ(ctl->starts, 1 + 3);
}

TEST_F(SupervisorTest, InitialChildFailingStopsTheOthersAndTheSupervisor) {
  ctl->fail_starts = 0;
  auto bad = worker("bad", [](caf::local_actor*) -> caf::actor { throw std::runtime_error("no device"); });
  auto sup = spawn_supervisor(sys, flags(Strategy::one_for_one),
                              {worker("a", starter("a", log, ctl)), worker("b", starter("b", log, ctl)), bad,
                               worker("never", starter("never", log, ctl))});
  auto down = watch(sup);
  sched.run();
  ASSERT_TRUE(down->first);
  EXPECT_TRUE(is_error(down->second, SupError::start_failed));
  EXPECT_NE(error_text(down->second).find("no device"), std::string::npos);
  EXPECT_EQ(*log, (std::vector<std::string>{"start:a", "start:b", "down:b:shutdown", "down:a:shutdown"}));
}

TEST_F(SupervisorTest, OneForAllRetryAfterAFailedStartInTheMiddleRestartsEveryoneAgain) {
  auto sup = spawn_sup(flags(Strategy::one_for_all),
                       {worker("a", starter("a", log, ctl)), worker("b", starter("b", log, ctl)),
                        worker("c", starter("c", log, ctl))});
  ctl->fail_id = "b";
  ctl->fail_starts = 1;
  log->clear();
  caf::anon_send(actor_of(sup, "c"), exit_with_atom::value, 2);
  sched.run();
  EXPECT_EQ(*log, (std::vector<std::string>{"down:c:crash", "down:b:shutdown", "down:a:shutdown", "start:a",
                                            "down:a:shutdown", "start:a", "start:b", "start:c"}));
  auto rows = children_of(sup);
  ASSERT_EQ(rows.size(), 3u);
  for (auto& r : rows) EXPECT_TRUE(r.actor) << r.id;
  EXPECT_EQ(rows[0].restarts, 2u);  // a was started twice
}

TEST_F(SupervisorTest, KilledOrLostTransientChildIsRestarted) {
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("k", starter("k", log, ctl), RestartType::transient),
                        worker("u", starter("u", log, ctl), RestartType::transient)});
  log->clear();
  caf::anon_send_exit(actor_of(sup, "k"), caf::exit_reason::kill);
  caf::anon_send_exit(actor_of(sup, "u"), caf::exit_reason::unreachable);
  sched.run();
  EXPECT_EQ(*log, (std::vector<std::string>{"down:k:kill", "start:k", "down:u:crash", "start:u"}));
}

// -- orderly shutdown ---------------------------------------------------------------------

TEST_F(SupervisorTest, ShutdownStopsChildrenInReverseStartOrder) {
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("a", starter("a", log, ctl)), worker("b", starter("b", log, ctl)),
                        worker("c", starter("c", log, ctl))});
  auto down = watch(sup);
  log->clear();
  caf::anon_send_exit(sup, caf::exit_reason::user_shutdown);
  sched.run();
  ASSERT_TRUE(down->first);
  EXPECT_EQ(down->second, caf::exit_reason::user_shutdown);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:c:shutdown", "down:b:shutdown", "down:a:shutdown"}));
}

TEST_F(SupervisorTest, ShutdownWaitsForTheTimeoutThenKills) {
  auto a = worker("a", starter("a", log, ctl));
  auto b = stubborn("b", ShutdownPolicy::after(100ms));
  auto c = worker("c", starter("c", log, ctl));
  auto sup = spawn_sup(flags(Strategy::one_for_one), {a, b, c});
  auto down = watch(sup);
  log->clear();
  caf::anon_send_exit(sup, caf::exit_reason::user_shutdown);
  sched.run();
  EXPECT_EQ(*log, (std::vector<std::string>{"down:c:shutdown"}));  // b ignores the request; a waits its turn
  EXPECT_FALSE(down->first);
  sched.advance_time(99ms);
  sched.run();
  EXPECT_EQ(log->size(), 1u);
  sched.advance_time(1ms);
  sched.run();
  EXPECT_EQ(*log, (std::vector<std::string>{"down:c:shutdown", "down:b:kill", "down:a:shutdown"}));
  EXPECT_TRUE(down->first);
}

TEST_F(SupervisorTest, BrutalKillChildIsKilledAtOnce) {
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("a", starter("a", log, ctl), RestartType::permanent, ShutdownPolicy::brutal_kill())});
  log->clear();
  caf::anon_send_exit(sup, caf::exit_reason::user_shutdown);
  sched.run();
  EXPECT_EQ(*log, (std::vector<std::string>{"down:a:kill"}));
}

TEST_F(SupervisorTest, RequestsWaitWhileAChildIsBeingStopped) {
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("a", starter("a", log, ctl)), stubborn("b", ShutdownPolicy::after(1s))});
  auto term = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("b"));
  sched.run();
  auto rows = ask<std::vector<ChildInfo>>(sup, which_children_atom::value);
  sched.run();
  EXPECT_FALSE(term->done);
  EXPECT_FALSE(rows->done);  // waits in the mailbox behind the stop
  sched.advance_time(1s);
  sched.run();
  ASSERT_TRUE(term->done);
  EXPECT_FALSE(term->err);
  ASSERT_TRUE(rows->done);
  auto& v = std::get<0>(rows->value);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(v[0].actor);
  EXPECT_FALSE(v[1].actor);
}

TEST_F(SupervisorTest, ChildDeathDuringAStopIsHandledAfterwards) {
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("a", starter("a", log, ctl)), stubborn("b", ShutdownPolicy::after(1s))});
  auto a0 = actor_of(sup, "a");
  auto term = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("b"));
  sched.run();
  caf::anon_send_exit(a0, caf::exit_reason::kill);  // a dies while b is being stopped
  sched.run();
  log->clear();
  sched.advance_time(1s);
  sched.run();
  ASSERT_TRUE(term->done);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:b:kill", "start:a"}));
  auto v = children_of(sup);
  EXPECT_TRUE(v[0].actor);
  EXPECT_NE(v[0].actor, a0);
  EXPECT_EQ(v[0].restarts, 1u);
}

TEST_F(SupervisorTest, NestedShutdownIsDepthFirstInReverseStartOrder) {
  auto sub = supervisor_child("sub", flags(Strategy::one_for_one),
                              {worker("x", starter("x", log, ctl)), worker("y", starter("y", log, ctl))});
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("a", starter("a", log, ctl)), sub, worker("b", starter("b", log, ctl))});
  auto down = watch(sup);
  log->clear();
  caf::anon_send_exit(sup, caf::exit_reason::user_shutdown);
  sched.run();
  ASSERT_TRUE(down->first);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:b:shutdown", "down:y:shutdown", "down:x:shutdown",
                                            "down:a:shutdown"}));
}

TEST_F(SupervisorTest, KilledSupervisorTakesItsChildrenAlong) {
  auto sub = supervisor_child("sub", flags(Strategy::one_for_one), {worker("x", starter("x", log, ctl))});
  auto sup = spawn_sup(flags(Strategy::one_for_one), {worker("a", starter("a", log, ctl)), sub});
  log->clear();
  caf::anon_send_exit(sup, caf::exit_reason::kill);  // untrappable: no orderly shutdown
  sched.run();
  ASSERT_EQ(log->size(), 2u);
  EXPECT_EQ(std::count(log->begin(), log->end(), "down:a:kill"), 1);
  EXPECT_EQ(std::count(log->begin(), log->end(), "down:x:kill"), 1);
}

TEST_F(SupervisorTest, ExitFromOutsideEndsWithThatReasonButNormalIsIgnored) {
  auto sup = spawn_sup(flags(Strategy::one_for_one), {worker("a", starter("a", log, ctl))});
  auto down = watch(sup);
  caf::anon_send_exit(sup, caf::exit_reason::normal);
  sched.run();
  EXPECT_FALSE(down->first);
  EXPECT_EQ(children_of(sup).size(), 1u);
  log->clear();
  caf::anon_send_exit(sup, caf::exit_reason::unreachable);
  sched.run();
  ASSERT_TRUE(down->first);
  EXPECT_EQ(down->second, caf::exit_reason::unreachable);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:a:shutdown"}));
}

TEST_F(SupervisorTest, LinkedChildIsStillJustAChild) {
  // A start function that links the child by mistake: its crash must not read as an order
  // to shut down.
  auto spec = worker("l", [this](caf::local_actor* p) {
    log->push_back("start:l");
    return p->spawn<caf::linked>(test_worker, std::string("l"), log, false, false, 0);
  });
  auto sup = spawn_sup(flags(Strategy::one_for_one), {spec});
  auto down = watch(sup);
  log->clear();
  caf::anon_send(actor_of(sup, "l"), exit_with_atom::value, 2);
  sched.run();
  EXPECT_FALSE(down->first);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:l:crash", "start:l"}));
}

TEST_F(SupervisorTest, ShutdownOrderDuringAStopWaitsForItThenStopsTheRest) {
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("a", starter("a", log, ctl)), stubborn("b", ShutdownPolicy::after(1s))});
  auto down = watch(sup);
  auto term = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("b"));
  sched.run();
  log->clear();
  caf::anon_send_exit(sup, caf::exit_reason::user_shutdown);
  sched.run();
  EXPECT_FALSE(down->first);  // still waiting for b
  sched.advance_time(1s);
  sched.run();
  ASSERT_TRUE(term->done);
  EXPECT_FALSE(term->err);
  ASSERT_TRUE(down->first);
  EXPECT_EQ(down->second, caf::exit_reason::user_shutdown);
  EXPECT_EQ(*log, (std::vector<std::string>{"down:b:kill", "down:a:shutdown"}));
}

// -- requests -----------------------------------------------------------------------------

TEST_F(SupervisorTest, StartTerminateRestartDeleteChild) {
  auto sup = spawn_sup(flags(Strategy::one_for_one), {});
  auto r = ask<std::string, caf::actor>(sup, start_child_atom::value, worker("x", starter("x", log, ctl)));
  sched.run();
  ASSERT_TRUE(r->done);
  ASSERT_FALSE(r->err) << sys.render(r->err);
  EXPECT_EQ(std::get<0>(r->value), "x");
  auto x0 = std::get<1>(r->value);
  EXPECT_EQ(actor_of(sup, "x"), x0);

  auto t = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("x"));
  sched.run();
  ASSERT_TRUE(t->done);
  EXPECT_FALSE(t->err);
  auto rows = children_of(sup);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].actor);  // spec kept, not restarted (it was our order)

  auto rs = ask<caf::actor>(sup, restart_child_atom::value, std::string("x"));
  sched.run();
  ASSERT_TRUE(rs->done);
  ASSERT_FALSE(rs->err);
  EXPECT_TRUE(std::get<0>(rs->value));
  EXPECT_NE(std::get<0>(rs->value), x0);
  EXPECT_EQ(children_of(sup)[0].restarts, 1u);

  auto d = ask<caf::ok_atom>(sup, delete_child_atom::value, std::string("x"));
  sched.run();
  ASSERT_TRUE(d->err);  // still running
  EXPECT_TRUE(is_error(d->err, SupError::already_running));
  t = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("x"));
  sched.run();
  d = ask<caf::ok_atom>(sup, delete_child_atom::value, std::string("x"));
  sched.run();
  ASSERT_TRUE(d->done);
  EXPECT_FALSE(d->err);
  EXPECT_TRUE(children_of(sup).empty());
}

TEST_F(SupervisorTest, TerminatingATemporaryChildDropsItsSpec) {
  auto sup = spawn_sup(flags(Strategy::one_for_one), {worker("t", starter("t", log, ctl), RestartType::temporary)});
  auto t = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("t"));
  sched.run();
  ASSERT_TRUE(t->done);
  EXPECT_FALSE(t->err);
  EXPECT_TRUE(children_of(sup).empty());
}

TEST_F(SupervisorTest, CountChildren) {
  auto sub = supervisor_child("sub", flags(Strategy::one_for_one), {});
  auto sup = spawn_sup(flags(Strategy::one_for_one),
                       {worker("a", starter("a", log, ctl)), sub,
                        worker("b", starter("b", log, ctl), RestartType::transient)});
  caf::anon_send(actor_of(sup, "b"), exit_with_atom::value, 0);  // transient, normal: stays down
  sched.run();
  auto r = ask<ChildCounts>(sup, count_children_atom::value);
  sched.run();
  ASSERT_TRUE(r->done);
  auto c = std::get<0>(r->value);
  EXPECT_EQ(c.specs, 3u);
  EXPECT_EQ(c.active, 2u);
  EXPECT_EQ(c.supervisors, 1u);
  EXPECT_EQ(c.workers, 2u);
}

TEST_F(SupervisorTest, TreeDescribesNestedSupervisors) {
  auto subsystem = supervisor_child("meso", flags(Strategy::rest_for_one),
                                    {worker("arm_shell", starter("arm_shell", log, ctl)),
                                     worker("hand_shell", starter("hand_shell", log, ctl), RestartType::transient)});
  auto node = supervisor_child("node1", flags(Strategy::one_for_all), {subsystem});
  auto root = spawn_sup(flags(Strategy::one_for_one), {node, worker("locator", starter("locator", log, ctl))});
  auto meso = actor_of(actor_of(root, "node1"), "meso");
  caf::anon_send(actor_of(meso, "hand_shell"), exit_with_atom::value, 2);
  sched.run();
  auto r = ask<TreeNode>(root, tree_atom::value);
  sched.run();
  ASSERT_TRUE(r->done);
  ASSERT_FALSE(r->err) << sys.render(r->err);
  EXPECT_EQ(render_tree(std::get<0>(r->value)),
            "sup [one_for_one]\n"
            "  node1 [one_for_all] permanent restarts=0\n"
            "    meso [rest_for_one] permanent restarts=0\n"
            "      arm_shell worker permanent restarts=0\n"
            "      hand_shell worker transient restarts=1\n"
            "  locator worker permanent restarts=0\n");
}

TEST_F(SupervisorTest, TreeNotesAChildSupervisorThatDoesNotAnswer) {
  ChildSpec fake = worker("fake", starter("fake", log, ctl));
  fake.type = ChildType::supervisor;  // a worker posing as a supervisor: it cannot answer tree
  auto sup = spawn_sup(flags(Strategy::one_for_one), {fake});
  auto r = ask<TreeNode>(sup, tree_atom::value);
  sched.run();
  sched.advance_time(2s);  // past the tree timeout in case the request is never answered
  sched.run();
  ASSERT_TRUE(r->done);
  ASSERT_FALSE(r->err);
  auto& root = std::get<0>(r->value);
  ASSERT_EQ(root.children.size(), 1u);
  EXPECT_EQ(root.children[0].note.rfind("no tree: ", 0), 0u) << root.children[0].note;
}

TEST_F(SupervisorTest, RepliesSurviveSerialization) {
  auto sub = supervisor_child("sub", flags(Strategy::rest_for_one), {worker("x", starter("x", log, ctl))});
  auto sup = spawn_sup(flags(Strategy::one_for_all), {sub, worker("a", starter("a", log, ctl), RestartType::transient)});
  auto r = ask<TreeNode>(sup, tree_atom::value);
  sched.run();
  ASSERT_TRUE(r->done);
  TreeNode in = std::get<0>(r->value);
  std::vector<char> buf;
  caf::binary_serializer sink{sys, buf};
  ASSERT_FALSE(sink(in));
  TreeNode out;
  caf::binary_deserializer source{sys, buf};
  ASSERT_FALSE(source(out));
  EXPECT_EQ(render_tree(out), render_tree(in));
  EXPECT_EQ(out.children.at(0).children.at(0).id, "x");
  auto rows = children_of(sup);
  std::vector<char> buf2;
  caf::binary_serializer sink2{sys, buf2};
  ASSERT_FALSE(sink2(rows));
  std::vector<ChildInfo> back;
  caf::binary_deserializer source2{sys, buf2};
  ASSERT_FALSE(source2(back));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].id, "a");
  EXPECT_EQ(back[1].restart, RestartType::transient);
  EXPECT_EQ(back[0].type, ChildType::supervisor);
  EXPECT_EQ(back[1].actor, rows[1].actor);
}

// -- simple_one_for_one -------------------------------------------------------------------

TEST_F(SupervisorTest, SimpleOneForOneStartsDynamicChildrenWithArguments) {
  ChildSpec tmpl;
  tmpl.id = "modeller";
  tmpl.restart = RestartType::transient;
  tmpl.start_with_args = [this](caf::local_actor* p, const caf::message& args) {
    ctl->starts++;
    int arg = args.get_as<int>(0);
    log->push_back("start:" + std::to_string(arg));
    return p->spawn(test_worker, "m" + std::to_string(arg), log, false, false, arg);
  };
  auto sup = spawn_sup(flags(Strategy::simple_one_for_one), {tmpl});
  EXPECT_TRUE(children_of(sup).empty());
  auto r1 = ask<std::string, caf::actor>(sup, start_child_atom::value, caf::make_message(7));
  auto r2 = ask<std::string, caf::actor>(sup, start_child_atom::value, caf::make_message(9));
  sched.run();
  ASSERT_TRUE(r1->done && r2->done);
  ASSERT_FALSE(r1->err);
  EXPECT_EQ(std::get<0>(r1->value), "modeller/1");
  EXPECT_EQ(std::get<0>(r2->value), "modeller/2");

  // A crash restarts with the same arguments.
  caf::anon_send(std::get<1>(r1->value), exit_with_atom::value, 2);
  sched.run();
  auto m1 = actor_of(sup, "modeller/1");
  ASSERT_TRUE(m1);
  EXPECT_NE(m1, std::get<1>(r1->value));
  auto g = ask<int>(m1, caf::get_atom::value);
  sched.run();
  EXPECT_EQ(std::get<0>(g->value), 7);

  // A normal exit of a transient dynamic child removes it.
  caf::anon_send(std::get<1>(r2->value), exit_with_atom::value, 0);
  sched.run();
  auto rows = children_of(sup);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].id, "modeller/1");
  EXPECT_EQ(rows[0].restarts, 1u);

  // Terminating a dynamic child removes it too.
  auto t = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("modeller/1"));
  sched.run();
  EXPECT_FALSE(t->err);
  EXPECT_TRUE(children_of(sup).empty());
  EXPECT_EQ(*log, (std::vector<std::string>{"start:7", "start:9", "down:m7:crash", "start:7", "down:m9:normal",
                                            "down:m7:shutdown"}));
}

TEST_F(SupervisorTest, SimpleOneForOneTakesCallerChosenIds) {
  ChildSpec tmpl;
  tmpl.id = "m";
  tmpl.start_with_args = [this](caf::local_actor* p, const caf::message& args) {
    return p->spawn(test_worker, "m", log, false, false, args.get_as<int>(0));
  };
  auto sup = spawn_sup(flags(Strategy::simple_one_for_one), {tmpl});
  auto a = ask<std::string, caf::actor>(sup, start_child_atom::value, std::string("_MOD/0x00c0ffee"),
                                        caf::make_message(3));
  sched.run();
  ASSERT_FALSE(a->err) << sys.render(a->err);
  EXPECT_EQ(std::get<0>(a->value), "_MOD/0x00c0ffee");
  auto dup = ask<std::string, caf::actor>(sup, start_child_atom::value, std::string("_MOD/0x00c0ffee"),
                                          caf::make_message(4));
  auto gen = ask<std::string, caf::actor>(sup, start_child_atom::value, caf::make_message(5));
  sched.run();
  EXPECT_TRUE(is_error(dup->err, SupError::duplicate_id));
  EXPECT_EQ(std::get<0>(gen->value), "m/1");
  auto rows = children_of(sup);
  ASSERT_EQ(rows.size(), 2u);
  auto g = ask<int>(rows[0].actor, caf::get_atom::value);
  sched.run();
  EXPECT_EQ(std::get<0>(g->value), 3);  // the duplicate did not replace it
}

TEST_F(SupervisorTest, SimpleOneForOneRefusesStaticOperations) {
  ChildSpec tmpl;
  tmpl.id = "m";
  tmpl.start_with_args = [this](caf::local_actor* p, const caf::message&) {
    return p->spawn(test_worker, "m", log, false, false, 0);
  };
  auto sup = spawn_sup(flags(Strategy::simple_one_for_one), {tmpl});
  auto a = ask<std::string, caf::actor>(sup, start_child_atom::value, worker("x", starter("x", log, ctl)));
  auto b = ask<caf::actor>(sup, restart_child_atom::value, std::string("m/1"));
  auto c = ask<caf::ok_atom>(sup, delete_child_atom::value, std::string("m/1"));
  sched.run();
  EXPECT_TRUE(is_error(a->err, SupError::not_supported));
  EXPECT_TRUE(is_error(b->err, SupError::not_supported));
  EXPECT_TRUE(is_error(c->err, SupError::not_supported));
  EXPECT_TRUE(children_of(sup).empty());
}

TEST_F(SupervisorTest, FailingDynamicStartChangesNothing) {
  ChildSpec tmpl;
  tmpl.id = "m";
  tmpl.start_with_args = [this](caf::local_actor* p, const caf::message& args) {
    if (args.get_as<int>(0) < 0) throw std::runtime_error("negative argument");
    return p->spawn(test_worker, "m", log, false, false, 0);
  };
  auto sup = spawn_sup(flags(Strategy::simple_one_for_one), {tmpl});
  auto bad = ask<std::string, caf::actor>(sup, start_child_atom::value, caf::make_message(-1));
  sched.run();
  EXPECT_TRUE(is_error(bad->err, SupError::start_failed));
  EXPECT_NE(error_text(bad->err).find("negative argument"), std::string::npos);
  EXPECT_TRUE(children_of(sup).empty());
  auto good = ask<std::string, caf::actor>(sup, start_child_atom::value, caf::make_message(1));
  sched.run();
  ASSERT_FALSE(good->err);
  EXPECT_EQ(std::get<0>(good->value), "m/1");  // the failed start used up no id
}

// -- bad input ----------------------------------------------------------------------------

TEST_F(SupervisorTest, DuplicateIdIsRefusedAndNothingChanges) {
  auto sup = spawn_sup(flags(Strategy::one_for_one), {worker("a", starter("a", log, ctl))});
  auto before = children_of(sup);
  int starts = ctl->starts;
  auto r = ask<std::string, caf::actor>(sup, start_child_atom::value, worker("a", starter("a", log, ctl)));
  sched.run();
  ASSERT_TRUE(r->done);
  EXPECT_TRUE(is_error(r->err, SupError::duplicate_id));
  EXPECT_NE(error_text(r->err).find("'a'"), std::string::npos);
  EXPECT_EQ(ctl->starts, starts);  // the start function was not called
  auto after = children_of(sup);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].actor, before[0].actor);
}

TEST_F(SupervisorTest, UnknownIdsAreRefused) {
  auto sup = spawn_sup(flags(Strategy::one_for_one), {worker("a", starter("a", log, ctl))});
  auto t = ask<caf::ok_atom>(sup, terminate_child_atom::value, std::string("zz"));
  auto r = ask<caf::actor>(sup, restart_child_atom::value, std::string("zz"));
  auto d = ask<caf::ok_atom>(sup, delete_child_atom::value, std::string("zz"));
  sched.run();
  for (auto* e : {&t->err, &r->err, &d->err}) {
    EXPECT_TRUE(is_error(*e, SupError::unknown_id)) << sys.render(*e);
    EXPECT_NE(error_text(*e).find("no child 'zz'"), std::string::npos);
  }
  EXPECT_EQ(children_of(sup).size(), 1u);
  auto rr = ask<caf::actor>(sup, restart_child_atom::value, std::string("a"));
  sched.run();
  EXPECT_TRUE(is_error(rr->err, SupError::already_running));
}

TEST_F(SupervisorTest, InvalidSpecsAndFailingStartsAreRefused) {
  auto sup = spawn_sup(flags(Strategy::one_for_one), {});
  ChildSpec no_start;
  no_start.id = "n";
  auto zero_timeout = worker("z", starter("z", log, ctl), RestartType::permanent, ShutdownPolicy::after(0ms));
  auto throws = worker("t", [](caf::local_actor*) -> caf::actor { throw std::runtime_error("broken"); });
  auto invalid = worker("i", [](caf::local_actor*) { return caf::actor{}; });
  auto r1 = ask<std::string, caf::actor>(sup, start_child_atom::value, worker("", starter("e", log, ctl)));
  auto r2 = ask<std::string, caf::actor>(sup, start_child_atom::value, no_start);
  auto r3 = ask<std::string, caf::actor>(sup, start_child_atom::value, zero_timeout);
  auto r4 = ask<std::string, caf::actor>(sup, start_child_atom::value, throws);
  auto r5 = ask<std::string, caf::actor>(sup, start_child_atom::value, invalid);
  auto r6 = ask<std::string, caf::actor>(sup, start_child_atom::value, caf::make_message(1));
  sched.run();
  EXPECT_TRUE(is_error(r1->err, SupError::invalid_spec));
  EXPECT_TRUE(is_error(r2->err, SupError::invalid_spec));
  EXPECT_TRUE(is_error(r3->err, SupError::invalid_spec));
  EXPECT_TRUE(is_error(r4->err, SupError::start_failed));
  EXPECT_NE(error_text(r4->err).find("broken"), std::string::npos);
  EXPECT_TRUE(is_error(r5->err, SupError::start_failed));
  EXPECT_TRUE(is_error(r6->err, SupError::not_supported));
  EXPECT_TRUE(children_of(sup).empty());
  EXPECT_EQ(sys.render(r1->err).rfind("cogsup: invalid_spec", 0), 0u) << sys.render(r1->err);
}

TEST_F(SupervisorTest, FailingRestartChildChangesNothing) {
  auto sup = spawn_sup(flags(Strategy::one_for_one), {worker("x", starter("x", log, ctl), RestartType::transient)});
  caf::anon_send(actor_of(sup, "x"), exit_with_atom::value, 0);  // transient, normal: stays down
  sched.run();
  ctl->fail_starts = 1;
  auto r = ask<caf::actor>(sup, restart_child_atom::value, std::string("x"));
  sched.run();
  EXPECT_TRUE(is_error(r->err, SupError::start_failed));
  auto rows = children_of(sup);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].actor);
  EXPECT_EQ(rows[0].restarts, 0u);
  r = ask<caf::actor>(sup, restart_child_atom::value, std::string("x"));  // works once the start does
  sched.run();
  EXPECT_FALSE(r->err);
  EXPECT_EQ(children_of(sup)[0].restarts, 1u);
}

TEST_F(SupervisorTest, InvalidFlagsAndSpecsAtSpawnAreRefusedBeforeSpawning) {
  auto before = sys.registry().running();
  EXPECT_THROW(spawn_supervisor(sys, flags(Strategy::one_for_one, -1, 5.0), {}), InputError);
  EXPECT_THROW(spawn_supervisor(sys, flags(Strategy::one_for_one, 3, 0.0), {}), InputError);
  EXPECT_THROW(spawn_supervisor(sys, flags(Strategy::one_for_one),
                                {worker("a", starter("a", log, ctl)), worker("a", starter("a", log, ctl))}),
               InputError);
  EXPECT_THROW(spawn_supervisor(sys, flags(Strategy::simple_one_for_one), {}), InputError);
  EXPECT_THROW(spawn_supervisor(sys, flags(Strategy::simple_one_for_one), {worker("a", starter("a", log, ctl))}),
               InputError);  // a template needs start_with_args
  EXPECT_THROW(supervisor_child("s", flags(Strategy::one_for_one, 2, -1.0), {}), InputError);
  sched.run();
  EXPECT_EQ(sys.registry().running(), before);
  EXPECT_EQ(ctl->starts, 0);
  try {
    spawn_supervisor(sys, flags(Strategy::one_for_one),
                     {worker("a", starter("a", log, ctl)), worker("a", starter("a", log, ctl))});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate child id 'a'"), std::string::npos);
  }
}

}  // namespace
}  // namespace cog::supervision
