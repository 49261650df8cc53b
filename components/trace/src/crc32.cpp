// CRC-32 through zlib's crc32_z (Debian's libz): its braided implementation runs 2-3 times faster
// than a slice-by-8 table, which matters because every chunk is checked on replay.
#include "ajar/trace/crc32.hpp"

#include <zlib.h>

namespace ajar::trace {

uint32_t crc32_update(uint32_t crc, const void* data, size_t size) {
  if (size == 0) return crc;
  return static_cast<uint32_t>(::crc32_z(crc, static_cast<const Bytef*>(data), size));
}

}  // namespace ajar::trace
