// The ROS 1 (roscpp) baseline of net_roundtrip_bench: two nodes on loopback, started by
// the benchmark (tests/net_roundtrip_ros1.cpp) with its own rosmaster.
//
//   ros1_pingpong echo   subscribes /ping and republishes each message on /pong
//   ros1_pingpong ping   publishes /ping, subscribes /pong; prints "ready" once a message
//                        went round; then for each line "N" on stdin does N round trips,
//                        one in flight, and prints the gaps between returns (µs) on one line
//
// Replies go to stdout, roscpp's own output to stderr. Both subscribe with
// TransportHints().tcpNoDelay() and exit when stdin closes. The message is a
// std_msgs/Float64MultiArray of 6 values (cog's bench port carries a Vector of 6 doubles).
#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

using Msg = std_msgs::Float64MultiArray;
constexpr double kWarmMark = -1;  // data[0] of warm-up messages, which the ping side drops
FILE* reply = stdout;             // to the benchmark (stdout itself gets roscpp's INFO lines)

void say(const std::string& s) {
  std::fputs((s + "\n").c_str(), reply);
  std::fflush(reply);
}

Msg sample(double first) {
  Msg m;
  m.data = {first, 1, 2, 3, 4, 5};
  return m;
}

// ros::shutdown() when the benchmark closes our stdin.
void shutdown_on_eof() {
  std::thread([] {
    std::string line;
    while (std::getline(std::cin, line)) {
    }
    ros::shutdown();
  }).detach();
}

int echo() {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<Msg>("pong", 1);
  ros::Subscriber sub = nh.subscribe<Msg>(
      "ping", 1, [&](const Msg::ConstPtr& m) { pub.publish(*m); }, ros::VoidConstPtr(),
      ros::TransportHints().tcpNoDelay());
  say("ready");
  shutdown_on_eof();
  ros::spin();
  return 0;
}

// The ping side's state: like tests/net_rounds.hpp Rounds, one in flight.
struct Ping {
  std::mutex m;
  std::condition_variable cv;
  bool warm = false;
  long count = 0, target = 0;
  std::chrono::steady_clock::time_point last;
  std::vector<double> us;
  ros::Publisher pub;

  void on_pong(const Msg::ConstPtr& msg) {
    const auto now = std::chrono::steady_clock::now();
    bool again = false;
    {
      std::lock_guard<std::mutex> g(m);
      if (!msg->data.empty() && msg->data[0] == kWarmMark) {
        warm = true;
      } else {
        if (count > 0) us.push_back(std::chrono::duration<double, std::micro>(now - last).count());
        last = now;
        again = ++count < target;
      }
    }
    if (again)
      pub.publish(*msg);
    else
      cv.notify_all();
  }
};

int ping() {
  ros::NodeHandle nh;
  Ping p;
  p.pub = nh.advertise<Msg>("ping", 1);
  ros::Subscriber sub = nh.subscribe<Msg>("pong", 1, &Ping::on_pong, &p, ros::TransportHints().tcpNoDelay());
  ros::AsyncSpinner spinner(1);
  spinner.start();
  // Until the links both ways are up: warm-up messages (on_pong drops them when back).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    if (p.pub.getNumSubscribers() > 0) p.pub.publish(sample(kWarmMark));
    std::unique_lock<std::mutex> g(p.m);
    if (p.cv.wait_for(g, std::chrono::milliseconds(200), [&] { return p.warm; })) break;
    if (std::chrono::steady_clock::now() > give_up || !ros::ok()) {
      std::cerr << "ros1_pingpong: no message came back from the echo node\n";
      return 2;
    }
  }
  say("ready");
  std::string line;
  while (std::getline(std::cin, line)) {
    const long n = std::stol(line);
    {
      std::lock_guard<std::mutex> g(p.m);
      p.count = 0;
      p.target = n;
      p.us.clear();
    }
    p.pub.publish(sample(0));
    std::unique_lock<std::mutex> g(p.m);
    p.cv.wait(g, [&] { return p.count >= p.target; });
    std::string out;
    char buf[32];
    for (double v : p.us) {
      std::snprintf(buf, sizeof buf, "%.3f ", v);
      out += buf;
    }
    say(out);
  }
  spinner.stop();
  ros::shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode != "echo" && mode != "ping") {
    std::cerr << "usage: ros1_pingpong echo|ping (started by net_roundtrip_bench)\n";
    return 1;
  }
  reply = fdopen(dup(1), "w");
  dup2(2, 1);  // roscpp prints INFO on stdout: to the log with the rest
  ros::init(argc, argv, "cog_bench_" + mode);
  for (int i = 0; !ros::master::check(); ++i) {  // the benchmark's rosmaster is starting
    if (i == 600) {
      std::cerr << "ros1_pingpong: no rosmaster at " << ros::master::getURI() << " after 60 s\n";
      return 2;
    }
    ros::WallDuration(0.1).sleep();
  }
  return mode == "echo" ? echo() : ping();
}
