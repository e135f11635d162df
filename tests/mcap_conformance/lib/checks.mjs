// Shared by the conformance scripts: a pass/fail counter, and the structural checks of an MCAP
// file with the official TypeScript reader (@mcap/core): indexed and stream readers, CRCs, Message
// Index records, Statistics.
import { open, readFile } from "node:fs/promises";
import { crc32 } from "node:zlib";

import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";

const MESSAGE_INDEX_OPCODE = 0x07;

export const counts = { passed: 0, failed: 0 };

export function check(condition, description) {
  if (condition) {
    counts.passed += 1;
  } else {
    counts.failed += 1;
    console.error(`FAIL: ${description}`);
  }
  return condition;
}

/** Runs `main`, prints "N passed, M failed" and exits 0 only when nothing failed. */
export async function runChecks(main) {
  try {
    await main();
  } catch (error) {
    counts.failed += 1;
    console.error(`FAIL: ${error.stack ?? error}`);
  }
  console.log(`${counts.passed} passed, ${counts.failed} failed`);
  process.exit(counts.failed === 0 ? 0 : 1);
}

/** Deep equality where exact numbers are required. */
export function sameValue(actual, expected) {
  if (typeof actual === "bigint") {
    return (typeof expected === "string" || typeof expected === "number" || typeof expected === "bigint") &&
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

export function show(value) {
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

/** A decoder per schema, built from the schema's own IDL text. */
export function decoderFor(schemasById, decoders, channel) {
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

/** Indexed reader: summary, chunk indexes, message indexes, CRCs. Messages in log-time order. */
export async function readIndexed(path, decompressHandlers) {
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

    const attachments = [];
    for await (const attachment of reader.readAttachments({ validateCrcs: true })) attachments.push(attachment);
    check(attachments.length === reader.attachmentIndexes.length,
      `${attachments.length} attachments read, ${reader.attachmentIndexes.length} indexed`);
    const bytes = await readFile(path);
    const dataEnd = Number(reader.dataEndOffset);
    check(reader.dataSectionCrc != undefined, "DataEnd carries a data-section CRC");
    check(crc32(bytes.subarray(0, dataEnd)) === reader.dataSectionCrc,
      "data-section CRC (node:zlib) matches DataEnd");
    return { reader, messages, attachments };
  } finally {
    await handle.close();
  }
}

/** Stream reader over the whole file: every record type present, CRCs validated. */
export function readStream(bytes, decompressHandlers) {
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

/** Both readers agree on every message's bytes. */
export async function readBoth(path, decompressHandlers) {
  const { reader, messages, attachments } = await readIndexed(path, decompressHandlers);
  const streamed = readStream(await readFile(path), decompressHandlers);
  check(streamed.length === messages.length,
    `stream reader read ${streamed.length} messages, indexed reader ${messages.length}`);
  const key = (m) => `${m.channelId}/${m.sequence}/${m.logTime}`;
  const streamedByKey = new Map(streamed.map((m) => [key(m), m]));
  check(messages.every((m) => Buffer.compare(Buffer.from(m.data), Buffer.from(streamedByKey.get(key(m))?.data ?? [])) === 0),
    "stream and indexed readers return the same message bytes");
  return { reader, messages, attachments };
}

/** The payload padded with zeros to a multiple of 4 bytes. RTPS pads serialized data to 4 bytes on
 * the wire and a reader sees the padding as part of the payload; a sample delivered inside one
 * process (the recorder's own status, recorded by its second participant) comes without it. */
export function padded(bytes) {
  const extra = (4 - (bytes.length % 4)) % 4;
  return Buffer.concat([Buffer.from(bytes), Buffer.alloc(extra)]);
}
