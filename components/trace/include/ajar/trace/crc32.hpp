// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), the checksum MCAP uses for chunks, the
// data section and the summary. Incremental: crc = crc32_update(crc, data, n) starting from 0.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ajar::trace {

uint32_t crc32_update(uint32_t crc, const void* data, size_t size);
inline uint32_t crc32(const void* data, size_t size) { return crc32_update(0, data, size); }

}  // namespace ajar::trace
