// libFuzzer target for the MCAP reader (components/trace): any byte string must give either a
// readable trace or a TraceError, never a crash, a hang or an unbounded allocation. Exercises the
// indexed open, the recovery scan, the message cursor (decompression, CRC, indexes) and check().
// Seeds: small traces of each compression, closed and as a killed recorder leaves them.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/mcap_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ajar::trace;
  ReaderOptions options;
  options.max_chunk_bytes = 16u << 20;  // keeps each input's memory small (real traces use 1 GiB)
  try {
    McapReader reader(data, size, "fuzz-input", options);
    MessageCursor cursor = reader.messages();
    MessageView v;
    uint64_t sum = 0;
    while (cursor.next(v)) {
      if (v.size > 0) sum += v.data[0] + v.data[v.size - 1];  // touch the payload's ends
    }
    (void)sum;
    (void)reader.check();
  } catch (const TraceError&) {
  }
  return 0;
}

namespace {

std::vector<uint8_t> seed_trace(const std::string& path, ajar::trace::Compression c, bool close) {
  ajar::trace::WriterOptions opts;
  opts.compression = c;
  opts.chunk_size = 1024;
  ajar::trace::McapWriter w(path, opts);
  uint16_t s = w.add_schema("t::msg::X", "omgidl", "module t { module msg { struct X { uint8 a[24]; }; }; };");
  w.add_channel("a", "cdr", s, {{"offered_qos_profiles", "- history: 1"}});
  w.add_channel("b", "cdr", 0, {});
  std::vector<uint8_t> p(24);
  for (uint32_t i = 0; i < 120; ++i) {
    for (size_t k = 0; k < p.size(); ++k) p[k] = static_cast<uint8_t>(i * 3 + k);
    w.write(i % 2, i, 5000 + i * 7 - (i % 3), 5000 + i * 7, p.data(), p.size());
  }
  if (close) w.close();  // else as a killed recorder leaves it (no summary, no footer)
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

std::vector<std::vector<uint8_t>> ajar_fuzz_seeds() {
  using ajar::trace::Compression;
  char dir_template[] = "/tmp/ajar_fuzz_trace_XXXXXX";
  const char* dir = ::mkdtemp(dir_template);
  if (!dir) return {};
  std::vector<std::vector<uint8_t>> out;
  int i = 0;
  for (Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    for (bool close : {true, false}) {
      const std::string path = std::string(dir) + "/seed_" + std::to_string(i++) + ".mcap";
      out.push_back(seed_trace(path, c, close));
      std::remove(path.c_str());
    }
  }
  ::rmdir(dir);
  return out;
}
