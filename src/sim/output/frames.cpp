#include "sim/output/frames.hpp"

namespace playful::sim {

namespace {
render::RenderConfig sized(render::RenderConfig c, const RunOptions& o) {
  c.width = o.width;
  c.height = o.height;
  return c;
}
}  // namespace

FrameObserver::FrameObserver(const Experiment& e, const RunOptions& options,
                             const render::RenderConfig& render, const render::CameraConfig& camera,
                             const render::VideoConfig& video, const render::OverlayConfig& overlay,
                             const ModesObserver* modes)
    : renderer_(sized(render, options), camera, options.overlay ? overlay.width : 0),
      period_(1.0 / options.fps) {
  if (options.overlay) panel_ = std::make_unique<BrainPanel>(e, overlay, modes);
  if (options.frames) png_ = std::make_unique<render::FrameWriter>(options.out);
  // the panel widens the frame (and the video) on the right
  if (options.video)
    video_ = std::make_unique<render::VideoWriter>(options.out / "video.part.mp4",
                                                   options.width + renderer_.panel_width(),
                                                   options.height, options.fps, video);
  out_ = options.out;
  // size the scene once
  e.world().export_scene(scene_);
  scene_.shapes.reserve(scene_.shapes.size() + 16);
  next_ = e.time();
}

void FrameObserver::observe(const Experiment& e) {
  if (panel_) panel_->sample(e);
  if (e.time() + 1e-9 < next_) return;
  next_ += period_;
  // export the world and draw it
  scene_.clear();
  e.world().export_scene(scene_);
  scene_.focus = e.robot().main_body().position();
  const auto& image = panel_ ? renderer_.render(scene_, e.time(), panel_->data(e))
                             : renderer_.render(scene_, e.time());
  if (png_) png_->write(image);
  if (video_) video_->write(image);
  ++frames_;
}

void FrameObserver::finish() {
  if (!video_) return;
  // the video is encoded under a temporary name and renamed once ffmpeg has finished it
  const auto part = out_ / "video.part.mp4";
  try {
    video_->close();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(part, ec);
    video_.reset();
    throw;
  }
  video_.reset();
  std::filesystem::rename(part, out_ / "video.mp4");
}

}  // namespace playful::sim
