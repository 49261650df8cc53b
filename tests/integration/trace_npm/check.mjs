// Reads MCAP traces written by ajar with an independent reader, npm's @mcap/core, both through
// the summary and indexes (McapIndexedReader) and linearly with CRC checks (McapStreamReader),
// and compares what it finds with what ajar says it wrote.
//   node check.mjs EXPECTED.json TRACE.mcap...
// EXPECTED.json: {"channels": {"/hw/ft/raw": {"messages": 3000, "schema": "device::msg::RawWrench"}, ...}}
import { readFileSync } from "node:fs";
import { open } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";

const [expectedPath, ...traces] = process.argv.slice(2);
const expected = JSON.parse(readFileSync(expectedPath, "utf8"));
const decompressHandlers = await loadDecompressHandlers();
let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) {
    passed++;
  } else {
    failed++;
    console.log(`FAIL: ${what}`);
  }
}

for (const path of traces) {
  const handle = await open(path, "r");
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, size) => {
      const buf = new Uint8Array(Number(size));
      await handle.read(buf, 0, Number(size), Number(offset));
      return buf;
    },
  };
  // 1. Indexed: summary, chunk indexes, message indexes.
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  check(reader.header.profile === "ros2", `${path}: header profile '${reader.header.profile}'`);
  const byTopic = new Map();
  for (const ch of reader.channelsById.values()) byTopic.set(ch.topic, ch);
  for (const [topic, exp] of Object.entries(expected.channels)) {
    const ch = byTopic.get(topic);
    check(ch !== undefined, `${path}: channel ${topic} found`);
    if (!ch) continue;
    check(ch.messageEncoding === "cdr", `${path}: ${topic} message encoding ${ch.messageEncoding}`);
    check(ch.metadata.has("offered_qos_profiles"), `${path}: ${topic} has offered_qos_profiles`);
    const schema = reader.schemasById.get(ch.schemaId);
    check(schema !== undefined, `${path}: ${topic} schema ${ch.schemaId} found`);
    if (schema) {
      check(schema.encoding === "omgidl", `${path}: ${topic} schema encoding ${schema.encoding}`);
      check(schema.name === exp.schema, `${path}: ${topic} schema name ${schema.name} (expected ${exp.schema})`);
      const text = new TextDecoder().decode(schema.data);
      const short = exp.schema.split("::").pop();
      check(text.includes(`struct ${short}`) && !text.includes("#include"), `${path}: ${topic} schema is a self-contained IDL`);
    }
    const stat = reader.statistics?.channelMessageCounts.get(ch.id);
    check(stat === BigInt(exp.messages), `${path}: ${topic} statistics count ${stat} (expected ${exp.messages})`);
  }
  check(byTopic.size === Object.keys(expected.channels).length, `${path}: ${byTopic.size} channels`);
  const counts = new Map();
  let last = -1n;
  let ordered = true;
  for await (const m of reader.readMessages()) {
    counts.set(m.channelId, (counts.get(m.channelId) ?? 0) + 1);
    if (m.logTime < last) ordered = false;
    last = m.logTime;
  }
  check(ordered, `${path}: indexed messages in log time order`);
  for (const [topic, exp] of Object.entries(expected.channels)) {
    const ch = byTopic.get(topic);
    if (ch) check(counts.get(ch.id) === exp.messages, `${path}: ${topic} indexed read ${counts.get(ch.id)} messages (expected ${exp.messages})`);
  }
  // A seek: messages from the middle on, through the chunk indexes.
  const start = reader.statistics.messageStartTime;
  const mid = start + (reader.statistics.messageEndTime - start) / 2n;
  let seeked = 0;
  let early = 0;
  for await (const m of reader.readMessages({ startTime: mid })) {
    seeked++;
    if (m.logTime < mid) early++;
  }
  check(seeked > 0 && early === 0, `${path}: seek to the middle gave ${seeked} messages, ${early} before it`);

  // 2. Linear, every record, CRCs validated.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(readFileSync(path));
  const linear = new Map();
  let records = 0;
  let dataEnd = false;
  let footer = false;
  for (let r; (r = stream.nextRecord()); ) {
    records++;
    if (r.type === "Message") linear.set(r.channelId, (linear.get(r.channelId) ?? 0) + 1);
    if (r.type === "DataEnd") dataEnd = true;
    if (r.type === "Footer") footer = true;
  }
  check(stream.done(), `${path}: stream reader reached the end`);
  check(dataEnd && footer, `${path}: DataEnd and Footer found`);
  for (const [topic, exp] of Object.entries(expected.channels)) {
    const ch = byTopic.get(topic);
    if (ch) check(linear.get(ch.id) === exp.messages, `${path}: ${topic} linear read ${linear.get(ch.id)} messages`);
  }
  console.log(`${path}: ${records} records, ${[...counts.values()].reduce((a, b) => a + b, 0)} messages read by @mcap/core`);
  await handle.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
