// Validates an MCAP file written by `handpick-monitor record` with tools nobody on the team
// wrote: @mcap/core's indexed and streaming readers, protobufjs for the schemas.
//   node mcap_validate.mjs FILE [--expect-channels joint_state,tf,...] [--truncated]
// Complete file: summary CRC, data-section CRC, chunk CRCs, chunk indexes, message indexes,
// statistics counts, and EVERY message decoded against its schema's FileDescriptorSet.
// --truncated (a killed recorder): only the streaming reader; every complete message decodes.
// Prints a JSON report on stdout; exit 0 when valid, 1 with the problems on stderr.
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import protobuf from "protobufjs";
import descriptor from "protobufjs/ext/descriptor/index.js";

const args = process.argv.slice(2);
const file = args.find((a) => !a.startsWith("--"));
const truncated = args.includes("--truncated");
const expectIndex = args.indexOf("--expect-channels");
const expectedSuffixes = expectIndex >= 0 ? args[expectIndex + 1].split(",") : [];
if (!file) {
  console.error("usage: node mcap_validate.mjs FILE [--expect-channels a,b] [--truncated]");
  process.exit(2);
}

const problems = [];
const bytes = readFileSync(file);

// Node 18 has neither zstd nor lz4 in zlib: the Debian command-line tools decompress.
const decompressHandlers = {
  zstd: (data, size) => checkedSize(execFileSync("zstd", ["-d", "-c", "-q"], { input: data }), size),
  lz4: (data, size) => checkedSize(execFileSync("lz4", ["-d", "-c", "-q"], { input: data }), size),
};
function checkedSize(out, size) {
  if (BigInt(out.length) !== size) problems.push(`chunk decompressed to ${out.length}, not ${size}`);
  return new Uint8Array(out.buffer, out.byteOffset, out.length);
}

const CRC_TABLE = new Uint32Array(256).map((_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(data) {
  let crc = 0xffffffff;
  for (const b of data) crc = CRC_TABLE[(crc ^ b) & 0xff] ^ (crc >>> 8);
  return (crc ^ 0xffffffff) >>> 0;
}

// One protobufjs type per schema id, from the schema's FileDescriptorSet alone.
const decoders = new Map();
function decoderFor(schema) {
  if (!decoders.has(schema.id)) {
    if (schema.encoding !== "protobuf") problems.push(`schema ${schema.name}: encoding ${schema.encoding}`);
    const set = descriptor.FileDescriptorSet.decode(schema.data);
    const root = protobuf.Root.fromDescriptor(set);
    decoders.set(schema.id, root.lookupType(schema.name));
  }
  return decoders.get(schema.id);
}

const counts = new Map(); // topic -> messages decoded
function decodeMessage(channel, schema, data) {
  if (channel.messageEncoding !== "protobuf") problems.push(`${channel.topic}: encoding ${channel.messageEncoding}`);
  try {
    const type = decoderFor(schema);
    const decoded = type.toObject(type.decode(data), { enums: String, longs: String });
    counts.set(channel.topic, (counts.get(channel.topic) ?? 0) + 1);
    return decoded;
  } catch (error) {
    problems.push(`${channel.topic}: message does not decode as ${schema.name}: ${error.message}`);
    return undefined;
  }
}

// Streaming pass: every record in file order, chunk CRCs checked by the reader.
function streamPass() {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const schemas = new Map();
  const channels = new Map();
  let messages = 0;
  let dataEnd;
  let offsetError;
  try {
    for (let record; (record = reader.nextRecord()); ) {
      if (record.type === "Schema") schemas.set(record.id, record);
      if (record.type === "Channel") channels.set(record.id, record);
      if (record.type === "DataEnd") dataEnd = record;
      if (record.type === "Message") {
        const channel = channels.get(record.channelId);
        decodeMessage(channel, schemas.get(channel.schemaId), record.data);
        messages++;
      }
    }
  } catch (error) {
    offsetError = error.message;
  }
  return { messages, done: reader.done(), dataEnd, error: offsetError, channels };
}

// The data-section CRC of DataEnd covers every byte before the DataEnd record.
function checkDataCrc(reader, dataEnd) {
  const dataEndOffset = Number(reader.footer.summaryStart) - (1 + 8 + 4);
  const expected = dataEnd?.dataSectionCrc ?? 0;
  const actual = crc32(bytes.subarray(0, dataEndOffset));
  if (expected !== 0 && expected !== actual) problems.push(`data section CRC ${actual} != ${expected}`);
  return expected !== 0;
}

async function indexedPass() {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const perChannel = new Map();
  let messages = 0;
  let previousTime = -1n;
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(message.channelId);
    decodeMessage(channel, reader.schemasById.get(channel.schemaId), message.data);
    perChannel.set(message.channelId, (perChannel.get(message.channelId) ?? 0n) + 1n);
    if (message.logTime < previousTime) problems.push("indexed messages out of log-time order");
    previousTime = message.logTime;
    messages++;
  }
  const stats = reader.statistics;
  if (!stats) problems.push("no Statistics record in the summary");
  else {
    if (stats.messageCount !== BigInt(messages)) problems.push(`statistics say ${stats.messageCount} messages, read ${messages}`);
    if (stats.chunkCount !== reader.chunkIndexes.length) problems.push(`statistics say ${stats.chunkCount} chunks, ${reader.chunkIndexes.length} indexed`);
    if (stats.channelCount !== reader.channelsById.size) problems.push("statistics channel count differs");
    for (const [id, count] of stats.channelMessageCounts) {
      if ((perChannel.get(id) ?? 0n) !== count) problems.push(`channel ${id}: statistics ${count}, read ${perChannel.get(id) ?? 0n}`);
    }
  }
  for (const chunk of reader.chunkIndexes) {
    if (chunk.messageIndexOffsets.size === 0) problems.push(`chunk at ${chunk.chunkStartOffset} has no message index`);
    if (bytes[Number(chunk.chunkStartOffset)] !== 0x06) problems.push(`chunk index points at ${chunk.chunkStartOffset}, not a chunk`);
  }
  return { reader, messages };
}

const report = { file, bytes: bytes.length };
const stream = streamPass();
report.stream_messages = stream.messages;
report.stream_done = stream.done;
if (truncated) {
  report.stream_error = stream.error ?? null;
  if (stream.messages === 0) problems.push("no complete message in the truncated file");
  if (stream.error && !/not enough|truncat|remaining|expected/i.test(stream.error)) {
    // A cut file ends mid-record: the reader waits for more bytes (done() false), it must not fail.
    problems.push(`streaming reader failed: ${stream.error}`);
  }
} else {
  if (stream.error) problems.push(`streaming reader: ${stream.error}`);
  if (!stream.done) problems.push("streaming reader did not reach the footer");
  counts.clear();
  const { reader, messages } = await indexedPass();
  report.indexed_messages = messages;
  report.chunks = reader.chunkIndexes.length;
  report.data_crc_checked = checkDataCrc(reader, stream.dataEnd);
  report.summary_crc_checked = reader.footer.summaryCrc !== 0;
  if (messages !== stream.messages) problems.push(`indexed reader ${messages} vs streaming ${stream.messages} messages`);
  report.schemas = [...reader.schemasById.values()].map((s) => s.name).sort();
}
report.channels = Object.fromEntries([...counts.entries()].sort());
for (const suffix of expectedSuffixes) {
  if (![...counts.keys()].some((topic) => topic.endsWith(`/${suffix}`))) problems.push(`no messages on a /<robot>/${suffix} channel`);
}
report.problems = problems;
console.log(JSON.stringify(report));
if (problems.length > 0) {
  console.error(problems.join("\n"));
  process.exit(1);
}
