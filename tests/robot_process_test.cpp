// The robot on nodes, through real `cog` processes on loopback: a node boots the robot and
// a trainer teaches it; it is checkpointed, SIGKILLed and restored with what it learned
// still working; deterministic and live checkpoints restore into each other; a 3-node rack
// runs the simulated Cog (body and meso, perception, pamet on three nodes) with streams
// crossing nodes, a lesion, and the placement rule of the MuJoCo instance.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "tests/process.hpp"

namespace cog::testing {
namespace {

namespace fs = std::filesystem;

std::string source(const std::string& rel) { return source_path(rel); }

fs::path scratch(const std::string& name) { return scratch_dir(name); }

// Ports from the process id (below the ephemeral range), so parallel runs do not collide.
int base_port(int offset) { return 21000 + (getpid() % 2000) * 4 + offset; }

nlohmann::json cog_json(const std::vector<std::string>& args) {
  auto r = run_cog(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

const nlohmann::json* module(const nlohmann::json& ls, const std::string& name) {
  for (const auto& m : ls)
    if (m["name"] == name) return &m;
  return nullptr;
}

// Polls `done` every 0.5 s for up to timeout_s; returns whether it held.
bool wait_until(const std::function<bool()>& done, int timeout_s) {
  for (int i = 0; i < 2 * timeout_s; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  return done();
}

bool trainer_done(const std::string& node) {
  const auto ls = cog_json({"sok", "ls", "--json", "--node", node});
  const auto* t = module(ls, "trainer");
  return t && (*t)["status"].get<std::string>().find("done") != std::string::npos;
}

// The values of the one Vector that `cog sok echo MODULE:PORT --count 1` prints.
std::vector<double> echo_vector(const std::string& port, const std::string& node) {
  const auto r = run_cog({"sok", "echo", port, "--count", "1", "--node", node});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<double> v;
  static const std::regex value(R"(v: (-?[0-9.eE+-]+))");
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), value); it != std::sregex_iterator(); ++it)
    v.push_back(std::stod((*it)[1]));
  return v;
}

// A node boots the stand-in robot and a trainer with a lesson; at ten times real time it
// learns the hand's movers, the pointing actor and its tap trigger. Dumped, SIGKILLed and
// restored, the robot has them all back, the actor (driven by hand through an activator)
// still brings the hand to its posture, and a kill of the actor's body restarts it with
// its goal intact.
TEST(RobotProcess, ARobotOnANodeLearnsAndComesBackFromACheckpoint) {
  const auto dir = scratch("robot_node");
  const auto addr = "127.0.0.1:" + std::to_string(base_port(0));
  const auto db = (dir / "db").string();
  nlohmann::json before;
  {
    Daemon node({"node", "--insecure", "--listen", addr, "--robot", "--body", "kinematic", "--lesson",
                 source("tests/lessons/point-learn.textproto"), "--time-scale", "10", "--db", db},
                "listening on");
    const auto ls = cog_json({"sok", "ls", "--json", "--node", addr});
    for (const char* m : {"body", "movers/hand", "emo/happy", "age", "proto-mover-modeller", "proto-controller",
                          "proto-action-modeller", "proto-trigger-modeller", "trainer"})
      EXPECT_NE(module(ls, m), nullptr) << m << " is not in sok space";
    ASSERT_TRUE(wait_until([&] { return trainer_done(addr); }, 240)) << "the lesson did not end";
    before = cog_json({"sok", "registry", "--json", "--node", addr});
    ASSERT_EQ(before["movers"].size(), 2u) << before.dump();
    ASSERT_EQ(before["actors"].size(), 1u) << before.dump();
    ASSERT_EQ(before["triggers"].size(), 1u) << before.dump();
    // What pamet spawned is a first-class module: listed, in the supervision tree.
    const auto actor = before["actors"][0]["name"].get<std::string>();
    EXPECT_EQ(actor.substr(0, 7), "_PCA/0x");
    EXPECT_NE(run_cog({"sok", "tree", "--node", addr}).out.find(actor), std::string::npos);
    const auto dump = run_cog({"sok", "dump", "--db", db, "--node", addr});
    ASSERT_EQ(dump.exit_code, 0) << dump.err;
    node.stop(SIGKILL);  // a power cut
  }
  Daemon back({"node", "--insecure", "--listen", addr, "--db", db, "--restore", "--time-scale", "10"}, "listening on");
  back.wait_for("restored checkpoint");
  const auto after = cog_json({"sok", "registry", "--json", "--node", addr});
  ASSERT_EQ(after["actors"].size(), 1u) << after.dump();
  ASSERT_EQ(after["triggers"].size(), 1u) << after.dump();
  const auto& a = after["actors"][0];
  const auto name = a["name"].get<std::string>();
  EXPECT_EQ(name, before["actors"][0]["name"]);
  EXPECT_EQ(a["goal"], before["actors"][0]["goal"]);
  EXPECT_EQ(after["triggers"][0]["actor"], name);
  EXPECT_EQ(after["movers"].size(), 2u);

  // A hand on the actor's ACT.in: the hand goes to the learned posture.
  ASSERT_EQ(run_cog({"sok", "spawn", "activator", "hand-on", "--node", addr}).exit_code, 0);
  ASSERT_EQ(run_cog({"sok", "connect", "hand-on:AOUT.out", name + ":ACT.in", "--node", addr}).exit_code, 0);
  const auto goal = a["goal"].get<std::vector<double>>();
  const auto axes = a["axes"].get<std::vector<int>>();
  auto near_goal = [&] {
    const auto q = echo_vector("body:STATE.hand", addr);
    bool near = q.size() == goal.size();
    for (int ax : axes) near = near && std::fabs(q[static_cast<std::size_t>(ax)] - goal[static_cast<std::size_t>(ax)]) < 0.1;
    return near;
  };
  EXPECT_TRUE(wait_until(near_goal, 20)) << "the restored actor does not bring the hand to its goal";

  // Its body killed: restarted by its shell, goal intact.
  ASSERT_EQ(run_cog({"sok", "kill", name, "--node", addr}).exit_code, 0);
  const auto ls = cog_json({"sok", "ls", "--json", "--node", addr});
  ASSERT_NE(module(ls, name), nullptr);
  EXPECT_EQ((*module(ls, name))["restarts"], 1);
  const auto again = cog_json({"sok", "registry", "--json", "--node", addr});
  ASSERT_EQ(again["actors"].size(), 1u);
  EXPECT_EQ(again["actors"][0]["goal"], a["goal"]);
  EXPECT_TRUE(wait_until(near_goal, 20)) << "the actor restarted without its goal";
}

// A checkpoint written by a deterministic lesson restores onto a live node, where a second
// lesson tests what was learned; the live node's checkpoint restores into a deterministic
// run, which tests it again. Robot time goes on across all three.
TEST(RobotProcess, DeterministicAndLiveCheckpointsRestoreIntoEachOther) {
  const auto dir = scratch("robot_det_live");
  const auto addr = "127.0.0.1:" + std::to_string(base_port(1));
  const auto d1 = (dir / "det").string(), d2 = (dir / "live").string();
  const auto learned = cog_json({"scenario", "run", source("tests/lessons/point-learn.textproto"), "--db", d1, "--quiet",
                                 "--json", "--report", (dir / "learn.html").string()});
  ASSERT_EQ(learned["measurements"]["triggers"], 1.0) << learned.dump();
  const double t_learned = learned["robot_time_s"].get<double>();
  double t_live = 0;
  {
    Daemon live({"node", "--insecure", "--listen", addr, "--db", d1, "--restore", "--time-scale", "20"}, "listening on");
    live.wait_for("restored checkpoint");
    const auto test = cog_json({"scenario", "run", source("tests/lessons/point-test.textproto"), "--node", addr, "--quiet",
                                "--json", "--timeout", "300"});
    ASSERT_TRUE(test.contains("measurements")) << test.dump();
    EXPECT_GE(test["measurements"]["hit_rate"].get<double>(), 0.8) << test.dump();
    EXPECT_LE(test["measurements"]["false_rate"].get<double>(), 0.1) << test.dump();
    t_live = test["robot_time_s"].get<double>();
    EXPECT_GT(t_live, t_learned + 600);  // the restored robot's time went on through the 700 s lesson
    ASSERT_EQ(run_cog({"sok", "dump", "--db", d2, "--node", addr}).exit_code, 0);
  }
  const auto det = cog_json({"scenario", "run", source("tests/lessons/point-test.textproto"), "--restore", d2, "--quiet",
                             "--json", "--report", (dir / "test.html").string()});
  ASSERT_TRUE(det.contains("measurements")) << det.dump();
  EXPECT_GE(det["measurements"]["hit_rate"].get<double>(), 0.8) << det.dump();
  EXPECT_EQ(det["measurements"]["triggers"], 1.0);
  EXPECT_GT(det["robot_time_s"].get<double>(), t_live);
  // A checkpoint of another body is refused in one line, nothing run.
  const auto wrong = run_cog({"scenario", "run", source("tests/lessons/point-test.textproto"), "--restore", d2, "--body",
                              "cog", "--quiet", "--json"});
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.err.find("holds no cog robot"), std::string::npos) << wrong.err;
}

// The simulated Cog across three nodes: body and meso on n1, perception on n2, pamet on
// n3. Frames go from n1's framegrabbers to eye/vision on n2, touch (n2) feeds emo/happy
// (n3), the mover modellers pamet spawns at run time land on n3 and read n1's joints.
// `kill eye/vision --hold` (sent to any node) stops vision while the body runs on;
// `resume` brings it back. The glue may run only beside sim/world.
TEST(RobotProcess, ThreeNodeRackRunsTheSimulatedCog) {
  const auto dir = scratch("robot_rack");
  const int p1 = base_port(0), p2 = p1 + 1, p3 = p1 + 2;
  const auto rack = (dir / "rack.textproto").string();
  std::ofstream(rack) << "name: \"cog3\"\n"
                      << "nodes { name: \"n1\" host: \"127.0.0.1\" port: " << p1 << " }\n"
                      << "nodes { name: \"n2\" host: \"127.0.0.1\" port: " << p2 << " }\n"
                      << "nodes { name: \"n3\" host: \"127.0.0.1\" port: " << p3 << " }\n"
                      << "placements { prefix: \"sim/\" node: \"n1\" }\n"
                      << "placements { prefix: \"glue/\" node: \"n1\" }\n"
                      << "placements { prefix: \"motor/\" node: \"n1\" }\n"
                      << "placements { prefix: \"touch\" node: \"n2\" }\n"
                      << "placements { prefix: \"eye/\" node: \"n2\" }\n"
                      << "placements { prefix: \"head/\" node: \"n2\" }\n"
                      << "placements { prefix: \"movers/\" node: \"n3\" }\n"
                      << "placements { prefix: \"proto-\" node: \"n3\" }\n"
                      << "placements { prefix: \"_\" node: \"n3\" }\n"
                      << "placements { prefix: \"emo/\" node: \"n3\" }\n"
                      << "placements { prefix: \"age\" node: \"n3\" }\n";
  const auto a1 = "127.0.0.1:" + std::to_string(p1), a2 = "127.0.0.1:" + std::to_string(p2),
             a3 = "127.0.0.1:" + std::to_string(p3);
  Daemon n1({"node", "--insecure", "--rack", rack, "--name", "n1", "--db", (dir / "n1").string()}, "listening on");
  Daemon n2({"node", "--insecure", "--rack", rack, "--name", "n2", "--db", (dir / "n2").string()}, "listening on");
  Daemon n3({"node", "--insecure", "--rack", rack, "--name", "n3", "--db", (dir / "n3").string()}, "listening on");
  const auto boot = run_cog({"boot", "--rack", rack, "--robot", "--vision"});
  ASSERT_EQ(boot.exit_code, 0) << boot.err;
  EXPECT_NE(boot.out.find("spawned sim/world on n1"), std::string::npos) << boot.out;
  EXPECT_NE(boot.out.find("spawned eye/vision on n2"), std::string::npos) << boot.out;
  EXPECT_NE(boot.out.find("spawned proto-mover-modeller on n3"), std::string::npos) << boot.out;

  // Streams crossing nodes: frames n1 → n2 (eye/vision's features), pots n1 → n3
  // (through emo/happy's reward from touch on n2 fed by n1's uei).
  EXPECT_EQ(echo_vector("eye/vision:STATE.features", a2).size(), 6u);
  EXPECT_EQ(echo_vector("emo/happy:STATE.reward", a3).size(), 1u);
  // pamet's run-time modules: spawned by proto-mover-modeller on n3, fed from n1.
  ASSERT_TRUE(wait_until(
      [&] {
        const auto ls = cog_json({"sok", "ls", "--json", "--node", a3});
        for (const auto& m : ls)
          if (m["name"].get<std::string>().rfind("_MvMOD/", 0) == 0 && m["node"] == "n3")
            for (const auto& c : m["connections"])
              if (c["src"] == "motor/msprings:STATE.arm") return true;
        return false;
      },
      30))
      << "no mover modeller on n3 reading n1's arm";

  // A lesion of vision, asked of n1 (the rack places eye/ on n2): the body runs on.
  ASSERT_EQ(run_cog({"sok", "kill", "eye/vision", "--hold", "--node", a1}).exit_code, 0);
  auto held = cog_json({"sok", "ls", "--json", "--node", a2});
  ASSERT_NE(module(held, "eye/vision"), nullptr);
  EXPECT_EQ((*module(held, "eye/vision"))["state"], "held");
  EXPECT_EQ(echo_vector("motor/msprings:STATE.arm", a1).size(), 6u);
  EXPECT_EQ(echo_vector("emo/happy:STATE.reward", a3).size(), 1u);
  ASSERT_EQ(run_cog({"sok", "resume", "eye/vision", "--node", a3}).exit_code, 0);
  EXPECT_EQ(echo_vector("eye/vision:STATE.features", a2).size(), 6u);
  auto back = cog_json({"sok", "ls", "--json", "--node", a2});
  EXPECT_EQ((*module(back, "eye/vision"))["state"], "running");

  // The placement rule: glue drives the MuJoCo instance of sim/world's node only.
  const auto stray = run_cog({"sok", "spawn", "glue/gyro", "extra/gyro", "--node", a2});
  EXPECT_NE(stray.exit_code, 0);
  EXPECT_NE(stray.err.find("must run on the node of sim/world"), std::string::npos) << stray.err;
  EXPECT_EQ(module(cog_json({"sok", "ls", "--json", "--node", a2}), "extra/gyro"), nullptr);
}

}  // namespace
}  // namespace cog::testing
