// Runs the fuzz entry point without libFuzzer, with the normal compiler, as a CTest:
//   fuzz_trace_reader_corpus [FILE...]    each FILE (e.g. a libFuzzer crash) through the entry point
//   fuzz_trace_reader_corpus --generated N  N deterministic corruptions of freshly written traces
//   fuzz_trace_reader_corpus --write-seeds DIR  writes the valid seed traces for libFuzzer
// Corruptions: bit flips, byte runs set to 0x00/0xFF, length fields made huge, truncations,
// spliced records, each at offsets spread over the file (headers, chunks, indexes, summary).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "ajar/trace/mcap_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

std::vector<uint8_t> seed_trace(const std::string& path, ajar::trace::Compression c, bool close) {
  ajar::trace::WriterOptions opts;
  opts.compression = c;
  opts.chunk_size = 1024;
  {
    ajar::trace::McapWriter w(path, opts);
    uint16_t s = w.add_schema("t::msg::X", "omgidl", "module t { module msg { struct X { uint8 a[24]; }; }; };");
    w.add_channel("a", "cdr", s, {{"offered_qos_profiles", "- history: 1"}});
    w.add_channel("b", "cdr", 0, {});
    std::vector<uint8_t> p(24);
    for (uint32_t i = 0; i < 120; ++i) {
      for (size_t k = 0; k < p.size(); ++k) p[k] = static_cast<uint8_t>(i * 3 + k);
      w.write(i % 2, i, 5000 + i * 7 - (i % 3), 5000 + i * 7, p.data(), p.size());
    }
    if (close) w.close();
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!close) return b;  // as a killed recorder leaves it
    return b;
  }
}

std::vector<std::vector<uint8_t>> seeds(const std::string& dir) {
  using ajar::trace::Compression;
  std::vector<std::vector<uint8_t>> out;
  int i = 0;
  for (Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    for (bool close : {true, false}) {
      std::string path = dir + "/seed_" + std::to_string(i++) + ".mcap";
      out.push_back(seed_trace(path, c, close));
    }
  }
  return out;
}

std::vector<uint8_t> mutate(const std::vector<uint8_t>& base, std::mt19937_64& rng) {
  std::vector<uint8_t> b = base;
  if (b.empty()) return b;
  const int kind = static_cast<int>(rng() % 6);
  const size_t at = rng() % b.size();
  switch (kind) {
    case 0: b[at] ^= static_cast<uint8_t>(1u << (rng() % 8)); break;
    case 1: for (size_t k = at; k < std::min(b.size(), at + 1 + rng() % 16); ++k) b[k] = (rng() & 1) ? 0xFF : 0x00; break;
    case 2: {  // a plausible uint64 length field made huge
      uint64_t huge = (rng() & 1) ? ~uint64_t{0} - (rng() % 64) : (uint64_t{1} << (30 + rng() % 33));
      if (at + 8 <= b.size()) std::memcpy(b.data() + at, &huge, 8);
      break;
    }
    case 3: b.resize(at); break;
    case 4: {  // splice: copy a slice of the file over another place
      size_t from = rng() % b.size();
      size_t n = std::min<size_t>({b.size() - from, b.size() - at, static_cast<size_t>(1 + rng() % 64)});
      std::memmove(b.data() + at, b.data() + from, n);
      break;
    }
    default: b[at] = static_cast<uint8_t>(rng() % 256); break;  // e.g. an unknown opcode
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[1]) == "--write-seeds") {
    seeds(argv[2]);
    std::printf("seeds written to %s\n", argv[2]);
    return 0;
  }
  if (argc >= 3 && std::string(argv[1]) == "--generated") {
    const long n = std::stol(argv[2]);
    char dir_template[] = "/tmp/ajar_fuzz_corpus_XXXXXX";
    const char* dir = ::mkdtemp(dir_template);
    if (!dir) return 2;
    auto bases = seeds(dir);
    std::mt19937_64 rng(20240601);
    for (long i = 0; i < n; ++i) {
      const auto& base = bases[static_cast<size_t>(i) % bases.size()];
      std::vector<uint8_t> input = mutate(base, rng);
      if (i % 3 == 0) input = mutate(input, rng);  // some inputs carry two corruptions
      LLVMFuzzerTestOneInput(input.data(), input.size());
    }
    for (auto& b : bases) LLVMFuzzerTestOneInput(b.data(), b.size());
    for (int i = 0; i < 6; ++i) std::remove((std::string(dir) + "/seed_" + std::to_string(i) + ".mcap").c_str());
    ::rmdir(dir);
    std::printf("%ld corrupted traces read without a crash\n", n);
    return 0;
  }
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(b.data(), b.size());
  }
  std::printf("%d files read without a crash\n", argc - 1);
  return 0;
}
