#include "web/stream.hpp"

#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>

#include "actors/atoms.hpp"
#include "actors/payload.hpp"
#include "messages/control.pb.h"

namespace cog::web {

struct PortStream::Queue {
  std::mutex m;
  std::condition_variable cv;
  std::deque<std::string> lines;
  std::size_t max = 0;
  std::uint64_t dropped = 0;
};

namespace {

std::string line_of(const actors::Payload& p) {
  double t = 0;
  std::vector<double> v;
  nlohmann::json j;
  if (actors::payload_values(p, t, v)) {
    j["t"] = t;
    j["v"] = v;
  } else {
    const double pt = actors::payload_time(p);
    j["t"] = std::isfinite(pt) ? nlohmann::json(pt) : nlohmann::json(nullptr);
    j["text"] = actors::payload_to_text(p);
  }
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

PortStream::PortStream(caf::actor_system& sys, const caf::actor& node, const std::string& module, const std::string& port,
                       std::size_t max_lines)
    : q_(std::make_shared<Queue>()) {
  q_->max = max_lines;
  auto q = q_;
  tap_ = sys.spawn([q](caf::event_based_actor*) -> caf::behavior {
    return {[q](actors::data_atom, std::uint32_t, std::uint64_t, const actors::Payload& p) {
      auto line = line_of(p);
      {
        std::lock_guard<std::mutex> lk(q->m);
        if (q->lines.size() >= q->max) {
          q->lines.pop_front();
          ++q->dropped;
        }
        q->lines.push_back(std::move(line));
      }
      q->cv.notify_one();
    }};
  });
  caf::scoped_actor self{sys};
  msg::ControlReply reply;
  self->request(node, std::chrono::seconds(10), actors::tap_atom::value, module, port, tap_)
      .receive([&](const std::string& r) { reply.ParseFromString(r); },
               [&](const caf::error& e) { reply.set_error("node did not answer: " + sys.render(e)); });
  if (!reply.ok()) error_ = reply.error().empty() ? "the node refused to tap " + module + ":" + port : reply.error();
}

PortStream::~PortStream() { caf::anon_send_exit(tap_, caf::exit_reason::user_shutdown); }

std::vector<std::string> PortStream::take(std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lk(q_->m);
  q_->cv.wait_for(lk, wait, [&] { return !q_->lines.empty(); });
  std::vector<std::string> out(std::make_move_iterator(q_->lines.begin()), std::make_move_iterator(q_->lines.end()));
  q_->lines.clear();
  return out;
}

std::uint64_t PortStream::dropped() const {
  std::lock_guard<std::mutex> lk(q_->m);
  return q_->dropped;
}

}  // namespace cog::web
