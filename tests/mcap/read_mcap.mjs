// Reads an MCAP file with Foxglove's libraries (@mcap/core through its
// summary and chunk indexes, as Foxglove seeks; @foxglove/rosmsg2-
// serialization decoding each message with the ROS 2 definition embedded
// in its schema) and prints one JSON line per message:
//   {"topic": ..., "log_time_ns": "...", "message": {...}}
// then a last line {"summary": {"channels": N, "messages": N, "chunks": N}}.
// Usage: node read_mcap.mjs FILE.mcap
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

const file = await open(process.argv[2], "r");
const readable = {
  size: async () => BigInt((await file.stat()).size),
  read: async (offset, length) => {
    const buffer = new Uint8Array(Number(length));
    await file.read(buffer, 0, Number(length), Number(offset));
    return buffer;
  },
};
const reader = await McapIndexedReader.Initialize({ readable });
const decoders = new Map();
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  if (schema.encoding !== "ros2msg" || channel.messageEncoding !== "cdr") {
    throw new Error(`channel ${channel.topic}: schema ${schema.encoding}, messages ${channel.messageEncoding}`);
  }
  const definitions = parse(new TextDecoder().decode(schema.data), { ros2: true });
  decoders.set(id, { topic: channel.topic, reader: new MessageReader(definitions) });
}
const plain = (_key, value) =>
  typeof value === "bigint" ? value.toString() : ArrayBuffer.isView(value) ? Array.from(value) : value;
let messages = 0;
for await (const m of reader.readMessages()) {
  const d = decoders.get(m.channelId);
  const message = d.reader.readMessage(m.data);
  process.stdout.write(JSON.stringify({ topic: d.topic, log_time_ns: m.logTime.toString(), message }, plain) + "\n");
  messages += 1;
}
process.stdout.write(JSON.stringify({ summary: { channels: decoders.size, messages, chunks: reader.chunkIndexes.length } }) + "\n");
await file.close();
