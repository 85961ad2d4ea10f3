#pragma once
// The page's JSON API over a node's control plane (docs/page.md "API"): each answer is
// built from the control requests `cog sok` sends (LS, FIND, TREE, and the request
// `cog sok VERB ...` makes from its words), so the page can do and is refused exactly
// what the command line can do and is refused. No HTTP here: web/server.cpp maps routes
// onto these functions.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "messages/control.pb.h"

namespace cog::web {

/// Sends one control request to the node and returns its reply (an error reply when the
/// node does not answer).
using ControlCall = std::function<msg::ControlReply(const msg::ControlRequest&)>;

/// An HTTP status and its JSON body ({"error": "..."} when status >= 400).
struct ApiReply {
  int status = 200;
  nlohmann::json body;
};

/// The largest `args` list and word a change may carry.
inline constexpr std::size_t kMaxWords = 64, kMaxWordBytes = 4096;

/// GET /api/ls: {"modules": [module_json ...]} (the whole rack, as `cog sok ls --json`).
ApiReply api_ls(const ControlCall& call);
/// GET /api/registry: pamet's model registry (as `cog sok registry --json`).
ApiReply api_registry(const ControlCall& call);
/// GET /api/tree: {"text": the supervision tree as `cog sok tree` prints it}.
ApiReply api_tree(const ControlCall& call);
/// GET /api/clock: the node's robot time {"robot_time_s", "time_scale", "paused", "text"}
/// (changed by POST /api/sok with the words `clock --scale K`, `clock --pause`, `clock --run`).
ApiReply api_clock(const ControlCall& call);
/// GET /api/checkpoints: {"db": text, "checkpoints": [checkpoint_json ...]} in the node's db.
ApiReply api_checkpoints(const ControlCall& call);
/// GET /api/module?name=M: module_json of M plus "param_memory" (parsed when it is JSON,
/// else {"bytes": N}); 404 for an unknown module.
ApiReply api_module(const ControlCall& call, const std::string& name);
/// POST /api/sok with body {"args": ["kill", "movers/hand", "--hold"]}: the words of
/// `cog sok` (not echo, registry, --node or --certs), parsed as the command line parses
/// them. 400 and nothing sent for a body that is not such JSON or words it refuses, 409
/// with the node's one line when the node refuses, else {"ok": true, "text": ...}.
ApiReply api_sok(const ControlCall& call, const std::string& body);

/// {"error": what} with `status`.
ApiReply api_error(int status, const std::string& what);

}  // namespace cog::web
