// An independent client of snake_dc's Foxglove bridge: npm's @foxglove/ws-protocol over npm's ws,
// messages decoded (and one encoded) by Foxglove's own ROS 2 CDR reader and writer from the
// schema each channel advertises. Prints one JSON object on stdout.
//   node foxglove_client.mjs ws://127.0.0.1:PORT [--topic T]... [--count N] [--get NAME]...
//        [--set NAME=JSON]... [--publish TOPIC=TYPE=JSON] [--timeout S]
//   node foxglove_client.mjs ws://127.0.0.1:PORT --all [--stall]   (the viewer benchmark's clients)
// --all: subscribe to every channel and read until killed, counting messages; --stall: then stop
// reading the socket altogether (a client that hangs).
// --schema TYPE=FILE: the ros2msg definition to encode TYPE with when no channel advertises it.
// --count: messages to collect per --topic (default 20); --set values are JSON (a double that
// looks whole is sent with type float64); --publish advertises TOPIC as TYPE and sends JSON as
// CDR three times, 0.5 s apart.
import wsProtocol from "@foxglove/ws-protocol";
import rosmsg from "@foxglove/rosmsg";
import serialization from "@foxglove/rosmsg2-serialization";
import WebSocket from "ws";
import fs from "node:fs";

const { FoxgloveClient } = wsProtocol; // CommonJS packages: their exports through the default
const { parse } = rosmsg;
const { MessageReader, MessageWriter } = serialization;

const args = process.argv.slice(2);
const url = args.shift();
const topics = [], gets = [], sets = [], publishes = [], schemas = [];
let count = 20, timeout = 30, all = false, stall = false;
while (args.length) {
  const a = args.shift();
  if (a === "--topic") topics.push(args.shift());
  else if (a === "--count") count = Number(args.shift());
  else if (a === "--get") gets.push(args.shift());
  else if (a === "--set") sets.push(args.shift());
  else if (a === "--publish") publishes.push(args.shift());
  else if (a === "--timeout") timeout = Number(args.shift());
  else if (a === "--schema") schemas.push(args.shift());
  else if (a === "--all") all = true;
  else if (a === "--stall") stall = true;
  else throw new Error(`unknown argument ${a}`);
}

const out = { serverInfo: null, channels: {}, messages: {}, times: 0, lastTime: null, parameters: {}, status: [] };
const readers = new Map(); // subscription id -> [topic, MessageReader]
const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const bigintSafe = (_k, v) => (typeof v === "bigint" ? Number(v) : ArrayBuffer.isView(v) ? Array.from(v) : v);
let finished = false;
const finish = (code) => {
  if (finished) return;
  finished = true;
  process.stdout.write(JSON.stringify(out, bigintSafe) + "\n");
  client.close();
  setTimeout(() => process.exit(code), 100);
};
if (!all)
  setTimeout(() => {
    out.error = `timed out after ${timeout} s`;
    finish(1);
  }, timeout * 1000);
if (stall) ws.on("open", () => setTimeout(() => ws._socket.pause(), 500)); // the kernel's buffers fill, then the server's queue
process.on("SIGTERM", () => finish(0));

const definitionOf = (schema) => parse(schema, { ros2: true });
let pending = gets.length + sets.length + publishes.length;
const done = () => topics.every((t) => (out.messages[t] ?? []).length >= count) && pending <= 0;

client.on("serverInfo", (info) => {
  out.serverInfo = info;
  if (gets.length) client.getParameters(gets, "get");
  if (sets.length) {
    const parameters = sets.map((s) => {
      const at = s.indexOf("=");
      const value = JSON.parse(s.slice(at + 1));
      return typeof value === "number" && !Number.isInteger(value)
        ? { name: s.slice(0, at), value, type: "float64" }
        : { name: s.slice(0, at), value };
    });
    client.setParameters(parameters, "set");
  }
  for (const p of publishes) {
    const [topic, type] = p.split("=", 2);
    const json = p.slice(topic.length + type.length + 2);
    // The schema of the type, as the server advertises it when it has a channel of it.
    const given = schemas.find((s) => s.startsWith(type + "="));
    const wait = setInterval(() => {
      const known = Object.values(out.channels).find((c) => c.schemaName === type);
      if (!known && !given) return;
      clearInterval(wait);
      const schema = known ? known.schema : fs.readFileSync(given.slice(type.length + 1), "utf8");
      const writer = new MessageWriter(definitionOf(schema));
      const id = client.advertise({ topic, encoding: "cdr", schemaName: type });
      let sent = 0;
      const send = setInterval(() => {
        client.sendMessage(id, writer.writeMessage(JSON.parse(json)));
        if (++sent === 3) {
          clearInterval(send);
          out.published = (out.published ?? 0) + 1;
          if (--pending <= 0 && done()) finish(0);
        }
      }, 500);
    }, 50);
  }
});
client.on("advertise", (channels) => {
  for (const c of channels) {
    out.channels[c.topic] = { id: c.id, encoding: c.encoding, schemaName: c.schemaName, schemaEncoding: c.schemaEncoding, schema: c.schema };
    if (all) {
      const id = client.subscribe(c.id);
      readers.set(id, [c.topic, null]);
    } else if (topics.includes(c.topic)) {
      const id = client.subscribe(c.id);
      readers.set(id, [c.topic, new MessageReader(definitionOf(c.schema))]);
    }
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const [topic, reader] = readers.get(subscriptionId);
  if (!reader) {
    out.received = (out.received ?? 0) + 1;
    return;
  }
  const list = (out.messages[topic] ??= []);
  if (list.length >= count) return;
  list.push({ timestamp: Number(timestamp), message: reader.readMessage(new Uint8Array(data.buffer, data.byteOffset, data.byteLength)) });
  if (done()) finish(0);
});
client.on("time", ({ timestamp }) => {
  out.times += 1;
  out.lastTime = Number(timestamp);
});
client.on("parameterValues", ({ parameters, id }) => {
  for (const p of parameters) out.parameters[p.name] = p.value;
  if (id === "get" || id === "set") pending -= id === "get" ? gets.length : sets.length;
  if (done()) finish(0);
});
client.on("status", (s) => out.status.push(s));
client.on("error", (e) => {
  out.error = String(e?.message ?? e);
  finish(1);
});
