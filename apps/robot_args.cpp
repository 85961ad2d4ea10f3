#include "apps/robot_args.hpp"

#include <google/protobuf/text_format.h>

#include <sstream>

#include "common/check.hpp"
#include "scenarios/learner.hpp"
#include "scenarios/scenario_file.hpp"

namespace cog::apps {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

RobotArgs robot_args(const Args& args, std::uint64_t seed) {
  RobotArgs r;
  r.fast = args.flag("fast");
  const std::string body = args.get("body", "");
  if (args.has("lesson")) {
    COG_REQUIRE(!args.has("groups") && !args.has("stimuli"), "--lesson gives the robot its groups and stimuli: drop --groups/--stimuli");
    const auto s = pamet::load_scenario(args.get("lesson", ""));
    r.config = pamet::robot_config(s, body, r.fast, seed);
    google::protobuf::TextFormat::PrintToString(s, &r.lesson_text);
  } else {
    COG_REQUIRE(!r.fast, "--fast is the fast variant of a --lesson");
    r.config.body = body.empty() ? pamet::kCogBody : body;
    if (args.has("groups")) r.config.groups = split_list(args.get("groups", ""));
    r.config.stimuli = args.has("stimuli") ? split_list(args.get("stimuli", "")) : std::vector<std::string>{"tactile"};
    r.config.seed = seed;
    r.config.params = pamet::learner_params(r.config.body, false);
  }
  r.config.vision = args.flag("vision");
  r.config.real_time = true;
  pamet::plan_robot(r.config);  // refuses a bad config here, before anything is spawned
  return r;
}

}  // namespace cog::apps
