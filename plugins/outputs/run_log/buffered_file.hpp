// BufferedFile: an output file written in large blocks, whose every failure is an exception that
// names the file.
//
// The run log writes tens of thousands of rows per run; it collects them in memory and hands them
// to the stream a block at a time. A failure to open, write, flush or close is reported as
// std::runtime_error("run_log: ... <path> ..."), which the host translates at the plugin boundary.
#pragma once

#include <fstream>
#include <string>
#include <string_view>

namespace foresight::detail {

class BufferedFile {
 public:
  BufferedFile() = default;
  BufferedFile(const BufferedFile&) = delete;
  BufferedFile& operator=(const BufferedFile&) = delete;
  /// Closes without reporting errors (a destructor must not throw); call close() to know.
  ~BufferedFile();

  /// Creates or truncates `path`.
  void open(const std::string& path);
  bool is_open() const { return stream_.is_open(); }
  const std::string& path() const { return path_; }

  void append(std::string_view text);
  /// Writes what is buffered, closes the file and reports any failure.
  void close();
  /// Closes without writing what is buffered and without reporting (for abandoned runs).
  void discard();

 private:
  static constexpr std::size_t kBlockSize = 1 << 20;

  void write_buffer();
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  std::ofstream stream_;
  std::string buffer_;
};

}  // namespace foresight::detail
