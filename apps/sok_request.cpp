#include "apps/sok_request.hpp"

#include <cmath>
#include <filesystem>

#include "actors/robot_clock.hpp"
#include "actors/runtime.hpp"
#include "common/check.hpp"

namespace cog::apps {
namespace {

msg::Connection parse_connection(const std::vector<std::string>& pos) {
  COG_REQUIRE(pos.size() == 3, "usage: cog sok connect|disconnect SRC:OUTPORT DST:INPORT");
  auto [sm, sp] = actors::split_port_ref(pos[1]);
  auto [dm, dp] = actors::split_port_ref(pos[2]);
  msg::Connection c;
  c.set_src_module(sm);
  c.set_src_port(sp);
  c.set_dst_module(dm);
  c.set_dst_port(dp);
  return c;
}

}  // namespace

std::optional<msg::ControlRequest> sok_request(const Args& args) {
  const auto& pos = args.positional();
  COG_REQUIRE(!pos.empty(),
              "usage: cog sok ls|registry|connect|disconnect|spawn|kill|suspend|resume|exit|echo|tree|dump|restore|checkpoints|clock|shutdown ... "
              "[--node HOST:PORT]");
  const std::string verb = pos[0];
  msg::ControlRequest req;
  using Op = msg::ControlRequest;
  auto need_module = [&]() {
    COG_REQUIRE(pos.size() == 2, "usage: cog sok " << verb << " MODULE");
    req.set_module(pos[1]);
  };
  if (verb == "ls") {
    req.set_op(Op::LS);
  } else if (verb == "connect" || verb == "disconnect") {
    req.set_op(verb == "connect" ? Op::CONNECT : Op::DISCONNECT);
    *req.mutable_connection() = parse_connection(pos);
  } else if (verb == "spawn") {
    COG_REQUIRE(pos.size() >= 3, "usage: cog sok spawn KIND NAME [key=value ...]");
    req.set_op(Op::SPAWN);
    req.mutable_spec()->set_kind(pos[1]);
    req.mutable_spec()->set_name(pos[2]);
    for (size_t i = 3; i < pos.size(); ++i) {
      const auto eq = pos[i].find('=');
      COG_REQUIRE(eq != std::string::npos && eq > 0, "parameter '" << pos[i] << "' is not key=value");
      (*req.mutable_spec()->mutable_params())[pos[i].substr(0, eq)] = pos[i].substr(eq + 1);
    }
  } else if (verb == "kill") {
    need_module();
    req.set_op(Op::KILL);
    req.set_hold(args.flag("hold"));
    req.set_shell(args.flag("shell"));
    if (args.has("for")) {
      COG_REQUIRE(args.flag("hold"), "--for needs --hold");
      req.set_hold_for_s(parse_duration_s(args.get("for", "0")));
    }
  } else if (verb == "suspend" || verb == "resume" || verb == "exit") {
    need_module();
    req.set_op(verb == "suspend" ? Op::SUSPEND : verb == "resume" ? Op::RESUME : Op::EXIT);
  } else if (verb == "dump" || verb == "restore") {
    COG_REQUIRE(pos.size() == 1, "usage: cog sok " << verb << " [--db DIR]" << (verb == "restore" ? " [--id ID]" : ""));
    req.set_op(verb == "dump" ? Op::DUMP : Op::RESTORE);
    // A relative --db is taken from where the command runs (the node may run elsewhere).
    if (args.has("db")) req.set_db(std::filesystem::absolute(args.get("db", "")).lexically_normal().string());
    if (args.has("id")) {
      COG_REQUIRE(verb == "restore", "--id is for restore");
      const long id = args.get_int("id", 0);
      COG_REQUIRE(id > 0, "--id must be a checkpoint id >= 1");
      req.set_checkpoint_id(static_cast<std::uint64_t>(id));
    }
  } else if (verb == "checkpoints") {
    COG_REQUIRE(pos.size() == 1, "usage: cog sok checkpoints [--db DIR]");
    req.set_op(Op::CHECKPOINTS);
    if (args.has("db")) req.set_db(std::filesystem::absolute(args.get("db", "")).lexically_normal().string());
  } else if (verb == "clock") {
    COG_REQUIRE(pos.size() == 1, "usage: cog sok clock [--scale K] [--pause | --run]");
    COG_REQUIRE(!(args.flag("pause") && args.flag("run")), "--pause and --run exclude each other");
    req.set_op(Op::CLOCK);
    if (args.has("scale")) {
      const double k = args.get_double("scale", 0);
      COG_REQUIRE(std::isfinite(k) && k > 0 && k <= actors::kMaxTimeScale,
                  "--scale: the time scale must be in (0, " << actors::kMaxTimeScale << "] robot seconds per wall second");
      req.set_time_scale(k);
    }
    req.set_clock_run(args.flag("pause") ? Op::CLOCK_PAUSE : args.flag("run") ? Op::CLOCK_RUN : Op::CLOCK_KEEP);
  } else if (verb == "tree") {
    COG_REQUIRE(pos.size() == 1, "usage: cog sok tree");
    req.set_op(Op::TREE);
  } else if (verb == "shutdown") {
    req.set_op(Op::SHUTDOWN);
  } else if (verb == "echo") {
    COG_REQUIRE(pos.size() == 2, "usage: cog sok echo MODULE:PORT [--count N]");
    return std::nullopt;
  } else {
    throw InputError("unknown sok command '" + verb + "'");
  }
  return req;
}

}  // namespace cog::apps
