#include "web/api.hpp"

#include <vector>

#include "apps/cli_args.hpp"
#include "apps/sok_json.hpp"
#include "apps/sok_request.hpp"
#include "common/check.hpp"
#include "pamet/modules/registry.hpp"

namespace cog::web {
namespace {

// A reply the node refused, as the page's answer: 409 with its one line.
bool refused(const msg::ControlReply& r, ApiReply& out) {
  if (r.ok()) return false;
  out = api_error(409, r.error().empty() ? "the node refused the request" : r.error());
  return true;
}

msg::ControlRequest request(msg::ControlRequest::Op op) {
  msg::ControlRequest req;
  req.set_op(op);
  return req;
}

std::vector<std::string> words_of(const std::string& body) {
  const auto j = nlohmann::json::parse(body, nullptr, false);
  COG_REQUIRE(!j.is_discarded(), "the body is not JSON");
  COG_REQUIRE(j.is_object() && j.contains("args") && j["args"].is_array(),
              "the body must be {\"args\": [\"VERB\", ...]} (the words of `cog sok`)");
  const auto& a = j["args"];
  COG_REQUIRE(!a.empty() && a.size() <= kMaxWords, "args holds 1.." << kMaxWords << " words, got " << a.size());
  std::vector<std::string> words;
  for (const auto& w : a) {
    COG_REQUIRE(w.is_string(), "every word of args is a string, got " << w.dump());
    const auto s = w.get<std::string>();
    COG_REQUIRE(s.size() <= kMaxWordBytes, "a word of args is over " << kMaxWordBytes << " bytes");
    COG_REQUIRE(s.find('\0') == std::string::npos, "a word of args holds a NUL byte");
    words.push_back(s);
  }
  const auto& verb = words[0];
  COG_REQUIRE(verb != "echo", "echo is GET /api/stream?port=MODULE:PORT");
  COG_REQUIRE(verb != "registry" && verb != "ls" && verb != "tree", verb << " is GET /api/" << verb);
  COG_REQUIRE(verb != "clock" || words.size() > 1, "reading the clock is GET /api/clock");
  COG_REQUIRE(verb != "checkpoints", "checkpoints is GET /api/checkpoints");
  return words;
}

}  // namespace

ApiReply api_error(int status, const std::string& what) { return {status, {{"error", what}}}; }

ApiReply api_ls(const ControlCall& call) {
  ApiReply out;
  const auto r = call(request(msg::ControlRequest::LS));
  if (refused(r, out)) return out;
  out.body["modules"] = nlohmann::json::array();
  for (const auto& m : r.modules()) out.body["modules"].push_back(apps::module_json(m));
  return out;
}

ApiReply api_registry(const ControlCall& call) {
  ApiReply out;
  const auto r = call(pamet::find_request());
  if (refused(r, out)) return out;
  out.body = apps::registry_json(r);
  return out;
}

ApiReply api_tree(const ControlCall& call) {
  ApiReply out;
  const auto r = call(request(msg::ControlRequest::TREE));
  if (refused(r, out)) return out;
  out.body["text"] = r.text();
  return out;
}

ApiReply api_clock(const ControlCall& call) {
  ApiReply out;
  const auto r = call(request(msg::ControlRequest::CLOCK));
  if (refused(r, out)) return out;
  out.body = {{"robot_time_s", r.robot_time_s()}, {"time_scale", r.time_scale()}, {"paused", r.paused()}, {"text", r.text()}};
  return out;
}

ApiReply api_checkpoints(const ControlCall& call) {
  ApiReply out;
  const auto r = call(request(msg::ControlRequest::CHECKPOINTS));
  if (refused(r, out)) return out;
  out.body = {{"text", r.text()}, {"checkpoints", nlohmann::json::array()}};
  for (const auto& m : r.checkpoints()) out.body["checkpoints"].push_back(apps::checkpoint_json(m));
  return out;
}

ApiReply api_module(const ControlCall& call, const std::string& name) {
  if (name.empty()) return api_error(400, "name the module: /api/module?name=MODULE");
  auto find = request(msg::ControlRequest::FIND);
  find.set_module(name);  // a prefix: the exact name is picked below
  find.set_with_params(true);
  ApiReply out;
  const auto f = call(find);
  if (refused(f, out)) return out;
  const auto l = call(request(msg::ControlRequest::LS));  // ports, state and status are LS's (FIND reads only the node's table)
  if (refused(l, out)) return out;
  for (const auto& m : l.modules()) {
    if (m.spec().name() != name) continue;
    out.body = apps::module_json(m);
    out.body["param_memory"] = nullptr;
    for (const auto& fm : f.modules()) {
      if (fm.spec().name() != name) continue;
      if (fm.param_memory().empty()) continue;
      const auto pm = nlohmann::json::parse(fm.param_memory(), nullptr, false);
      out.body["param_memory"] = pm.is_discarded() ? nlohmann::json{{"bytes", fm.param_memory().size()}} : pm;
    }
    return out;
  }
  return api_error(404, "unknown module '" + name + "'");
}

ApiReply api_sok(const ControlCall& call, const std::string& body) {
  msg::ControlRequest req;
  try {
    auto words = words_of(body);
    words.insert(words.begin(), {"cog", "sok"});
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    const apps::Args args(static_cast<int>(argv.size()), argv.data(), 2, "sok");
    for (const char* o : {"node", "certs", "count"})  // the page speaks to its own node
      COG_REQUIRE(!args.has(o), "unknown option --" << o << " (the page speaks to its own node)");
    COG_REQUIRE(!args.flag("json"), "--json is for the command line: the page's answers are JSON");
    const auto r = apps::sok_request(args);
    COG_REQUIRE(r, "echo is GET /api/stream?port=MODULE:PORT");
    req = *r;
  } catch (const InputError& e) {
    return api_error(400, e.what());
  }
  ApiReply out;
  const auto reply = call(req);
  if (refused(reply, out)) return out;
  out.body = {{"ok", true}, {"text", reply.text()}};
  if (req.op() == msg::ControlRequest::CLOCK)
    out.body.update({{"robot_time_s", reply.robot_time_s()}, {"time_scale", reply.time_scale()}, {"paused", reply.paused()}});
  if (reply.checkpoint_id()) out.body["checkpoint_id"] = reply.checkpoint_id();
  return out;
}

}  // namespace cog::web
