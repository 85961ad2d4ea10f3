// `cog node`: runs a node in real time until SIGINT/SIGTERM or `cog sok` asks it to stop.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "actors/atoms.hpp"
#include "actors/cluster.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "apps/cli_args.hpp"
#include "apps/commands.hpp"
#include "common/check.hpp"

namespace cog::apps {

int cmd_node(int argc, char** argv) {
  Args args(argc, argv, 2, {"example", "restore", "insecure", "caf-defaults"},
            {"name", "listen", "seed", "threads", "db", "checkpoint-every", "rack", "certs"});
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
  actors::Runtime rt(opts, kinds);
  auto bound = actors::publish_node(rt.system(), rt.node(), host, port);
  COG_REQUIRE(bound, "cannot listen on " << host << ":" << port << ": " << rt.system().render(bound.error()));
  if (args.flag("example")) {
    rt.build(actors::example_network_modules(), actors::example_network_connections());
  }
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
  std::cout << "node " << opts.node_name << " stopped" << std::endl;
  // The node and its supervision tree are down and every checkpoint write was synced
  // (persistence is SIGKILL-safe), so the process ends here: CAF's actor_system
  // destructor can wait forever on a utility actor after a busy shutdown (seen in CI).
  // The reply to a `cog sok shutdown` is written by the middleman's thread: give it a
  // moment to reach the socket, or the caller would wait for a reply that never leaves.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::fflush(nullptr);
  std::_Exit(0);
}

}  // namespace cog::apps
