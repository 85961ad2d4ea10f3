// cog — the command line of the rebuilt Cog software.
#include <cstring>
#include <iostream>

#include <opencv2/core.hpp>

#include "apps/commands.hpp"
#include "common/check.hpp"
#include "devices/renderer.hpp"

namespace {
void usage() {
  std::cerr << "usage: cog <command> [options]\n"
               "  node (--certs DIR | --insecure) [--name N] [--listen HOST:PORT] [--example] [--db DIR]\n"
               "       [--checkpoint-every MIN] [--rack FILE [--restore]] [--caf-defaults]  run a node in real time\n"
               "  sok ls|connect|disconnect|spawn|kill [--shell|--hold [--for D]]|suspend|resume|exit|echo|\n"
               "      tree|dump [--db DIR]|restore [--db DIR] [--id ID]|shutdown ... [--node HOST:PORT] [--certs DIR]\n"
               "  boot --rack FILE [--example] [--certs DIR]          connect a rack's nodes and place modules\n"
               "  cluster init DIR [--rack FILE] [--days N]           make a cluster CA and node/tool certificates\n"
               "  checkpoint ls|rm ID [--db DIR]                      list or remove checkpoints\n"
               "  sim --seed S --duration D [--digest]                the example network in virtual time\n"
               "  kinds                                               list module kinds\n"
               "  experiment NAME [--seed S] [--json]                 run a reproduction of the thesis\n"
               "  demo [--body B] [--jobs N] [--seed S] [--out DIR] [--db DIR] [--json]\n"
               "                                                      the main job, its stages in parallel lanes\n"
               "  scenario run FILE [--seed S] [--json] [--fast] [--db DIR]  a trainer's scenario in virtual time\n"
               "  life FILE [--seed S] [--fast] [--body B] [--out DIR] [--db DIR] [--json]  one robot through a life's lessons\n";
}
}  // namespace

int main(int argc, char** argv) {
  // OpenCV runs on the calling thread: on 128x128 frames its thread pool's hand-offs cost
  // more than they save (a visual lesson on Cog: ~13 ms of CPU per robot-second less
  // without it, the same results bit for bit), and the second core is the render thread's.
  cv::setNumThreads(0);
  cog::devices::rasterise_on_the_drawing_thread();  // llvmpipe too: the render thread draws alone
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  try {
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
    std::cerr << "cog: unknown command '" << cmd << "'\n";
    usage();
    return 2;
  } catch (const cog::InputError& e) {
    std::cerr << "cog: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "cog: internal error: " << e.what() << "\n";
    return 3;
  }
}
