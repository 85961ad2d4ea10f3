// The table of `cog`'s commands (apps/help.hpp): what each parses and says to --help.
#include "apps/help.hpp"

namespace cog::apps {
namespace {

// Options several commands share.
const OptionDoc kSeed{"seed", "S", "the run's seed (default 1): the same seed, the same run"};
const OptionDoc kJson{"json", "", "print the result as JSON"};
const OptionDoc kNode{"node", "HOST:PORT", "the node to ask (default 127.0.0.1:4242); on a rack, any node of it"};
const OptionDoc kCerts{"certs", "DIR", "the cluster directory of `cog cluster init` (TLS; default $COG_CERTS, else plain TCP)"};
const OptionDoc kDb{"db", "DIR", "the RocksDB checkpoint directory"};
const OptionDoc kBody{"body", "cog|kinematic", "the simulated Cog in MuJoCo (default) or pamet's kinematic stand-in"};
const OptionDoc kFast{"fast", "", "the short variant (the suite's)"};

// `cog node --robot` and `cog boot --rack FILE --robot` (apps/robot_args.hpp).
std::vector<OptionDoc> robot_docs() {
  return {{"robot", "", "boot the simulated robot's whole sok space (body, meso, perception, pamet, trainer)"},
          kBody,
          {"vision", "", "with the cameras rendered, eye/vision and head/control (Cog body)"},
          {"groups", "arm,hand", "the movers groups (default both)"},
          {"stimuli", "tactile,visual", "what the trigger modellers watch (default tactile)"},
          {"lesson", "FILE", "boot what a lesson file asks for, and a trainer playing it"},
          {"fast", "", "the lesson's fast variant"}};
}

template <typename... V>
std::vector<OptionDoc> join(std::vector<OptionDoc> a, const V&... more) {
  (a.insert(a.end(), more.begin(), more.end()), ...);
  return a;
}

std::vector<CommandDoc> make_docs() {
  std::vector<CommandDoc> d;
  d.push_back({"node", "",
               "run a node: a sok space in real time, reachable by tools and by its rack's peers",
               join(std::vector<OptionDoc>{
                        {"insecure", "", "plain TCP, for a development rack on loopback (else --certs)"},
                        kCerts,
                        {"name", "N", "the node's name (default node; on a rack, which node of the rack file)"},
                        {"listen", "HOST:PORT", "where to listen (default 127.0.0.1:4242)"},
                        {"rack", "FILE", "be one node of a rack (textproto); needs --name"},
                        kSeed,
                        {"threads", "N", "CAF scheduler threads (default: the machine's cores)"},
                        kDb,
                        {"restore", "", "come back from the latest checkpoint in --db"},
                        {"checkpoint-every", "MIN", "dump sok space into --db every MIN robot-minutes"},
                        {"example", "", "boot the example network (sine, accumulator, recorder)"},
                        {"time-scale", "K", "robot seconds per wall second, in (0, 100] (default 1)"},
                        {"caf-defaults", "", "CAF's own scheduler and middleman settings (no low-latency tuning)"},
                        {"http", "HOST:PORT", "serve the page (docs/page.md) there; loopback unless a token or --certs"},
                        {"http-token", "T", "the bearer token a change needs (default $COG_HTTP_TOKEN)"},
                        {"http-assets", "DIR", "serve the page from DIR (default the build's web/page)"}},
                    robot_docs()),
               {"cog node --insecure --robot --body kinematic --lesson scenarios/pointing.textproto --fast --time-scale 10",
                "cog node --insecure --robot --body kinematic --http 127.0.0.1:8080",
                "cog node --certs cluster --rack rack.textproto --name n1 --db n1.db"}});
  d.push_back({"sok", "VERB ...", "ask a node about its sok space, or change it", {kNode, kCerts},
               {"cog sok ls --node 127.0.0.1:4242"}});
  d.push_back({"sok ls", "", "list the modules: kind, state, restarts, node, status", {kNode, kCerts, kJson},
               {"cog sok ls --json"}});
  d.push_back({"sok registry", "", "what pamet has learned: movers, controllers, actions, triggers", {kNode, kCerts, kJson},
               {"cog sok registry"}});
  d.push_back({"sok connect", "SRC:OUTPORT DST:INPORT", "connect two ports (types must match)", {kNode, kCerts},
               {"cog sok connect motor/msprings:STATE.arm watch:STATE.in"}});
  d.push_back({"sok disconnect", "SRC:OUTPORT DST:INPORT", "remove a connection", {kNode, kCerts},
               {"cog sok disconnect motor/msprings:STATE.arm watch:STATE.in"}});
  d.push_back({"sok spawn", "KIND NAME [key=value ...]", "start a module of a kind (`cog kinds` lists them)",
               {kNode, kCerts}, {"cog sok spawn signal s1 shape=sine freq=0.5"}});
  d.push_back({"sok kill", "MODULE", "kill a module's body (its supervisor restarts it) — a lesion",
               {kNode, kCerts,
                {"hold", "", "keep it down until `sok resume`"},
                {"for", "DURATION", "with --hold: for this long (90s, 1.5m, 250ms)"},
                {"shell", "", "kill the shell, not only the body"}},
               {"cog sok kill eye/vision --hold", "cog sok kill _PCA/0x1"}});
  d.push_back({"sok suspend", "MODULE", "pause a module (its ports stay connected)", {kNode, kCerts},
               {"cog sok suspend emo/happy"}});
  d.push_back({"sok resume", "MODULE", "resume a suspended or held module", {kNode, kCerts}, {"cog sok resume eye/vision"}});
  d.push_back({"sok exit", "MODULE", "stop a module for good", {kNode, kCerts}, {"cog sok exit s1"}});
  d.push_back({"sok echo", "MODULE:PORT", "print a port's stream", {kNode, kCerts, {"count", "N", "stop after N messages"}},
               {"cog sok echo motor/msprings:STATE.arm --count 5"}});
  d.push_back({"sok tree", "", "the supervision tree", {kNode, kCerts}, {"cog sok tree"}});
  d.push_back({"sok dump", "", "checkpoint sok space (every node of a rack)", {kNode, kCerts, kDb},
               {"cog sok dump --db robot.db"}});
  d.push_back({"sok restore", "", "restore sok space from a checkpoint",
               {kNode, kCerts, kDb, {"id", "ID", "the checkpoint (default the latest)"}},
               {"cog sok restore --db robot.db --id 3"}});
  d.push_back({"sok checkpoints", "", "the checkpoints in the node's db (as the node sees it: any node of a rack)",
               {kNode, kCerts, kDb, kJson}, {"cog sok checkpoints", "cog sok checkpoints --db robot.db"}});
  d.push_back({"sok clock", "", "the node's robot time: read it, change its time scale, pause or run it",
               {kNode, kCerts,
                {"scale", "K", "robot seconds per wall second from now, in (0, 100]"},
                {"pause", "", "robot time stands still (the modules' loops wait)"},
                {"run", "", "robot time runs on from where it stood"}},
               {"cog sok clock", "cog sok clock --scale 4", "cog sok clock --pause"}});
  d.push_back({"sok shutdown", "", "stop the node and wait (at most 60 s) until it is gone", {kNode, kCerts}, {"cog sok shutdown"}});
  d.push_back({"boot", "", "connect a rack's nodes and place the modules on them",
               join(std::vector<OptionDoc>{{"rack", "FILE", "the rack (textproto: nodes and placements)"},
                                           {"example", "", "the example network"},
                                           {"network", "FILE", "a network of modules and connections (msg::Network textproto)"},
                                           kCerts, kSeed},
                    robot_docs()),
               {"cog boot --rack rack.textproto --robot --vision", "cog boot --rack rack.textproto --network net.textproto"}});
  d.push_back({"cluster", "init DIR", "make a cluster's CA and the node and tool certificates", {},
               {"cog cluster init cluster --rack rack.textproto"}});
  d.push_back({"cluster init", "DIR", "make a cluster's CA and the node and tool certificates",
               {{"rack", "FILE", "a certificate for each node of the rack (default one node, 'node')"},
                {"days", "N", "validity in days, 1..36500 (default 3650)"}},
               {"cog cluster init cluster --rack rack.textproto"}});
  d.push_back({"checkpoint", "ls|rm ID", "list or remove checkpoints", {kDb}, {"cog checkpoint ls --db robot.db"}});
  d.push_back({"checkpoint ls", "", "list the checkpoints", {kDb}, {"cog checkpoint ls --db robot.db"}});
  d.push_back({"checkpoint rm", "ID", "remove a checkpoint", {kDb}, {"cog checkpoint rm 3 --db robot.db"}});
  d.push_back({"sim", "", "the example network in virtual time",
               {kSeed, {"duration", "DURATION", "robot time to run (default 10s)"},
                {"digest", "", "print the digest of every delivered message"}, {"ls", "", "list the modules at the end"}},
               {"cog sim --seed 2 --duration 1m --digest"}});
  d.push_back({"kinds", "", "list the module kinds", {}, {"cog kinds"}});
  d.push_back({"experiment", "NAME", "run a reproduction of the thesis (`--list` names them)",
               {kSeed, kJson, kFast, kBody, kDb,
                {"list", "", "list the experiments"},
                {"out", "DIR", "where figures go (default build/experiments)"},
                {"progress", "", "progress lines on stderr"}},
               {"cog experiment transform-noise --fast --json", "cog experiment --list"}});
  d.push_back({"demo", "", "the main job: the curriculum's stages in parallel lanes",
               {kSeed, kJson, kDb, {"body", "cog|kinematic", "run every stage on this body"},
                {"out", "DIR", "where figures go"}, {"jobs", "N", "lanes (default the machine's cores)"}},
               {"cog demo --jobs 2"}});
  d.push_back({"scenario", "run FILE", "play a trainer's lesson on a robot", {}, {"cog scenario run scenarios/pointing.textproto"}});
  d.push_back({"scenario run", "FILE", "play a lesson: in virtual time on a fresh robot, or on a live robot's node",
               {kSeed, kJson, kFast, kBody, kDb,
                {"restore", "DIR", "start from the robot of a checkpoint"},
                {"report", "FILE.html", "the HTML report (default the lesson's name)"},
                {"quiet", "", "no progress lines"},
                {"groups", "arm,hand", "the movers groups of a fresh robot (default the lesson's, else both)"},
                {"stimuli", "tactile,visual", "what a fresh robot's trigger modellers watch"},
                {"power-cut", "", "with --db: checkpoint at the end, print the result, then wait to be killed (cog life)"},
                {"node", "HOST:PORT", "play it on a live robot's node instead"},
                kCerts,
                {"timeout", "S", "with --node: give up after S seconds of wall time"}},
               {"cog scenario run scenarios/pointing.textproto --fast --body kinematic",
                "cog scenario run tests/lessons/point-test.textproto --node 127.0.0.1:4242"}});
  d.push_back({"life", "FILE", "one robot through a life's lessons, each in a new process from the last checkpoint",
               {kSeed, kJson, kFast, kBody, {"out", "DIR", "where the lessons' reports and life.json go"},
                {"db", "DIR", "the life's checkpoint directory (default under --out)"}},
               {"cog life scenarios/curriculum.life.textproto --fast --body kinematic"}});
  d.push_back({"completion", "bash", "print a shell completion script", {}, {"source <(cog completion bash)"}});
  return d;
}

}  // namespace

const std::vector<CommandDoc>& command_docs() {
  static const std::vector<CommandDoc> docs = make_docs();
  return docs;
}

}  // namespace cog::apps
