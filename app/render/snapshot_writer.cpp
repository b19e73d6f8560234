#include "app/render/snapshot_writer.hpp"

#include <filesystem>
#include <memory>

#include <fmt/format.h>

namespace ptnav::app::render {

SnapshotWriter::SnapshotWriter(const Scenario& scenario, const std::vector<TriangleMesh>& meshes,
                               const physics::RobotModel* robot, SnapshotOptions options)
    : scenario_(scenario), meshes_(meshes), robot_(robot), options_(std::move(options)) {
  std::filesystem::create_directories(options_.dir);
  worker_ = std::thread([this] { work(); });
}

SnapshotWriter::~SnapshotWriter() { finish(); }

void SnapshotWriter::push(double t, RunOverlay overlay) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.emplace_back(t, std::move(overlay));
  }
  cv_.notify_one();
}

void SnapshotWriter::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_one();
  if (worker_.joinable()) worker_.join();
}

int SnapshotWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

std::string SnapshotWriter::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void SnapshotWriter::work() {
  // the renderer lives on this thread (its context is current here)
  std::unique_ptr<OffscreenRenderer> renderer;
  try {
    renderer = std::make_unique<OffscreenRenderer>();
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = e.what();
  }
  for (;;) {
    std::pair<double, RunOverlay> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopped and drained
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    if (!renderer) continue;  // no context: drop (error_ says why)
    try {
      const Scene scene = build_scene(scenario_, meshes_, robot_, {}, &job.second);
      const Image img = renderer->render(
          scene, view_projection(options_.camera, scene, options_.target.width, options_.target.height), options_.target);
      write_png(img, (std::filesystem::path(options_.dir) / fmt::format("t{:08.2f}.png", job.first)).string());
      std::lock_guard<std::mutex> lock(mutex_);
      ++written_;
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (error_.empty()) error_ = e.what();
    }
  }
}

}  // namespace ptnav::app::render
