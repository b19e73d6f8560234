#include "app/rerun/sinks.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <spdlog/spdlog.h>

namespace ptnav::app::rerun {

namespace {

// The file a recording is written to before the rename: "<path>.tmp", or the path itself when it
// names something that is not a regular file (/dev/null, /dev/full, a FIFO), which must be
// written, never replaced.
std::string temporary_path_for(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) return path;
  return path + ".tmp";
}

}  // namespace

FileSink::FileSink(std::string path, bool lz4_header) : path_(std::move(path)), tmp_path_(temporary_path_for(path_)) {
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw SinkError("cannot write recording '" + path_ + "': " + std::strerror(errno));
  }
  const auto header = stream_header(lz4_header);
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) failed_ = true;
  offset_ = header.size();
}

FileSink::~FileSink() {
  if (file_ != nullptr) close();
}

void FileSink::write(const EncodedMessage& m) {
  if (file_ == nullptr || failed_) return;
  if (std::fwrite(m.bytes.data(), 1, m.bytes.size(), file_) != m.bytes.size()) {
    failed_ = true;
    spdlog::error("writing recording '{}' failed: {}", tmp_path_, std::strerror(errno));
    return;
  }
  offset_ += m.bytes.size();
}

void FileSink::flush() {
  if (file_ != nullptr && !failed_) std::fflush(file_);
}

void FileSink::close() {
  if (file_ == nullptr) return;
  const auto end = encode_stream_end(offset_);
  if (!failed_ && std::fwrite(end.data(), 1, end.size(), file_) != end.size()) failed_ = true;
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  if (failed_) {
    if (tmp_path_ == path_) spdlog::error("recording '{}' is incomplete", path_);
    else spdlog::error("recording '{}' is incomplete; partial data kept in '{}'", path_, tmp_path_);
    return;
  }
  if (tmp_path_ == path_) {
    spdlog::info("recording written to {}", path_);
    return;
  }
  std::error_code ec;
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) {
    spdlog::error("cannot rename '{}' to '{}': {}", tmp_path_, path_, ec.message());
    return;
  }
  spdlog::info("recording written to {}", path_);
}

StdoutSink::StdoutSink(bool lz4_header) {
  const auto header = stream_header(lz4_header);
  if (std::fwrite(header.data(), 1, header.size(), stdout) != header.size()) failed_ = true;
}

void StdoutSink::write(const EncodedMessage& m) {
  if (failed_) return;
  if (std::fwrite(m.bytes.data(), 1, m.bytes.size(), stdout) != m.bytes.size()) {
    failed_ = true;  // e.g. the reading end of the pipe went away
    spdlog::error("writing the recording to stdout failed: {}", std::strerror(errno));
  }
}

void StdoutSink::flush() {
  if (!failed_) std::fflush(stdout);
}

void StdoutSink::close() { flush(); }

MemorySink::MemorySink(bool lz4_header) {
  const auto header = stream_header(lz4_header);
  bytes_.assign(header.begin(), header.end());
}

void MemorySink::write(const EncodedMessage& m) { bytes_.insert(bytes_.end(), m.bytes.begin(), m.bytes.end()); }

void MemorySink::close() {
  if (closed_) return;
  closed_ = true;
  const auto end = encode_stream_end(bytes_.size());
  bytes_.insert(bytes_.end(), end.begin(), end.end());
}

}  // namespace ptnav::app::rerun
