#pragma once
// The recording of a run and where it goes: a .rrd file (--rrd FILE), stdout (--rrd -) and/or the
// live viewer page (--serve [PORT]), with the default layout (blueprint).
#include <memory>
#include <optional>
#include <string>

#include "app/rerun/recording.hpp"

namespace ptnav::app {

inline constexpr int kDefaultViewerPort = 9090;  // --serve without a port

class ViewerSinks final {
 public:
  // `rrd`: "" none, "-" stdout, else a file. `port`: serve the live page there (0 = any free port).
  // Throws rerun::SinkError (unwritable file, port in use).
  ViewerSinks(const std::string& recording_id, const std::string& rrd, std::optional<int> port);
  ~ViewerSinks();
  ViewerSinks(const ViewerSinks&) = delete;
  ViewerSinks& operator=(const ViewerSinks&) = delete;
  rerun::RecordingStream* recording() { return rec_.get(); }
  // The page's URL ("" when not serving).
  const std::string& url() const { return url_; }
  // Flushes and closes the file/stdout sinks; the live page keeps what it has.
  void close();

 private:
  struct Impl;
  std::unique_ptr<rerun::RecordingStream> rec_;
  std::unique_ptr<Impl> impl_;
  std::string url_;
};

}  // namespace ptnav::app
