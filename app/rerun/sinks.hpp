#pragma once
// Where a recording's messages go: a file, stdout, or (live_server.hpp) connected viewer pages.
// A sink receives whole framed messages and writes its own stream header.
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "app/rerun/rrd_encoder.hpp"

namespace ptnav::app::rerun {

// A failure to open or write an output (unwritable path, disk full, port in use).
class SinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Receives the framed messages of one recording, in order. write() is called from the
// recording's thread only; implementations that serve other threads synchronise internally.
class RrdSink {
 public:
  virtual ~RrdSink() = default;
  // One whole message (16-byte header + payload).
  virtual void write(const EncodedMessage& message) = 0;
  // Pushes buffered bytes out (end of a flush).
  virtual void flush() {}
  // Ends the stream (files: End + StreamFooter, then the file appears under its final name).
  virtual void close() {}
};

// Writes FILE via FILE.tmp, renamed to FILE by close(): an existing FILE survives a failed run.
// Throws SinkError naming the path if it cannot be created.
class FileSink final : public RrdSink {
 public:
  FileSink(std::string path, bool lz4_header);
  ~FileSink() override;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;
  void write(const EncodedMessage& message) override;
  void flush() override;
  void close() override;
  const std::string& path() const { return path_; }
 private:
  std::string path_;
  std::string tmp_path_;
  std::FILE* file_{nullptr};
  std::uint64_t offset_{0};  // bytes written since the stream header
  bool failed_{false};
};

// Writes the stream to stdout (for `ptnav … --rrd - | rerun -`). Nothing else may write to stdout.
class StdoutSink final : public RrdSink {
 public:
  explicit StdoutSink(bool lz4_header);
  void write(const EncodedMessage& message) override;
  void flush() override;
  void close() override;
 private:
  bool failed_{false};
};

// Collects the stream in memory (tests, benchmarks).
class MemorySink final : public RrdSink {
 public:
  explicit MemorySink(bool lz4_header = false);
  void write(const EncodedMessage& message) override;
  void close() override;
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
 private:
  std::vector<std::uint8_t> bytes_;
  bool closed_{false};
};

}  // namespace ptnav::app::rerun
