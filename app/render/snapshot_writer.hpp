#pragma once
// Writes PNG snapshots of a running navigation off the control thread (`ptnav run
// --snapshot-every S --snapshot-dir DIR`): the control thread only copies the moment (a
// RunOverlay) into a queue; a worker thread with its own renderer (its own EGL context) builds the
// scene, draws it and writes DIR/tSSSSS.SS.png. Every queued moment is written (none is dropped);
// finish() waits for the queue to drain.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/render/camera.hpp"
#include "app/render/offscreen_renderer.hpp"
#include "app/render/scene.hpp"

namespace ptnav::app::render {

// How the snapshots look.
struct SnapshotOptions {
  std::string dir;                // output folder (created)
  CameraSpec camera;              // default iso
  RenderTarget target{640, 480, 0};
};

class SnapshotWriter final {
 public:
  // `scenario`, `meshes` and `robot` (may be null) must outlive the writer.
  SnapshotWriter(const Scenario& scenario, const std::vector<TriangleMesh>& meshes, const physics::RobotModel* robot,
                 SnapshotOptions options);
  ~SnapshotWriter();  // finish()
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  // Queues the moment at sim time t [s]. Thread-safe; cheap (a copy and a notify).
  void push(double t, RunOverlay overlay);
  // Waits until every queued moment is written, then stops the worker. Idempotent.
  void finish();

  int written() const;                 // snapshots written so far
  std::string error() const;           // the first failure ("" = none): no context, unwritable dir …

 private:
  void work();
  const Scenario& scenario_;
  const std::vector<TriangleMesh>& meshes_;
  const physics::RobotModel* robot_;
  SnapshotOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<double, RunOverlay>> queue_;
  bool stop_{false};
  int written_{0};
  std::string error_;
  std::thread worker_;
};

}  // namespace ptnav::app::render
