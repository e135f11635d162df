// Independent check of an MCAP file written by walk_record, with the official TypeScript reader
// (@mcap/core) and Foxglove's OMG IDL / CDR decoder (@foxglove/omgidl-serialization).
//
// usage: node verify.mjs FILE.mcap EXPECTED.json
//   EXPECTED.json: [{ "topic": "...", "index": N, "value": { ...decoded fields... } }, ...]
//   where index counts the messages of that topic in log-time order. A uint64/int64 field is
//   decoded as a BigInt and may be given as a number or a decimal string.
//
// Exit code 0 when every check passes, 1 otherwise; the last line reads "N passed, M failed".

import { readFile } from "node:fs/promises";

import { loadDecompressHandlers } from "@mcap/support";

import { check, decoderFor, readBoth, runChecks, sameValue, show } from "./lib/checks.mjs";

async function main() {
  const [path, expectedPath] = process.argv.slice(2);
  if (!path || !expectedPath) {
    console.error("usage: node verify.mjs FILE.mcap EXPECTED.json");
    process.exit(2);
  }
  const expected = JSON.parse(await readFile(expectedPath, "utf8"));
  const decompressHandlers = await loadDecompressHandlers();

  const { reader, messages } = await readBoth(path, decompressHandlers);
  check(reader.header.library === "walk_record", `header library "${reader.header.library}"`);
  check(reader.header.profile === "", `header profile "${reader.header.profile}"`);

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

await runChecks(main);
