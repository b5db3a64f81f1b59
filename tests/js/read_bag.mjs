// Reads an MCAP bag with the JavaScript stack Foxglove uses: @mcap/core (stream and
// indexed readers, decompression from @mcap/support), @foxglove/rosmsg (parses every
// ros2msg schema) and @foxglove/rosmsg2-serialization (decodes every message).
//
// Each decoded message is encoded again with rosmsg2-serialization's writer and must
// give the recorded bytes: the values JavaScript decoded are exactly ours. The stream
// count must equal the indexed reader's and the bag's statistics.
//
//   npm ci --prefix tests && node tests/js/read_bag.mjs BAG.mcap
//
// Prints one line per topic and a final "ok: N messages" line; exits 1 on any failure.
// Driven by tests/tests/bags.rs.
import { readFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

function fail(message) {
  console.error(`read_bag.mjs: ${message}`);
  process.exit(1);
}

const path = process.argv[2];
if (!path) fail("usage: node read_bag.mjs BAG.mcap");
const bytes = new Uint8Array(await readFile(path));
const decompressHandlers = await loadDecompressHandlers();

const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
stream.append(bytes);
const codecs = new Map(); // schema id -> { reader, writer, name }
const channels = new Map(); // channel id -> { topic, codec }
const counts = new Map();
let messages = 0;
let profile;
for (let record; (record = stream.nextRecord()); ) {
  switch (record.type) {
    case "Header":
      profile = record.profile;
      break;
    case "Schema": {
      if (record.encoding !== "ros2msg") fail(`schema ${record.name} is ${record.encoding}`);
      const text = new TextDecoder().decode(record.data);
      const definitions = parse(text, { ros2: true });
      codecs.set(record.id, {
        name: record.name,
        reader: new MessageReader(definitions),
        writer: new MessageWriter(definitions),
      });
      break;
    }
    case "Channel": {
      if (record.messageEncoding !== "cdr") fail(`${record.topic} is ${record.messageEncoding}`);
      if (!record.metadata.get("offered_qos_profiles")) fail(`${record.topic} has no QoS`);
      const codec = codecs.get(record.schemaId);
      if (!codec) fail(`${record.topic}: unknown schema ${record.schemaId}`);
      channels.set(record.id, { topic: record.topic, codec });
      break;
    }
    case "Message": {
      const channel = channels.get(record.channelId);
      if (!channel) fail(`message on unknown channel ${record.channelId}`);
      const value = channel.codec.reader.readMessage(record.data);
      const again = channel.codec.writer.writeMessage(value);
      if (Buffer.compare(Buffer.from(again), Buffer.from(record.data)) !== 0) {
        fail(`${channel.topic} at ${record.logTime}: decoded and re-encoded, the bytes differ`);
      }
      counts.set(channel.topic, (counts.get(channel.topic) ?? 0) + 1);
      messages += 1;
      break;
    }
    default:
      break;
  }
}
if (!stream.done()) fail("the stream reader did not reach the end of the file");
if (profile !== "ros2") fail(`profile ${profile}`);

const indexed = await McapIndexedReader.Initialize({
  decompressHandlers,
  readable: {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  },
});
let indexedCount = 0;
for await (const _ of indexed.readMessages()) indexedCount += 1;
const stats = Number(indexed.statistics?.messageCount ?? -1n);
if (indexedCount !== messages || stats !== messages) {
  fail(`stream reader ${messages}, indexed reader ${indexedCount}, statistics ${stats}`);
}
for (const [topic, n] of [...counts].sort()) console.log(`${topic}: ${n}`);
console.log(`ok: ${messages} messages, ${codecs.size} schemas parsed`);
