// Round-trip check: the messages of two recordings are the same, topic by topic, byte for byte (up to
// the wire's padding to 4 bytes, see padded()) and in the same order (e.g. a recording and the
// recording of its replay by walk_play).
//
// usage: node compare.mjs A.mcap B.mcap [--ignore-status-of a,b] [--topics t1,t2]
//   --ignore-status-of   NodeStatus messages of these nodes are left out of both files (the second
//                        recorder's own statuses exist only in B)
//   --topics             compare only these topics (default: every topic of A)
// The last line reads "N passed, M failed".
import { loadDecompressHandlers } from "@mcap/support";

import { check, decoderFor, padded, readBoth, runChecks } from "./lib/checks.mjs";

function parseArgs(argv) {
  const args = { files: [], ignore: [] };
  for (let i = 0; i < argv.length; i += 1) {
    if (argv[i] === "--ignore-status-of") args.ignore = argv[++i].split(",");
    else if (argv[i] === "--topics") args.topics = argv[++i].split(",");
    else args.files.push(argv[i]);
  }
  if (args.files.length !== 2) throw new Error("usage: node compare.mjs A.mcap B.mcap [--ignore-status-of a,b] [--topics t1,t2]");
  return args;
}

/** topic -> [payload Buffer] in log-time order. */
async function payloadsByTopic(path, ignore, decompressHandlers) {
  const { reader, messages } = await readBoth(path, decompressHandlers);
  const decoders = new Map();
  const byTopic = new Map();
  for (const message of messages) {
    const channel = reader.channelsById.get(message.channelId);
    if (channel.topic === "walk/node/status" && ignore.length > 0) {
      const status = decoderFor(reader.schemasById, decoders, channel).readMessage(message.data);
      if (ignore.includes(status.name)) continue;
    }
    const list = byTopic.get(channel.topic) ?? [];
    list.push(padded(message.data));
    byTopic.set(channel.topic, list);
  }
  return byTopic;
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const handlers = await loadDecompressHandlers();
  const a = await payloadsByTopic(args.files[0], args.ignore, handlers);
  const b = await payloadsByTopic(args.files[1], args.ignore, handlers);
  const topics = args.topics ?? [...a.keys()];
  check(topics.length > 0, "there are topics to compare");
  for (const topic of topics) {
    const left = a.get(topic) ?? [];
    const right = b.get(topic) ?? [];
    check(left.length > 0, `${topic}: ${args.files[0]} has messages`);
    check(left.length === right.length, `${topic}: ${left.length} messages in A, ${right.length} in B`);
    const first = left.findIndex((payload, i) => right[i] === undefined || Buffer.compare(payload, right[i]) !== 0);
    check(first === -1, `${topic}: every payload equal and in order (first difference at #${first})`);
    console.log(`${topic}: ${left.length} messages compared`);
  }
  const extra = [...b.keys()].filter((t) => !a.has(t));
  check(args.topics !== undefined || extra.length === 0, `B has no topic A lacks (${extra})`);
}

await runChecks(main);
