// Little-endian record serialisation (ByteWriter) and bounds-checked parsing (ByteCursor).
// Internal to ajar_mcap. Every read is checked against the end of its record, so a hostile length
// can only produce a TraceError naming the offset, never a read past the buffer or a huge
// allocation (strings and maps are sized by bytes actually present).
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "ajar/trace/error.hpp"

namespace ajar::trace::detail {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { raw(&v, 2); }
  void u32(uint32_t v) { raw(&v, 4); }
  void u64(uint64_t v) { raw(&v, 8); }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void raw(const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
  }
  void string_map(const std::map<std::string, std::string>& m);
  void u16_u64_map(const std::map<uint16_t, uint64_t>& m);
  // Starts a record: opcode and a length placeholder; end_record() fills the length in.
  size_t begin_record(uint8_t opcode) {
    u8(opcode);
    size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(size_t at) {
    uint64_t len = out_.size() - at - 8;
    std::memcpy(out_.data() + at, &len, 8);
  }
  size_t size() const { return out_.size(); }

 private:
  std::vector<uint8_t>& out_;
};

class ByteCursor {
 public:
  // `base` is the file offset of data[0], used in error messages; `what` names the record.
  ByteCursor(const uint8_t* data, uint64_t size, uint64_t base, const char* what)
      : data_(data), size_(size), base_(base), what_(what) {}

  uint8_t u8(const char* field) { return fixed<uint8_t>(field); }
  uint16_t u16(const char* field) { return fixed<uint16_t>(field); }
  uint32_t u32(const char* field) { return fixed<uint32_t>(field); }
  uint64_t u64(const char* field) { return fixed<uint64_t>(field); }
  std::string str(const char* field);
  // A uint32 (or uint64 when `wide`) length prefix followed by that many bytes; returns a pointer
  // into the buffer.
  const uint8_t* bytes(const char* field, uint64_t& length, bool wide);
  std::map<std::string, std::string> string_map(const char* field);
  std::map<uint16_t, uint64_t> u16_u64_map(const char* field);
  const uint8_t* take(uint64_t n, const char* field);

  uint64_t position() const { return pos_; }
  uint64_t remaining() const { return size_ - pos_; }
  uint64_t file_offset() const { return base_ + pos_; }
  [[noreturn]] void fail(const std::string& msg) const;

 private:
  template <typename T>
  T fixed(const char* field) {
    T v;
    std::memcpy(&v, take(sizeof(T), field), sizeof(T));
    return v;
  }
  const uint8_t* data_;
  uint64_t size_;
  uint64_t base_;
  uint64_t pos_ = 0;
  const char* what_;
};

}  // namespace ajar::trace::detail
