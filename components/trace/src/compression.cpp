#include "compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <cstring>

#include "ajar/trace/error.hpp"

namespace ajar::trace::detail {

Compressor::Compressor(Compression c, int level) : kind_(c), level_(level) {
  if (kind_ == Compression::kZstd) zstd_ = ZSTD_createCCtx();
}

Compressor::~Compressor() {
  if (zstd_) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_));
}

void Compressor::compress(const uint8_t* src, size_t n, std::vector<uint8_t>& out) {
  switch (kind_) {
    case Compression::kNone:
      out.assign(src, src + n);
      return;
    case Compression::kZstd: {
      out.resize(ZSTD_compressBound(n));
      size_t r = ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_), out.data(), out.size(), src, n,
                                   level_ == 0 ? ZSTD_CLEVEL_DEFAULT : level_);
      if (ZSTD_isError(r)) throw TraceError(std::string("zstd compression failed: ") + ZSTD_getErrorName(r));
      out.resize(r);
      return;
    }
    case Compression::kLz4: {
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = n;  // lets readers check the size before decoding
      prefs.compressionLevel = 0;       // fast mode
      out.resize(LZ4F_compressFrameBound(n, &prefs));
      size_t r = LZ4F_compressFrame(out.data(), out.size(), src, n, &prefs);
      if (LZ4F_isError(r)) throw TraceError(std::string("lz4 compression failed: ") + LZ4F_getErrorName(r));
      out.resize(r);
      return;
    }
  }
}

Decompressor::Decompressor() = default;

Decompressor::~Decompressor() {
  if (zstd_) ZSTD_freeDCtx(static_cast<ZSTD_DCtx*>(zstd_));
  if (lz4_) LZ4F_freeDecompressionContext(static_cast<LZ4F_dctx*>(lz4_));
}

void Decompressor::decompress(const std::string& compression, const uint8_t* src, size_t n,
                              uint8_t* dst, size_t dst_size, uint64_t offset) {
  if (compression.empty()) {
    if (n != dst_size) {
      throw TraceError(offset, "uncompressed chunk holds " + std::to_string(n) +
                                   " bytes but declares uncompressed_size " + std::to_string(dst_size));
    }
    std::memcpy(dst, src, n);
    return;
  }
  if (compression == "zstd") {
    if (!zstd_) zstd_ = ZSTD_createDCtx();
    // Refuse before decoding if the frame says it is larger than declared (no work for a bomb).
    unsigned long long content = ZSTD_getFrameContentSize(src, n);
    if (content == ZSTD_CONTENTSIZE_ERROR) throw TraceError(offset, "zstd chunk data is not a zstd frame");
    if (content != ZSTD_CONTENTSIZE_UNKNOWN && content != dst_size) {
      throw TraceError(offset, "zstd frame holds " + std::to_string(content) +
                                   " bytes but the chunk declares " + std::to_string(dst_size));
    }
    size_t r = ZSTD_decompressDCtx(static_cast<ZSTD_DCtx*>(zstd_), dst, dst_size, src, n);
    if (ZSTD_isError(r)) throw TraceError(offset, std::string("zstd chunk data is corrupt: ") + ZSTD_getErrorName(r));
    if (r != dst_size) {
      throw TraceError(offset, "zstd chunk decompressed to " + std::to_string(r) +
                                   " bytes but declares " + std::to_string(dst_size));
    }
    return;
  }
  if (compression == "lz4") {
    if (!lz4_) {
      LZ4F_dctx* ctx = nullptr;
      if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
        throw TraceError("cannot create an lz4 decompression context");
      }
      lz4_ = ctx;
    }
    auto* ctx = static_cast<LZ4F_dctx*>(lz4_);
    LZ4F_resetDecompressionContext(ctx);
    size_t in_pos = 0;
    size_t out_pos = 0;
    size_t hint = 1;
    while (hint != 0) {
      size_t in_len = n - in_pos;
      size_t out_len = dst_size - out_pos;
      if (in_len == 0) throw TraceError(offset, "lz4 chunk data ends before its frame does (truncated)");
      hint = LZ4F_decompress(ctx, dst + out_pos, &out_len, src + in_pos, &in_len, nullptr);
      if (LZ4F_isError(hint)) throw TraceError(offset, std::string("lz4 chunk data is corrupt: ") + LZ4F_getErrorName(hint));
      in_pos += in_len;
      out_pos += out_len;
      if (hint != 0 && in_len == 0 && out_len == 0) {
        throw TraceError(offset, "lz4 chunk decompresses to more than the declared " +
                                     std::to_string(dst_size) + " bytes");
      }
    }
    if (out_pos != dst_size) {
      throw TraceError(offset, "lz4 chunk decompressed to " + std::to_string(out_pos) +
                                   " bytes but declares " + std::to_string(dst_size));
    }
    return;
  }
  throw TraceError(offset, "chunk compression '" + compression.substr(0, 32) +
                               "' is not supported (ajar reads none, zstd and lz4)");
}

}  // namespace ajar::trace::detail
