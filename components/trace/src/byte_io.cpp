#include "byte_io.hpp"

namespace ajar::trace::detail {

void ByteWriter::string_map(const std::map<std::string, std::string>& m) {
  uint64_t n = 0;
  for (const auto& [k, v] : m) n += 8 + k.size() + v.size();
  u32(static_cast<uint32_t>(n));
  for (const auto& [k, v] : m) {
    str(k);
    str(v);
  }
}

void ByteWriter::u16_u64_map(const std::map<uint16_t, uint64_t>& m) {
  u32(static_cast<uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    u16(k);
    u64(v);
  }
}

void ByteCursor::fail(const std::string& msg) const {
  throw TraceError(base_ + pos_, std::string(what_) + ": " + msg);
}

const uint8_t* ByteCursor::take(uint64_t n, const char* field) {
  if (n > size_ - pos_) {
    fail(std::string("field '") + field + "' needs " + std::to_string(n) + " bytes but only " +
         std::to_string(size_ - pos_) + " remain in the record (truncated or corrupt length)");
  }
  const uint8_t* p = data_ + pos_;
  pos_ += n;
  return p;
}

std::string ByteCursor::str(const char* field) {
  uint64_t n = 0;
  const uint8_t* p = bytes(field, n, false);
  return std::string(reinterpret_cast<const char*>(p), n);
}

const uint8_t* ByteCursor::bytes(const char* field, uint64_t& length, bool wide) {
  length = wide ? u64(field) : u32(field);
  return take(length, field);
}

std::map<std::string, std::string> ByteCursor::string_map(const char* field) {
  uint64_t n = 0;
  uint64_t start = file_offset();
  const uint8_t* p = bytes(field, n, false);
  ByteCursor inner(p, n, start + 4, what_);
  std::map<std::string, std::string> m;
  while (inner.remaining() > 0) {
    std::string k = inner.str(field);
    std::string v = inner.str(field);
    m[std::move(k)] = std::move(v);
  }
  return m;
}

std::map<uint16_t, uint64_t> ByteCursor::u16_u64_map(const char* field) {
  uint64_t n = 0;
  uint64_t start = file_offset();
  const uint8_t* p = bytes(field, n, false);
  if (n % 10 != 0) {
    throw TraceError(start, std::string(what_) + ": map '" + field + "' of " + std::to_string(n) +
                                " bytes is not a whole number of uint16/uint64 entries");
  }
  ByteCursor inner(p, n, start + 4, what_);
  std::map<uint16_t, uint64_t> m;
  while (inner.remaining() > 0) {
    uint16_t k = inner.u16(field);
    m[k] = inner.u64(field);
  }
  return m;
}

}  // namespace ajar::trace::detail
