// libFuzzer target for the MCAP reader (hw_emulators/trace): any byte string must give either a
// readable trace or a TraceError, never a crash, a hang or an unbounded allocation. Exercises the
// indexed open, the recovery scan, the message cursor (decompression, CRC, indexes) and check().
#include <cstddef>
#include <cstdint>

#include "ajar/trace/mcap_reader.hpp"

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
