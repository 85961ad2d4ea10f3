// Control-plane requests as a node receives them: the input is the bytes of
// (control, bytes) sent to a node running in deterministic time with a small network of
// generic modules (`src` → `acc`). Every input must be answered with a ControlReply (virtual
// time may pass for an answer: up to 2 s) and the node must live on. Skipped: SHUTDOWN (ends the node),
// DUMP and RESTORE (checkpoint writes; the read-back has fuzz/checkpoint_fuzz), and the
// recorder kind (it writes files wherever it is told).
#include <memory>
#include <optional>

#include "actors/atoms.hpp"
#include "actors/generic_kinds.hpp"
#include "actors/runtime.hpp"
#include "fuzz/fuzz.hpp"

namespace {

using namespace cog::actors;
using Op = cog::msg::ControlRequest;

const KindRegistry& kinds() {
  static const KindRegistry reg = [] {
    KindRegistry all, safe;
    register_generic_kinds(all);
    for (const auto& n : all.names())
      if (n != "recorder") safe.add(all.get(n));
    return safe;
  }();
  return reg;
}

// A fresh node with its small network every 200 inputs (state stays bounded). Never
// destroyed at exit: CAF's own statics may be gone by then.
Runtime& node() {
  static Runtime* rt = nullptr;
  static int uses = 0;
  if (!rt || ++uses > 200) {
    delete rt;
    RuntimeOptions o;
    o.node_name = "fuzz";
    o.deterministic = true;
    rt = new Runtime(o, kinds());
    rt->build({[] {
                 cog::msg::ModuleSpec s;
                 s.set_kind("signal");
                 s.set_name("src");
                 (*s.mutable_params())["rate"] = "10";
                 return s;
               }(),
               [] {
                 cog::msg::ModuleSpec s;
                 s.set_kind("accumulator");
                 s.set_name("acc");
                 return s;
               }()},
              {[] {
                cog::msg::Connection c;
                c.set_src_module("src");
                c.set_src_port("STATE.out");
                c.set_dst_module("acc");
                c.set_dst_port("STATE.in");
                return c;
              }()});
    uses = 0;
  }
  return *rt;
}

// Sends the raw bytes to the node; the reply's bytes, or nullopt if it never answers.
std::optional<std::string> ask(Runtime& rt, const std::string& bytes) {
  auto out = std::make_shared<std::optional<std::string>>();
  auto n = rt.node();
  rt.system().spawn([=](caf::event_based_actor* self) {
    self->request(n, caf::infinite, control_atom::value, bytes)
        .then([=](const std::string& r) { *out = r; }, [=](const caf::error& e) { *out = "error: " + caf::to_string(e); });
  });
  rt.run();
  for (int i = 0; i < 200 && !*out; ++i) rt.advance(0.01, 0.01);
  return *out;
}

std::vector<std::string> seeds() {
  std::vector<std::string> s;
  auto add = [&](Op r) { s.push_back(r.SerializeAsString()); };
  Op r;
  r.set_op(Op::LS);
  add(r);
  r.set_op(Op::TREE);
  add(r);
  r = {};
  r.set_op(Op::SPAWN);
  r.mutable_spec()->set_kind("lowpass");
  r.mutable_spec()->set_name("lp");
  (*r.mutable_spec()->mutable_params())["tau"] = "0.5";
  add(r);
  r = {};
  r.set_op(Op::CONNECT);
  r.mutable_connection()->set_src_module("src");
  r.mutable_connection()->set_src_port("STATE.out");
  r.mutable_connection()->set_dst_module("acc");
  r.mutable_connection()->set_dst_port("STATE.in");
  add(r);
  r.set_op(Op::DISCONNECT);
  add(r);
  for (auto op : {Op::KILL, Op::SUSPEND, Op::RESUME, Op::EXIT}) {
    r = {};
    r.set_op(op);
    r.set_module("acc");
    add(r);
  }
  r = {};
  r.set_op(Op::KILL);
  r.set_module("src");
  r.set_hold(true);
  r.set_hold_for_s(0.5);
  add(r);
  r.set_hold(false);
  r.set_shell(true);
  add(r);
  return s;
}

}  // namespace

COG_FUZZ_INITIALIZE(seeds)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = cog::fuzz::text(data, size);
  Op req;
  if (req.ParseFromString(bytes) && (req.op() == Op::SHUTDOWN || req.op() == Op::DUMP || req.op() == Op::RESTORE))
    return 0;
  cog::fuzz::guard([&] {
    const auto reply = ask(node(), bytes);
    if (!reply) {
      std::fprintf(stderr, "cog fuzz: the node never answered a control request\n");
      std::abort();
    }
    cog::msg::ControlReply r;
    if (reply->rfind("error: ", 0) == 0 || !r.ParseFromString(*reply)) {  // the node died, or garbled its reply
      std::fprintf(stderr, "cog fuzz: the node's reply is not a ControlReply: %s\n", reply->c_str());
      std::abort();
    }
  });
  return 0;
}
