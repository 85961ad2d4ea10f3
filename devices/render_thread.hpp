#pragma once
// RenderThread: a thread of its own that owns a Renderer (and so its OpenGL context) and
// draws the camera views it is handed, so that llvmpipe rasterises on another core while
// the caller steps the physics on. The caller takes the views (CameraView::take: no
// OpenGL, cheap) of the sim at the frame's moment, under whatever lock guards the sim,
// and collects the frames before it delivers them. The frames depend only on the views,
// never on when the thread ran: a deterministic caller stays deterministic.
//
//   RenderThread rt(sim, {"left_wide", "right_wide"});
//   rt.submit(sim);                        // at the frame's moment (physics thread)
//   ... step the physics on ...
//   const auto& frames = rt.collect();     // before delivering them; waits if need be
#include <memory>
#include <string>
#include <vector>

#include "common/worker.hpp"
#include "devices/renderer.hpp"

namespace cog::devices {

class RenderThread {
 public:
  /// Starts the thread and builds its Renderer for sim's model, waiting until it is
  /// built; cameras are kCameras names (at least one, else cog::InputError). Throws
  /// RenderError (or InputError) when the Renderer cannot be built, as Renderer would.
  RenderThread(const CogSim& sim, std::vector<std::string> cameras);
  /// Waits for a job in flight, destroys the Renderer on its thread and joins it.
  ~RenderThread();
  RenderThread(const RenderThread&) = delete;
  RenderThread& operator=(const RenderThread&) = delete;

  /// Takes every camera's view of the sim as it is now (on the calling thread; the sim
  /// must not be stepped meanwhile) and has the thread draw them. One job at a time: a
  /// job not yet collected is an error (cog::InputError).
  void submit(const CogSim& sim);
  /// Whether a job was submitted and not yet collected.
  bool pending() const { return pending_; }
  /// Waits for the job to be drawn; its frames, in the cameras' order, valid until the
  /// next submit. Requires pending() (else cog::InputError); rethrows what drawing threw.
  const std::vector<Image>& collect();

  const std::vector<std::string>& cameras() const { return cameras_; }
  /// The OpenGL renderer string of the thread's context.
  const std::string& gl_renderer() const { return gl_renderer_; }

 private:
  std::vector<std::string> cameras_;
  std::vector<std::unique_ptr<CameraView>> views_;
  std::vector<Image> frames_;
  std::string gl_renderer_;
  bool pending_ = false;  // submitted, not collected
  Worker worker_{"cog-render"};
  std::unique_ptr<Renderer> renderer_;  // built, used and destroyed on worker_'s thread
};

}  // namespace cog::devices
