// Errors of the trace library. Every problem found in a file names the byte offset where it was
// found, so a user (or a fuzzer report) can look at exactly that place with a hex dump.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace ajar::trace {

class TraceError : public std::runtime_error {
 public:
  static constexpr uint64_t kNoOffset = ~uint64_t{0};

  // `offset` is the byte offset from the start of the file where the problem is.
  TraceError(uint64_t offset, const std::string& detail) : TraceError("", offset, detail) {}
  // An error that is not about a position in a file (e.g. it cannot be opened).
  explicit TraceError(const std::string& detail) : TraceError("", kNoOffset, detail) {}
  TraceError(const std::string& file, uint64_t offset, const std::string& detail)
      : std::runtime_error(format(file, offset, detail)), file_(file), offset_(offset), detail_(detail) {}

  uint64_t offset() const { return offset_; }
  const std::string& detail() const { return detail_; }
  const std::string& file() const { return file_; }
  // The same error, said of `file` ("trace.mcap: at byte 120: ...").
  TraceError in_file(const std::string& file) const { return TraceError(file, offset_, detail_); }

 private:
  static std::string format(const std::string& file, uint64_t offset, const std::string& detail) {
    std::string s = file.empty() ? "" : file + ": ";
    if (offset != kNoOffset) s += "at byte " + std::to_string(offset) + ": ";
    return s + detail;
  }
  std::string file_;
  uint64_t offset_;
  std::string detail_;
};

}  // namespace ajar::trace
