#include "buffered_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace foresight::detail {

BufferedFile::~BufferedFile() { discard(); }

void BufferedFile::open(const std::string& path) {
  discard();
  path_ = path;
  errno = 0;
  stream_.open(path, std::ios::binary | std::ios::trunc);
  if (!stream_) fail("cannot open");
  buffer_.reserve(kBlockSize);
}

void BufferedFile::append(std::string_view text) {
  if (!stream_.is_open()) throw std::logic_error("run_log: append to a file that is not open");
  buffer_.append(text);
  if (buffer_.size() >= kBlockSize) write_buffer();
}

void BufferedFile::close() {
  if (!stream_.is_open()) return;
  write_buffer();
  errno = 0;
  stream_.close();
  if (!stream_) fail("cannot close");
}

void BufferedFile::discard() {
  buffer_.clear();
  if (stream_.is_open()) stream_.close();
  stream_.clear();
}

void BufferedFile::write_buffer() {
  errno = 0;
  stream_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  stream_.flush();
  buffer_.clear();
  if (!stream_) fail("cannot write");
}

void BufferedFile::fail(const std::string& what) const {
  const int error = errno;
  throw std::runtime_error("run_log: " + what + " " + path_ +
                           (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
}

}  // namespace foresight::detail
