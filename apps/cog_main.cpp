// cog — the command line of the rebuilt Cog software.
#include <cstring>
#include <iostream>

#include <opencv2/core.hpp>

#include "apps/commands.hpp"
#include "apps/help.hpp"
#include "common/check.hpp"
#include "devices/renderer.hpp"

int main(int argc, char** argv) {
  // OpenCV runs on the calling thread: on 128x128 frames its thread pool's hand-offs cost
  // more than they save (a visual lesson on Cog: ~13 ms of CPU per robot-second less
  // without it, the same results bit for bit), and the second core is the render thread's.
  cv::setNumThreads(0);
  cog::devices::rasterise_on_the_drawing_thread();  // llvmpipe too: the render thread draws alone
  using cog::apps::help_text;
  if (argc < 2) {
    std::cerr << help_text("");
    return 2;
  }
  const std::string cmd = argv[1];
  const std::string path = cog::apps::command_path(argc, argv);
  if (cog::apps::asks_for_help(argc, argv)) {  // `cog help`, `cog CMD ... --help`, `-h`
    std::cout << help_text(cmd == "help" ? cog::apps::command_path(argc - 1, argv + 1) : path);
    return 0;
  }
  const std::string see = path.empty() ? " (see cog --help)" : " (see cog " + path + " --help)";
  try {
    if (cmd == "completion") {
      if (argc != 3 || std::strcmp(argv[2], "bash")) throw cog::InputError("usage: cog completion bash");
      std::cout << cog::apps::bash_completion();
      return 0;
    }
    if (cmd == "node") return cog::apps::cmd_node(argc, argv);
    if (cmd == "sok") return cog::apps::cmd_sok(argc, argv);
    if (cmd == "checkpoint") return cog::apps::cmd_checkpoint(argc, argv);
    if (cmd == "boot") return cog::apps::cmd_boot(argc, argv);
    if (cmd == "cluster") return cog::apps::cmd_cluster(argc, argv);
    if (cmd == "sim") return cog::apps::cmd_sim(argc, argv);
    if (cmd == "kinds") return cog::apps::cmd_kinds(argc, argv);
    if (cmd == "experiment") return cog::apps::cmd_experiment(argc, argv);
    if (cmd == "demo") return cog::apps::cmd_demo(argc, argv);
    if (cmd == "scenario") return cog::apps::cmd_scenario(argc, argv);
    if (cmd == "life") return cog::apps::cmd_life(argc, argv);
    std::cerr << "cog: unknown command '" << cmd << "'" << see << "\n";
    return 2;
  } catch (const cog::InputError& e) {
    std::cerr << "cog: " << e.what() << see << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "cog: internal error: " << e.what() << "\n";
    return 3;
  }
}
