// Independent reader of an MCAP recording: npm's @mcap/core (indexed: footer, summary, chunk
// indexes, CRCs) and Foxglove's ROS 2 CDR decoder with each channel's ros2msg schema.
// Prints JSON: header, statistics, and per topic its schema, count, and first and last message;
// with --dump TOPIC, also every message of TOPIC (log time and the decoded message) in "dump".
// usage: node read_mcap.mjs FILE.mcap [--dump TOPIC]
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { decompress } from "fzstd";

const path = process.argv[2];
const dumpTopic = process.argv[3] === "--dump" ? process.argv[4] : undefined;
const dump = [];
const handle = await open(path, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, size) => {
    const buffer = new Uint8Array(Number(size));
    await handle.read(buffer, 0, Number(size), Number(offset));
    return buffer;
  },
};
const reader = await McapIndexedReader.Initialize({
  readable,
  decompressHandlers: { zstd: (data, size) => decompress(data, new Uint8Array(Number(size))) },
});
const decoders = new Map();
const topics = {};
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  const text = new TextDecoder().decode(schema.data);
  decoders.set(id, new MessageReader(parse(text, { ros2: true })));
  topics[channel.topic] = { schema: schema.name, schema_encoding: schema.encoding, message_encoding: channel.messageEncoding,
                            metadata: Object.fromEntries(channel.metadata), count: 0 };
}
for await (const message of reader.readMessages()) {
  const channel = reader.channelsById.get(message.channelId);
  const decoded = decoders.get(message.channelId).readMessage(message.data);
  const t = topics[channel.topic];
  if (t.count === 0) t.first = { log_time: message.logTime, message: decoded };
  t.last = { log_time: message.logTime, message: decoded };
  t.count += 1;
  if (channel.topic === dumpTopic) dump.push({ log_time: message.logTime, message: decoded });
}
const stats = reader.statistics;
const out = {
  profile: reader.header.profile,
  library: reader.header.library,
  chunks: reader.chunkIndexes.length,
  compression: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
  message_count: stats.messageCount,
  topics,
  ...(dumpTopic ? { dump } : {}),
};
console.log(JSON.stringify(out, (k, v) => (typeof v === "bigint" ? Number(v) : ArrayBuffer.isView(v) ? Array.from(v) : v), 1));
await handle.close();
