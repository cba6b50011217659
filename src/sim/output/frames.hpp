// frames.hpp (internal): the observer that renders a frame every 1/fps of simulated time into
// PNG files and/or the video pipe, with --overlay the brain panel beside the view.
#pragma once

#include <filesystem>
#include <memory>

#include "playful/render/config.hpp"
#include "playful/render/renderer.hpp"
#include "playful/render/video.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/output/run_options.hpp"
#include "sim/output/brain_panel.hpp"

namespace playful::sim {

/// Renders at a fixed rate of simulated time, independent of the physics step and run speed.
class FrameObserver : public StepObserver {
 public:
  /// starts the renderer, the frame folder and/or ffmpeg as the options ask; with
  /// options.overlay the brain panel of `overlay`'s width, labelled from `modes` (may be null)
  FrameObserver(const Experiment& e, const RunOptions& options, const render::RenderConfig& render,
                const render::CameraConfig& camera, const render::VideoConfig& video,
                const render::OverlayConfig& overlay = {}, const ModesObserver* modes = nullptr);
  void observe(const Experiment& e) override;
  /// closes the video and renames it to video.mp4 (throws with ffmpeg's message if it failed)
  void finish();
  /// frames rendered
  long frames() const { return frames_; }

 private:
  render::Renderer renderer_;
  std::unique_ptr<render::FrameWriter> png_;
  std::unique_ptr<render::VideoWriter> video_;
  std::unique_ptr<BrainPanel> panel_;
  Scene scene_;
  double period_;
  double next_ = 0;
  long frames_ = 0;
  std::filesystem::path out_;
};

}  // namespace playful::sim
