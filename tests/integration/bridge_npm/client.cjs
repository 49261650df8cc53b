// A Foxglove WebSocket client (@foxglove/ws-protocol, the protocol library Foxglove itself uses)
// against a running `ajar bridge`, decoding with @foxglove/omgidl-serialization. What a person's
// Foxglove does, checked:
//   1. serverInfo offers clientPublish with the cdr encoding;
//   2. the channels are listed, each `cdr` with an `omgidl` schema that the omgidl parser reads
//      and a MessageReader accepts; /ft/wrench and /task/event among them;
//   3. subscribed, /ft/wrench and /task/event samples arrive and decode (finite forces, a frame id;
//      an event with its kind);
//   4. bad input (malformed JSON, an unknown channel id, a short binary frame, data on a channel
//      never advertised) is answered with error status messages, and the bridge goes on;
//   5. advertising /arm/equilibrium_point is refused with a status naming it, and data sent on
//      that channel is refused too;
//   6. a task/goal is published (encoded with MessageWriter from the advertised schema) and comes
//      back on the bridge's /task/goal channel, read from DDS;
//   7. with --views: /camera/image (foxglove::RawImage), /camera/cloud (foxglove::PointCloud) and
//      /door/markers (foxglove::SceneUpdate) decode, with the shapes of the test's 64 x 48 camera
//      frame and of perception's door observation.
// With --goal-only it does 6 alone (a planner on the bus takes the goal; the test checks its status).
// Prints one line `RESULT {...}` and exits 0 when every check held, 1 (with what failed) otherwise.
//   node client.cjs ws://127.0.0.1:PORT TASK_ID [TIMEOUT_S] [--views | --goal-only]
"use strict";
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { MessageReader, MessageWriter } = require("@foxglove/omgidl-serialization");
const { parseIDL } = require("@foxglove/omgidl-parser");
const WebSocket = require("ws");

const args = process.argv.slice(2).filter((a) => !a.startsWith("--"));
const wantViews = process.argv.includes("--views");
const goalOnly = process.argv.includes("--goal-only");
const [url, taskId, timeoutArg] = args;
if (!url || !taskId) {
  console.error("usage: node client.cjs ws://HOST:PORT TASK_ID [TIMEOUT_S]");
  process.exit(2);
}
const timeoutMs = Number(timeoutArg || 60) * 1000;
const kWrenches = 50;

const result = {
  capabilities: [], channels: 0, schemas_parsed: 0, schema_failures: [], wrenches: 0, events: 0,
  event_kinds: [], statuses: [], refused_advertise: false, refused_data: false, bad_input_answers: 0,
  goal_published: false, goal_echoed: false, first_wrench: null, images: 0, clouds: 0, markers: 0,
};
const kViewTopics = ["/camera/image", "/camera/cloud", "/door/markers"];
const failures = [];

const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const channelsByTopic = new Map();
const readers = new Map();  // channel id -> MessageReader
const decodeOf = new Map(); // subscription id -> {topic, reader}
let serverInfo = null;
let subscribed = false;
let probed = false;
let published = false;
let goalChannel = null;
let epChannel = null;
let done = false;

function finish() {
  if (done) return;
  done = true;
  clearTimeout(timer);
  if (!serverInfo) failures.push("no serverInfo");
  else {
    if (!serverInfo.capabilities.includes("clientPublish")) failures.push("no clientPublish capability");
    if (!(serverInfo.supportedEncodings || []).includes("cdr")) failures.push("cdr not in supportedEncodings");
  }
  if (result.schema_failures.length) failures.push("schemas that did not parse: " + result.schema_failures.join("; "));
  if (!result.goal_echoed) failures.push("the published task/goal did not come back on /task/goal");
  if (!goalOnly) {
    if (result.wrenches < kWrenches) failures.push(`only ${result.wrenches} /ft/wrench samples decoded`);
    if (result.events < 1) failures.push("no /task/event sample decoded");
    if (!result.refused_advertise) failures.push("advertising /arm/equilibrium_point was not refused with a status");
    if (!result.refused_data) failures.push("data on the refused channel was not refused with a status");
    if (result.bad_input_answers < 4) failures.push(`only ${result.bad_input_answers} of 4 bad inputs answered with a status`);
  }
  if (wantViews && !(result.images && result.clouds && result.markers)) {
    failures.push(`views decoded: ${result.images} images, ${result.clouds} clouds, ${result.markers} marker updates`);
  }
  console.log("RESULT " + JSON.stringify(result));
  if (failures.length) console.error("FAILED: " + failures.join("\n        "));
  try { client.close(); } catch (e) { /* closing anyway */ }
  process.exit(failures.length ? 1 : 0);
}
const timer = setTimeout(() => { failures.push(`timed out after ${timeoutMs / 1000} s`); finish(); }, timeoutMs);

client.on("error", (e) => { failures.push("socket error: " + (e && e.message ? e.message : e)); finish(); });
client.on("close", () => { if (!done) { failures.push("the bridge closed the connection"); finish(); } });
client.on("serverInfo", (info) => { serverInfo = info; result.capabilities = info.capabilities; });

client.on("status", (s) => {
  result.statuses.push(s.message);
  const m = s.message;
  if (s.level === 2 && m.includes("/arm/equilibrium_point") && m.includes("refused")) result.refused_advertise = true;
  if (s.level === 2 && epChannel !== null && m.includes(`on channel ${epChannel},`) && m.includes("has not advertised")) {
    result.refused_data = true;
  }
  if (s.level === 2 && (m.startsWith("malformed JSON") || m.includes("no channel 987654") ||
                        m.includes("shorter than its") || m.includes("channel 4242"))) {
    result.bad_input_answers += 1;
  }
  step();
});

client.on("advertise", (channels) => {
  for (const c of channels) {
    channelsByTopic.set(c.topic, c);
    result.channels = channelsByTopic.size;
    if (c.encoding !== "cdr" || c.schemaEncoding !== "omgidl") {
      result.schema_failures.push(`${c.topic}: encoding ${c.encoding}, schemaEncoding ${c.schemaEncoding}`);
      continue;
    }
    try {
      readers.set(c.id, new MessageReader(c.schemaName, parseIDL(c.schema)));
      result.schemas_parsed += 1;
    } catch (e) {
      result.schema_failures.push(`${c.topic} (${c.schemaName}): ${e.message}`);
    }
  }
  step();
});

client.on("message", ({ subscriptionId, data }) => {
  const d = decodeOf.get(subscriptionId);
  if (!d) return;
  let m;
  try {
    m = d.reader.readMessage(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
  } catch (e) {
    failures.push(`${d.topic}: a sample did not decode: ${e.message}`);
    finish();
    return;
  }
  if (d.topic === "/ft/wrench") {
    // WrenchStamped's member is the escaped IDL identifier `_wrench` (idl/msg/geometry_msgs/
    // WrenchStamped.idl, as fastddsgen needs it); the omgidl parser keeps the underscore, in
    // Foxglove as here, live and in traces alike.
    if (!m || !m._wrench || !m._wrench.force || !m.header) {
      failures.push("/ft/wrench sample decoded without wrench.force or header: " + JSON.stringify(m, (k, v) => (typeof v === "bigint" ? v.toString() : v)));
      finish();
      return;
    }
    const f = m._wrench.force;
    if (![f.x, f.y, f.z].every(Number.isFinite) || typeof m.header.frame_id !== "string" || !m.header.frame_id) {
      failures.push("/ft/wrench sample without finite forces or frame id: " + JSON.stringify(m));
      finish();
      return;
    }
    if (!result.first_wrench) result.first_wrench = { frame_id: m.header.frame_id, force: f };
    result.wrenches += 1;
  } else if (d.topic === "/task/event") {
    result.events += 1;
    if (result.event_kinds.length < 8) result.event_kinds.push(m.kind !== undefined ? m.kind : Object.keys(m).join(","));
  } else if (d.topic === "/task/goal") {
    if (m.task_id === taskId) result.goal_echoed = true;
  } else if (d.topic === "/camera/image") {
    if (m.width !== 64 || m.height !== 48 || m.encoding !== "rgb8" || m.step !== 192 || m.data.length !== 64 * 48 * 3 ||
        m.frame_id !== "camera") {
      return fail("/camera/image not the test's 64 x 48 rgb8 frame: " + JSON.stringify({ ...m, data: m.data.length }));
    }
    result.images += 1;
  } else if (d.topic === "/camera/cloud") {
    const names = m.fields.map((f) => f.name).join(",");
    // Every 4th pixel of every 4th row of a 64 x 48 frame at 1.5 m: 16 x 12 points of 16 bytes.
    if (m.point_stride !== 16 || names !== "x,y,z,red,green,blue,alpha" || m.data.length !== 16 * 12 * 16 ||
        m.frame_id !== "world" || Math.abs(m.pose.position.z - 1.2) > 1e-9) {
      return fail("/camera/cloud not the test frame's points: " + JSON.stringify({ ...m, data: m.data.length }));
    }
    const z = new DataView(m.data.buffer, m.data.byteOffset, m.data.byteLength).getFloat32(8, true);
    if (Math.abs(z - 1.5) > 1e-6) return fail(`/camera/cloud: first point at z = ${z}, not 1.5 m`);
    result.clouds += 1;
  } else if (d.topic === "/door/markers") {
    const e = m.entities[0];
    const drawn = e && e.id === "door" && e.frame_id === "world" && e.cubes.length === 2 && e.spheres.length === 1 &&
                  e.arrows.length === 1 && e.texts.length === 1;
    const cleared = m.entities.length === 0 && m.deletions.length === 1;
    if (!drawn && !cleared) return fail("/door/markers neither a door drawing nor a deletion: " + JSON.stringify(m));
    if (drawn) result.markers += 1;  // the replayed observations are FOUND: a drawing must come
  }
  step();
});

function fail(why) {
  failures.push(why);
  finish();
}

function subscribeTo(topic) {
  const c = channelsByTopic.get(topic);
  const id = client.subscribe(c.id);
  decodeOf.set(id, { topic, reader: readers.get(c.id) });
}

// Advances the checks as their conditions are met (events, never timers).
function step() {
  if (done) return;
  const watched = goalOnly ? ["/task/goal"] : ["/ft/wrench", "/task/event", "/task/goal"];
  if (!subscribed && watched.every((t) => channelsByTopic.has(t) && readers.has(channelsByTopic.get(t).id))) {
    subscribed = true;
    for (const t of watched) subscribeTo(t);
  }
  if (wantViews) {
    for (const t of kViewTopics) {
      const c = channelsByTopic.get(t);
      if (c && readers.has(c.id) && ![...decodeOf.values()].some((d) => d.topic === t)) subscribeTo(t);
    }
  }
  if (!goalOnly && subscribed && !probed && result.wrenches >= 1) {
    probed = true;
    ws.send("{ this is not JSON");
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 77, channelId: 987654 }] }));
    ws.send(new Uint8Array([0x01, 0x02]));                              // shorter than opcode + channel id
    ws.send(new Uint8Array([0x01, 0x92, 0x10, 0x00, 0x00, 0, 1, 0, 0])); // channel 4242, never advertised
    epChannel = client.advertise({ topic: "/arm/equilibrium_point", encoding: "cdr", schemaName: "ajar::msg::EquilibriumPoint" });
    const bytes = new Uint8Array(64);
    bytes.set([0x00, 0x01, 0x00, 0x00]);
    client.sendMessage(epChannel, bytes);
  }
  const probesAnswered = probed && result.refused_advertise && result.refused_data && result.bad_input_answers >= 4;
  if (!published && ((goalOnly && subscribed) || probesAnswered)) {
    published = true;
    const gc = channelsByTopic.get("/task/goal");
    const writer = new MessageWriter(gc.schemaName, parseIDL(gc.schema));
    goalChannel = client.advertise({ topic: "/task/goal", encoding: "cdr", schemaName: gc.schemaName,
                                     schemaEncoding: "omgidl", schema: gc.schema });
    const goal = {
      header: { stamp: { sec: 0, nanosec: 0 }, frame_id: "world" },
      task_id: taskId,
      designated_point_W: { x: 1.25, y: -0.5, z: 0.95 },
      strategy: "fused",
      direction: "auto",
      max_attempts: 2,
    };
    client.sendMessage(goalChannel, writer.writeMessage(goal));
    result.goal_published = true;
  }
  const viewsSeen = !wantViews || (result.images && result.clouds && result.markers);
  if (goalOnly && published && result.goal_echoed) finish();
  if (published && result.goal_echoed && result.wrenches >= kWrenches && result.events >= 1 && viewsSeen) finish();
}
