// Chunk compression through Debian's libzstd and liblz4 (LZ4 frame format, as MCAP requires).
// Internal to ajar_mcap. Contexts are kept between chunks: creating a zstd context costs more
// than compressing a small chunk.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ajar/trace/mcap_records.hpp"

namespace ajar::trace::detail {

class Compressor {
 public:
  // `level`: zstd level (1 fast .. 19 small; 0 = library default); ignored for lz4.
  Compressor(Compression c, int level);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;
  // Replaces `out` with the compressed bytes of [src, src + n).
  void compress(const uint8_t* src, size_t n, std::vector<uint8_t>& out);
  Compression kind() const { return kind_; }

 private:
  Compression kind_;
  int level_;
  void* zstd_ = nullptr;
};

class Decompressor {
 public:
  Decompressor();
  ~Decompressor();
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;
  // Decompresses into exactly `dst_size` bytes. Throws TraceError at `offset` (the file offset of
  // the compressed data) for an unknown algorithm, corrupt data or a size other than declared.
  void decompress(const std::string& compression, const uint8_t* src, size_t n, uint8_t* dst,
                  size_t dst_size, uint64_t offset);

 private:
  void* zstd_ = nullptr;
  void* lz4_ = nullptr;
};

}  // namespace ajar::trace::detail
