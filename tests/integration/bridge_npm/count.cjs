// Subscribes to one channel of a running `ajar bridge` for a while and prints how many samples
// arrived (the load side of tests/bench/bridge_forwarding.sh).
//   node count.cjs ws://127.0.0.1:PORT TOPIC SECONDS
"use strict";
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const WebSocket = require("ws");

const [url, topic, secondsArg] = process.argv.slice(2);
const seconds = Number(secondsArg || 10);
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
let count = 0;
let bytes = 0;
let started = false;
client.on("error", (e) => { console.error("socket error: " + (e && e.message)); process.exit(1); });
client.on("advertise", (channels) => {
  const c = channels.find((ch) => ch.topic === topic);
  if (!c || started) return;
  started = true;
  client.subscribe(c.id);
  console.error(`subscribed ${topic}`);
  setTimeout(() => {
    console.log(JSON.stringify({ topic, seconds, messages: count, rate_hz: count / seconds, bytes }));
    client.close();
    process.exit(count > 0 ? 0 : 1);
  }, seconds * 1000);
});
client.on("message", ({ data }) => { count += 1; bytes += data.byteLength; });
