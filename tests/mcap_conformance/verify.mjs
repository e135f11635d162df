// Independent check of an MCAP file written by walk_record, with the official TypeScript reader
// (@mcap/core) and Foxglove's OMG IDL / CDR decoder (@foxglove/omgidl-serialization).
//
// usage: node verify.mjs FILE.mcap EXPECTED.json
//   EXPECTED.json: [{ "topic": "...", "index": N, "value": { ...decoded fields... } }, ...]
//   where index counts the messages of that topic in log-time order. A uint64/int64 field is
//   decoded as a BigInt and may be given as a number or a decimal string.
//
// Exit code 0 when every check passes, 1 otherwise; the last line reads "N passed, M failed".

import { open, readFile } from "node:fs/promises";
import { crc32 } from "node:zlib";

import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";

const MESSAGE_INDEX_OPCODE = 0x07;

let passed = 0;
let failed = 0;

function check(condition, description) {
  if (condition) {
    passed += 1;
  } else {
    failed += 1;
    console.error(`FAIL: ${description}`);
  }
}

/** Deep equality where exact numbers are required (tolerance 0: the writer printed every
 * double with 17 significant digits, which round-trips exactly). */
function sameValue(actual, expected) {
  if (typeof actual === "bigint") {
    return (typeof expected === "string" || typeof expected === "number") &&
      actual === BigInt(expected);
  }
  if (ArrayBuffer.isView(actual)) {
    return sameValue(Array.from(actual), expected);
  }
  if (Array.isArray(actual)) {
    return Array.isArray(expected) && actual.length === expected.length &&
      actual.every((item, i) => sameValue(item, expected[i]));
  }
  if (actual !== null && typeof actual === "object") {
    if (expected === null || typeof expected !== "object") return false;
    const keys = Object.keys(expected);
    return keys.length === Object.keys(actual).length &&
      keys.every((key) => sameValue(actual[key], expected[key]));
  }
  return Object.is(actual, expected);
}

function show(value) {
  return JSON.stringify(value, (_key, v) =>
    typeof v === "bigint" ? `${v}n` : ArrayBuffer.isView(v) ? Array.from(v) : v);
}

/** Parses the Message Index records the chunk index points at; returns the number of entries. */
async function countIndexedMessages(readable, chunkIndex) {
  let entries = 0;
  for (const [channelId, offset] of chunkIndex.messageIndexOffsets) {
    const prefix = await readable.read(offset, 9n);
    const prefixView = new DataView(prefix.buffer, prefix.byteOffset, prefix.byteLength);
    const opcode = prefixView.getUint8(0);
    const length = prefixView.getBigUint64(1, true);
    const content = await readable.read(offset + 9n, length);
    const view = new DataView(content.buffer, content.byteOffset, content.byteLength);
    check(opcode === MESSAGE_INDEX_OPCODE, `Message Index record at offset ${offset}`);
    check(view.getUint16(0, true) === channelId, `Message Index at ${offset} is for channel ${channelId}`);
    const arrayBytes = view.getUint32(2, true);
    check(arrayBytes % 16 === 0 && 6 + arrayBytes <= content.byteLength,
      `Message Index at ${offset} array length ${arrayBytes}`);
    entries += arrayBytes / 16;
  }
  return entries;
}

function decoderFor(schemasById, decoders, channel) {
  let decoder = decoders.get(channel.schemaId);
  if (decoder == undefined) {
    const schema = schemasById.get(channel.schemaId);
    check(schema != undefined, `channel ${channel.topic} has its schema in the summary`);
    check(schema?.encoding === "omgidl", `schema ${schema?.name} encoding is omgidl`);
    const idl = new TextDecoder().decode(schema.data);
    decoder = new MessageReader(schema.name, parseIDL(idl));
    decoders.set(channel.schemaId, decoder);
  }
  return decoder;
}

async function readIndexed(path, decompressHandlers) {
  const handle = await open(path, "r");
  try {
    const readable = new FileHandleReadable(handle);
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    const stats = reader.statistics;
    check(stats != undefined, "summary has a Statistics record");
    check(reader.chunkIndexes.length > 0, "summary has Chunk Index records");
    check(stats?.chunkCount === reader.chunkIndexes.length,
      `Statistics chunk count ${stats?.chunkCount} = ${reader.chunkIndexes.length} chunk indexes`);
    check(stats?.channelCount === reader.channelsById.size, "Statistics channel count");
    check(stats?.schemaCount === reader.schemasById.size, "Statistics schema count");
    let indexed = 0;
    for (const chunkIndex of reader.chunkIndexes) {
      indexed += await countIndexedMessages(readable, chunkIndex);
    }
    check(BigInt(indexed) === stats?.messageCount,
      `Message Index entries ${indexed} = Statistics message count ${stats?.messageCount}`);

    const messages = [];
    for await (const message of reader.readMessages({ validateCrcs: true })) {
      messages.push(message);
    }
    check(BigInt(messages.length) === stats?.messageCount,
      `indexed reader read ${messages.length} messages, Statistics say ${stats?.messageCount}`);
    for (const [channelId, count] of stats?.channelMessageCounts ?? []) {
      const read = messages.filter((m) => m.channelId === channelId).length;
      check(BigInt(read) === count, `channel ${channelId}: ${read} messages read, ${count} counted`);
    }
    check(messages.every((m, i) => i === 0 || messages[i - 1].logTime <= m.logTime),
      "indexed reader yields messages in log-time order");

    const bytes = await readFile(path);
    const dataEnd = Number(reader.dataEndOffset);
    check(reader.dataSectionCrc != undefined, "DataEnd carries a data-section CRC");
    check(crc32(bytes.subarray(0, dataEnd)) === reader.dataSectionCrc,
      "data-section CRC (node:zlib) matches DataEnd");
    return { reader, messages };
  } finally {
    await handle.close();
  }
}

function readStream(bytes, decompressHandlers) {
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const messages = [];
  const seen = new Set();
  for (let record; (record = stream.nextRecord()) != undefined;) {
    seen.add(record.type);
    if (record.type === "Message") messages.push(record);
  }
  check(stream.done(), "stream reader reached the footer and closing magic");
  for (const type of ["Header", "Schema", "Channel", "DataEnd", "Statistics", "ChunkIndex",
    "SummaryOffset", "Footer"]) {
    check(seen.has(type), `stream reader saw a ${type} record`);
  }
  return messages;
}

async function main() {
  const [path, expectedPath] = process.argv.slice(2);
  if (!path || !expectedPath) {
    console.error("usage: node verify.mjs FILE.mcap EXPECTED.json");
    process.exit(2);
  }
  const expected = JSON.parse(await readFile(expectedPath, "utf8"));
  const decompressHandlers = await loadDecompressHandlers();

  const { reader, messages } = await readIndexed(path, decompressHandlers);
  check(reader.header.library === "walk_record", `header library "${reader.header.library}"`);
  check(reader.header.profile === "", `header profile "${reader.header.profile}"`);

  const streamed = readStream(await readFile(path), decompressHandlers);
  check(streamed.length === messages.length,
    `stream reader read ${streamed.length} messages, indexed reader ${messages.length}`);
  const key = (m) => `${m.channelId}/${m.sequence}/${m.logTime}`;
  const streamedByKey = new Map(streamed.map((m) => [key(m), m]));
  check(messages.every((m) => Buffer.compare(Buffer.from(m.data), Buffer.from(streamedByKey.get(key(m))?.data ?? [])) === 0),
    "stream and indexed readers return the same message bytes");

  // Decode each message against its embedded schema and compare with the expected values.
  const decoders = new Map();
  const decodedByTopic = new Map();
  for (const message of messages) {
    const channel = reader.channelsById.get(message.channelId);
    check(channel?.messageEncoding === "cdr", `channel ${channel?.topic} message encoding cdr`);
    const decoder = decoderFor(reader.schemasById, decoders, channel);
    const list = decodedByTopic.get(channel.topic) ?? [];
    list.push(decoder.readMessage(message.data));
    decodedByTopic.set(channel.topic, list);
  }
  const decodedCount = [...decodedByTopic.values()].reduce((sum, list) => sum + list.length, 0);
  check(decodedCount === expected.length, `${decodedCount} decoded messages, ${expected.length} expected`);
  for (const { topic, index, value } of expected) {
    const actual = decodedByTopic.get(topic)?.[index];
    check(sameValue(actual, value),
      `${topic}[${index}] decoded ${show(actual)}, expected ${show(value)}`);
  }
  console.log(`verified ${path}: ${messages.length} messages on ${decodedByTopic.size} topics, ` +
    `${reader.chunkIndexes.length} chunks (${reader.chunkIndexes[0]?.compression || "none"})`);
}

try {
  await main();
} catch (error) {
  failed += 1;
  console.error(`FAIL: ${error.stack ?? error}`);
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
