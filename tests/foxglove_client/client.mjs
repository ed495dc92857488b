// A Foxglove client that is not granchain's: Foxglove's own ws-protocol client over the `ws` package.
//
// node client.mjs URL TOPIC OUT MODE
//   URL    ws://127.0.0.1:PORT of a running `granchain run|replay --foxglove`
//   TOPIC  the WaveformBlock channel to subscribe to (e.g. /vibrometer/output/velocity)
//   OUT    prefix of what it writes: OUT.json (what it saw) and OUT.f64 (the samples, float64 little endian)
//   MODE   read (take everything), slow (subscribe to the channel and its trace, then stop reading the
//          socket until SIGUSR2), disconnect (close after the first block)
// The schema the server advertises is parsed with @foxglove/rosmsg and every message decoded with
// @foxglove/rosmsg2-serialization; sequence numbers must be contiguous from the first block (0).
import { writeFileSync } from "node:fs";
import wsProtocol from "@foxglove/ws-protocol";
import rosmsg from "@foxglove/rosmsg";
import serialization from "@foxglove/rosmsg2-serialization";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
const { parse } = rosmsg;
const { MessageReader } = serialization;
const [url, topic, out, mode = "read"] = process.argv.slice(2);
// foxglove-sdk 0.30 answers the client's default subprotocol (foxglove.websocket.v1) with HTTP 400.
const SUBPROTOCOL = "foxglove.sdk.v1";

const seen = {
  topic, mode, channels: [], schemaName: null, encoding: null, schemaEncoding: null, sequences: [],
  contiguous: true, missed: 0, blocks: 0, samples: 0, sampleRate: null, unit: null, source: null, firstStampNs: null,
  firstLogTimeNs: null, times: 0, lastTimeNs: null, traceMessages: 0, errors: [],
};
const chunks = [];
let finished = false;

function finish(code) {
  if (finished) return;
  finished = true;
  const total = chunks.reduce((n, c) => n + c.length, 0);
  const all = new Float64Array(total);
  let k = 0;
  for (const c of chunks) { all.set(c, k); k += c.length; }
  writeFileSync(`${out}.f64`, Buffer.from(all.buffer));
  writeFileSync(`${out}.json`, JSON.stringify(seen));
  process.exit(code);
}

const ws = new WebSocket(url, [SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
let reader = null;
let subscription = null;
let traceSubscription = null;

client.on("error", (e) => { seen.errors.push(String(e?.message ?? e)); });
client.on("close", () => finish(0));
client.on("advertise", (channels) => {
  for (const ch of channels) {
    seen.channels.push(ch.topic);
    if (ch.topic === topic && subscription === null) {
      seen.schemaName = ch.schemaName;
      seen.encoding = ch.encoding;
      seen.schemaEncoding = ch.schemaEncoding;
      reader = new MessageReader(parse(ch.schema, { ros2: true }));
      subscription = client.subscribe(ch.id);
      if (mode === "slow") {
        ws._socket.pause(); // read nothing until SIGUSR2: the server's backlog for us fills
        setInterval(() => {}, 1000); // a paused socket does not keep node's event loop alive
      }
    }
    if (ch.topic === `${topic}/trace`) traceSubscription = client.subscribe(ch.id);
  }
});
client.on("time", (m) => { seen.times += 1; seen.lastTimeNs = m.timestamp.toString(); });
client.on("message", (m) => {
  if (m.subscriptionId === traceSubscription) { seen.traceMessages += 1; return; }
  if (m.subscriptionId !== subscription) return;
  const msg = reader.readMessage(new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength));
  const sequence = Number(msg.sequence);
  const next = seen.sequences.length ? seen.sequences[seen.sequences.length - 1] + 1 : 0;
  if (sequence !== next) seen.contiguous = false;
  if (sequence > next) seen.missed += sequence - next; // what the server's backlog dropped for this client
  seen.sequences.push(sequence);
  if (seen.blocks === 0) {
    seen.sampleRate = msg.sample_rate;
    seen.unit = msg.unit;
    seen.source = msg.source;
    seen.firstStampNs = (BigInt(msg.header.stamp.sec) * 1000000000n + BigInt(msg.header.stamp.nanosec)).toString();
    seen.firstLogTimeNs = m.timestamp.toString();
  }
  seen.blocks += 1;
  seen.samples += msg.samples.length;
  chunks.push(Float64Array.from(msg.samples));
  if (mode === "disconnect") { ws.close(); finish(0); }
});
process.on("SIGTERM", () => finish(0));
process.on("SIGUSR2", () => ws._socket.resume()); // slow: read what the server kept for us
