// Determinism check: two recordings of the same lockstep scenario carry the same control messages,
// tick by tick, byte for byte. Messages are grouped per topic and per writer (Correction's `source`;
// several layers write one topic, in an order that depends on scheduling) and keyed by stamp.tick:
// every stream must hold each tick from 0 on exactly once, without a gap (a complete recording) -
// a re-sent copy of a tick is allowed only if it is byte-identical - and both files must agree on
// every tick up to the last one both runs completed (--until-tick).
//
// usage: node compare_ticks.mjs A.mcap B.mcap --topics t1,t2 --until-tick N [--decoded]
// --decoded compares every decoded field instead of the CDR bytes (each number to the last bit, in its
// shortest round-trip form; -0 and 0 compare equal): CDR's alignment padding is not written by Fast CDR,
// so it holds whatever the buffer held, which differs when writers share a process (walk_layer_container).
// The last line reads "N passed, M failed".
import { loadDecompressHandlers } from "@mcap/support";

import { check, decoderFor, padded, readBoth, runChecks } from "./lib/checks.mjs";

function parseArgs(argv) {
  const args = { files: [], topics: [], untilTick: undefined, decoded: false };
  for (let i = 0; i < argv.length; i += 1) {
    if (argv[i] === "--topics") args.topics = argv[++i].split(",");
    else if (argv[i] === "--until-tick") args.untilTick = BigInt(argv[++i]);
    else if (argv[i] === "--decoded") args.decoded = true;
    else args.files.push(argv[i]);
  }
  if (args.files.length !== 2 || args.topics.length === 0 || args.untilTick === undefined) {
    throw new Error("usage: node compare_ticks.mjs A.mcap B.mcap --topics t1,t2 --until-tick N");
  }
  return args;
}

/** "topic [source]" -> Map(tick -> payload), checking that re-sent copies are identical. */
const exact = (_key, value) => (typeof value === "bigint" ? value.toString() : value);

async function streams(path, topics, handlers, decodedOnly) {
  const { reader, messages } = await readBoth(path, handlers);
  const decoders = new Map();
  const out = new Map();
  let resent = 0;
  for (const message of messages) {
    const channel = reader.channelsById.get(message.channelId);
    if (!topics.includes(channel.topic)) continue;
    const decoded = decoderFor(reader.schemasById, decoders, channel).readMessage(message.data);
    const name = decoded.source ? `${channel.topic} [${decoded.source}]` : channel.topic;
    const byTick = out.get(name) ?? new Map();
    const tick = BigInt(decoded.stamp.tick);
    const payload = decodedOnly ? Buffer.from(JSON.stringify(decoded, exact)) : padded(message.data);
    if (byTick.has(tick)) {
      resent += 1;
      check(Buffer.compare(byTick.get(tick), payload) === 0, `${path}: ${name} tick ${tick}: a re-sent copy is identical`);
    }
    byTick.set(tick, payload);
    out.set(name, byTick);
  }
  console.log(`${path}: ${out.size} streams, ${resent} re-sent copies`);
  return out;
}

function missingTicks(byTick, untilTick) {
  let missing = 0n;
  for (let t = 0n; t <= untilTick; t += 1n) if (!byTick.has(t)) missing += 1n;
  return missing;
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const handlers = await loadDecompressHandlers();
  const a = await streams(args.files[0], args.topics, handlers, args.decoded);
  const b = await streams(args.files[1], args.topics, handlers, args.decoded);
  for (const topic of args.topics) {
    check([...a.keys()].some((name) => name.startsWith(topic)), `${topic}: A has messages`);
  }
  const names = (m) => [...m.keys()].sort().join("; ");
  check(names(a) === names(b), `the same streams in A and B (A: ${names(a)}; B: ${names(b)})`);
  for (const [name, left] of a) {
    const right = b.get(name) ?? new Map();
    check(missingTicks(left, args.untilTick) === 0n, `${name}: A has every tick 0..${args.untilTick}`);
    check(missingTicks(right, args.untilTick) === 0n, `${name}: B has every tick 0..${args.untilTick}`);
    let first = -1n;
    for (let t = 0n; t <= args.untilTick; t += 1n) {
      const x = left.get(t);
      const y = right.get(t);
      if (x === undefined || y === undefined || Buffer.compare(x, y) !== 0) {
        first = t;
        break;
      }
    }
    check(first === -1n, `${name}: ticks 0..${args.untilTick} bit-identical (first difference at tick ${first})`);
    console.log(`${name}: ${args.untilTick + 1n} ticks compared`);
  }
}

await runChecks(main);
