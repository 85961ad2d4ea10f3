// `cog node`: runs a node in real time until SIGINT/SIGTERM or `cog sok` asks it to stop.
#include <atomic>
#include <chrono>
#include <optional>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <tuple>
#include <iostream>
#include <thread>

#include "actors/atoms.hpp"
#include "actors/cluster.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "apps/robot_args.hpp"
#include "common/check.hpp"
#include "devices/cog_sim.hpp"
#include "devices/modules/sim_world.hpp"
#include "web/server.hpp"

namespace cog::apps {

namespace {

// Every 10 s of wall time: how fast the robot's world runs against the clock. Robot time
// is the clock times --time-scale; the simulated body keeps up or its sim time slips
// (sim/world), and this says so rather than fall behind silently.
void watch_time_scale(actors::Runtime& rt, std::atomic<bool>& stop) {
  auto world = rt.services().find<devices::SimWorld>(devices::kSimWorldService);
  if (!world) return;
  auto sim_now = [&] {
    auto lk = world->lock();
    return devices::sim_time(world->sim());
  };
  const auto& clock = rt.context()->clock;  // `cog sok clock` may change it as it runs
  auto wall0 = std::chrono::steady_clock::now();
  double sim0 = sim_now(), asked0 = clock.scale();
  bool paused0 = clock.paused();
  while (!stop.load()) {
    for (int i = 0; i < 100 && !stop.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (stop.load()) return;
    const auto wall = std::chrono::steady_clock::now();
    const double sim = sim_now(), dt = std::chrono::duration<double>(wall - wall0).count();
    const double held = (sim - sim0) / dt, asked = clock.scale();
    const bool paused = clock.paused();
    if (paused || paused0 || asked != asked0) {  // a change in these 10 s: no figure
      std::cout << "robot: time scale x" << asked << (paused ? ", paused" : "") << " (robot time " << rt.now() << " s)" << std::endl;
    } else {
      std::cout << "robot: time scale x" << asked << " asked, the simulated body held x" << held << " (robot time "
                << rt.now() << " s, sim time " << sim << " s)" << std::endl;
      if (held < 0.95 * asked)
        std::cerr << "cog node: the machine does not hold time scale x" << asked << ": the body's sim time runs at x"
                  << held << " and slips behind robot time" << std::endl;
    }
    wall0 = wall;
    sim0 = sim;
    asked0 = asked;
    paused0 = paused;
  }
}

// --http HOST:PORT: the page (web/server.hpp) on this node; its files from --http-assets
// or build/web/page beside build/bin/cog; the access token from --http-token or
// $COG_HTTP_TOKEN; with --certs it is HTTPS and asks for the cluster's client certificates.
std::unique_ptr<web::WebServer> serve_page(const Args& args, actors::Runtime& rt, const actors::NetOptions& net) {
  if (!args.has("http")) {
    COG_REQUIRE(!args.has("http-token") && !args.has("http-assets"), "--http-token and --http-assets need --http HOST:PORT");
    return nullptr;
  }
  web::ServerOptions o;
  std::tie(o.host, o.port) = parse_host_port(args.get("http", ""));
  const char* env = std::getenv("COG_HTTP_TOKEN");
  o.token = args.get("http-token", env ? env : "");
  COG_REQUIRE(o.token.empty() || o.token.size() >= 16, "--http-token: an access token has at least 16 characters");
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  o.assets = args.get("http-assets", ec ? "" : (exe.parent_path().parent_path() / "web" / "page").string());
  o.tls = net.tls;  // --certs: HTTPS with the node's certificate, a client certificate of the cluster required
  const auto warning = web::start_warning({o.host, o.port, o.token, o.tls.has_value()});
  if (!warning.empty()) std::cerr << "cog node: " << warning << std::endl;
  auto server = std::make_unique<web::WebServer>(rt.system(), rt.node(), o);
  std::cout << "page on " << server->url() << std::endl;
  return server;
}

}  // namespace

// Waits until no actor of `sys` runs, at most `limit`; whether none does.
static bool await_no_actors(caf::actor_system& sys, std::chrono::milliseconds limit) {
  for (auto waited = std::chrono::milliseconds(0); sys.registry().running() > 0; waited += std::chrono::milliseconds(10)) {
    if (waited >= limit) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

int cmd_node(int argc, char** argv) {
  Args args(argc, argv, 2, "node");
  // Only cluster members get in: TLS with the node's certificate, or an explicit --insecure.
  COG_REQUIRE(!(args.has("certs") && args.flag("insecure")), "--certs and --insecure exclude each other");
  COG_REQUIRE(args.has("certs") || args.flag("insecure"),
              "a node needs --certs DIR (a cluster directory made by `cog cluster init`), or --insecure for a "
              "development rack on loopback");
  std::shared_ptr<const msg::Rack> rack;
  std::string listen = args.get("listen", "127.0.0.1:4242");
  if (args.has("rack")) {  // one node of a rack: its name picks its address and its peers
    COG_REQUIRE(args.has("name"), "--rack needs --name NODE");
    rack = std::make_shared<const msg::Rack>(actors::load_rack(args.get("rack", "")));
    const auto& me = actors::rack_node(*rack, args.get("name", ""));
    COG_REQUIRE(!args.has("listen"), "--listen and --rack: the rack file gives this node's address");
    listen = me.host() + ":" + std::to_string(me.port());
  }
  const auto [host, port] = parse_host_port(listen);
  actors::NetOptions net;
  net.low_latency = !args.flag("caf-defaults");  // --caf-defaults: CAF's own scheduler and middleman settings
  if (args.has("certs")) net.tls = actors::load_tls(args.get("certs", ""), args.get("name", "node"));
  // Signals are taken by one thread with sigwait, so no handler runs inside CAF's threads.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  actors::KindRegistry kinds;
  register_all_kinds(kinds);
  actors::RuntimeOptions opts;
  opts.node_name = args.get("name", "node");
  opts.seed = static_cast<std::uint64_t>(args.get_int("seed", 1));
  opts.network = true;
  opts.net = net;
  opts.threads = static_cast<int>(args.get_int("threads", 0));
  opts.node.db_dir = args.get("db", opts.node.db_dir);
  opts.node.rack = rack;
  opts.node.restore_on_start = args.flag("restore");  // --restore: come back from the latest checkpoint in --db
  // --checkpoint-every N: a periodic checkpoint into --db every N robot-minutes.
  opts.node.checkpoint_every_min = args.get_double("checkpoint-every", 0);
  COG_REQUIRE(std::isfinite(opts.node.checkpoint_every_min) && opts.node.checkpoint_every_min >= 0,
              "--checkpoint-every takes robot minutes > 0");
  opts.time_scale = args.get_double("time-scale", 1.0);
  COG_REQUIRE(!(args.flag("robot") && args.flag("restore")), "--robot and --restore exclude each other: a restore brings the robot back");
  COG_REQUIRE(!(args.flag("robot") && args.flag("example")), "--robot and --example exclude each other");
  COG_REQUIRE(!(args.flag("robot") && rack), "a rack's robot is booted by `cog boot --rack FILE --robot`, not by one node");
  std::optional<RobotArgs> robot;
  if (args.flag("robot")) robot = robot_args(args, opts.seed);  // bad robot options: refused before anything starts
  actors::Runtime rt(opts, kinds);
  auto bound = actors::publish_node(rt.system(), rt.node(), host, port);
  COG_REQUIRE(bound, "cannot listen on " << host << ":" << port << ": " << rt.system().render(bound.error()));
  auto page = serve_page(args, rt, net);
  if (args.flag("example")) {
    rt.build(actors::example_network_modules(), actors::example_network_connections());
  }
  if (robot) {
    const auto plan = pamet::plan_robot(robot->config);
    rt.build(plan.plan);
    if (!robot->lesson_text.empty()) rt.build(pamet::trainer_plan(robot->config, plan.ports, robot->lesson_text, robot->fast));
    std::cout << "robot booted: " << plan.plan.modules.size() << " modules on body " << plan.ports.name
              << (robot->lesson_text.empty() ? "" : ", with a trainer playing its lesson") << ", time scale x"
              << opts.time_scale << std::endl;
  }
  std::atomic<bool> stop_watch{false};
  std::thread watcher([&] {
    for (int i = 0; i < 50 && !rt.services().has(devices::kSimWorldService) && !stop_watch.load(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    watch_time_scale(rt, stop_watch);
  });
  if (!net.tls) std::cerr << "cog node: --insecure: no TLS, any process that reaches " << host << " can join" << std::endl;
  std::cout << "node " << opts.node_name << " listening on " << host << ":" << *bound << std::endl;
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&set, &sig);
    caf::anon_send_exit(rt.node(), caf::exit_reason::user_shutdown);
  });
  {
    caf::scoped_actor self{rt.system()};
    self->monitor(rt.node());
    self->receive([](const caf::down_msg&) {});
  }
  // Wake the waiter if the node stopped by request rather than by a signal.
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  stop_watch = true;
  watcher.join();
  page.reset();  // its streams' taps are actors too
  std::cout << "node " << opts.node_name << " stopped" << std::endl;
  // The node and its supervision tree are down: every actor it made is gone, so CAF's
  // actor_system ends as soon as its own threads do. An actor left running would make
  // its destructor wait for ever (an unsupervised second shell did, before 2026-12-13's
  // fix): bounded here, said in one line, and not waited for.
  if (!await_no_actors(rt.system(), std::chrono::seconds(10))) {
    std::cerr << "cog node: " << rt.system().registry().running()
              << " actors still running 10 s after the node stopped; not waiting for them" << std::endl;
    rt.system().await_actors_before_shutdown(false);
    return 1;
  }
  return 0;
}

}  // namespace cog::apps
