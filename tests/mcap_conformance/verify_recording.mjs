// Independent check of a recording made by the walk_record process: the official reader
// (@mcap/core) checks the file's structure, Foxglove's decoder (@foxglove/omgidl-serialization)
// decodes EVERY message against the schema embedded in the file, and the decoded values are checked.
//
// usage: node verify_recording.mjs FILE.mcap [options]
//   --nodes a,b          every NodeStatus comes from one of these nodes, and each of them is there
//   --recorder NAME      that recorder's statuses all report 0 rejected (dropped) messages
//   --source NAME        SensorState ticks are contiguous, each once (nothing dropped) and end at the last_tick
//                        of NAME's final (FINALIZED) status: every tick it sent after the recorder
//                        joined is in the file
//   --relay NAME --gain G  NAME's corrections: one per tick at most, feet[0].ankle_dz == G * tick, each
//                        for a tick whose SensorState is in the file
//   --bench              every message equals what walk_record_bench published (lib/bench_values.mjs),
//                        ticks 0..N-1 of every per-tick topic, nothing missing (the statuses of
//                        --recorder excepted)
//   --csv DIR            walk_export's CSV files in DIR hold exactly the decoded messages
//   --min topic=N        at least N messages on topic (repeatable)
//   --topic-table FILE   the system's topics and types as `walkctl topics` prints them
//   --foxglove           the robot model (robot_description + .urdf attachment) and both frame trees
//                        (walk/tf/*) as Foxglove's 3D panel needs them (lib/foxglove_checks.mjs)
// Always: schema per topic as in topics.cpp (name, omgidl), cdr channels, qos_profile metadata,
// publish time <= log time. The last line reads "N passed, M failed".
import { readFile } from "node:fs/promises";
import { join } from "node:path";

import { loadDecompressHandlers } from "@mcap/support";

import { benchExpected } from "./lib/bench_values.mjs";
import { check, decoderFor, readBoth, runChecks, sameValue, show } from "./lib/checks.mjs";
import { cellMatches, flatten, parseCsv } from "./lib/flatten.mjs";
import { checkRobotDescription, checkTransforms, ROBOT_DESCRIPTION, ROBOT_DESCRIPTION_TYPE }
  from "./lib/foxglove_checks.mjs";

// interfaces/src/topics.cpp, restated (the check must not trust the file for what it should hold);
// --topic-table FILE (the output of `walkctl topics`) replaces it with the installed system's table.
let TYPE_OF_TOPIC = {
  "walk/sensor/state": "walk::msg::SensorState",
  "walk/sim/ground_truth": "walk::msg::GroundTruth",
  "walk/planner/reference": "walk::msg::GaitReference",
  "walk/planner/command": "walk::msg::WalkCommand",
  "walk/control/correction": "walk::msg::Correction",
  "walk/commander/joint_command": "walk::msg::JointCommand",
  "walk/commander/applied_correction": "walk::msg::Correction",
  "walk/node/status": "walk::msg::NodeStatus",
  "walk/node/request": "walk::msg::Request",
  "walk/node/reply": "walk::msg::Reply",
  "walk/launcher/status": "walk::msg::LauncherStatus",
  "walk/tf/ground_truth": "foxglove::FrameTransforms",
  "walk/tf/estimated": "foxglove::FrameTransforms",
  "walk/log": "foxglove::Log",
  "walk/control/telemetry": "walk::msg::LayerTelemetry",
};
const NOT_RECORDED = ["walk/record/progress"];
const PER_TICK_TOPICS = ["walk/sensor/state", "walk/sim/ground_truth", "walk/planner/reference",
  "walk/commander/joint_command"];
const STATE_FINALIZED = 4;

function parseArgs(argv) {
  const args = { min: [] };
  for (let i = 0; i < argv.length; i += 1) {
    const a = argv[i];
    const value = () => argv[++i];
    if (a === "--nodes") args.nodes = value().split(",");
    else if (a === "--recorder") args.recorder = value();
    else if (a === "--source") args.source = value();
    else if (a === "--relay") args.relay = value();
    else if (a === "--gain") args.gain = Number(value());
    else if (a === "--bench") args.bench = true;
    else if (a === "--foxglove") args.foxglove = true;
    else if (a === "--csv") args.csv = value();
    else if (a === "--topic-table") args.topicTable = value();
    else if (a === "--min") {
      const [topic, n] = value().split("=");
      args.min.push([topic, Number(n)]);
    } else if (!args.file) args.file = a;
    else throw new Error(`unexpected argument ${a}`);
  }
  if (!args.file) throw new Error("usage: node verify_recording.mjs FILE.mcap [options]");
  return args;
}

function checkChannels(reader) {
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (channel.topic === ROBOT_DESCRIPTION) {  // written by the recorder itself, not a DDS topic
      check(schema?.name === ROBOT_DESCRIPTION_TYPE && schema?.encoding === "omgidl" && channel.messageEncoding === "cdr",
        `${channel.topic}: schema ${schema?.name} (${schema?.encoding}), ${channel.messageEncoding} messages`);
      continue;
    }
    check(TYPE_OF_TOPIC[channel.topic] !== undefined, `channel ${channel.topic} is a topic of the system`);
    check(schema?.name === TYPE_OF_TOPIC[channel.topic], `${channel.topic} schema ${schema?.name}`);
    check(schema?.encoding === "omgidl", `${channel.topic} schema encoding ${schema?.encoding}`);
    check(channel.messageEncoding === "cdr", `${channel.topic} message encoding ${channel.messageEncoding}`);
    check(["control_loop", "state", "event"].includes(channel.metadata.get("qos_profile")),
      `${channel.topic} qos_profile metadata "${channel.metadata.get("qos_profile")}"`);
  }
}

/** topic -> [{ message, value }] in log-time order; every message must decode. */
function decodeAll(reader, messages) {
  const decoders = new Map();
  const byTopic = new Map();
  let undecodable = 0;
  let timesInOrder = true;
  for (const message of messages) {
    const channel = reader.channelsById.get(message.channelId);
    timesInOrder &&= message.publishTime <= message.logTime;
    let value;
    try {
      value = decoderFor(reader.schemasById, decoders, channel).readMessage(message.data);
    } catch (error) {
      if (undecodable++ < 5) console.error(`FAIL: ${channel.topic} seq ${message.sequence}: ${error.message}`);
      continue;
    }
    const list = byTopic.get(channel.topic) ?? [];
    list.push({ message, value });
    byTopic.set(channel.topic, list);
  }
  check(undecodable === 0, `every message decodes against its schema (${undecodable} did not)`);
  check(timesInOrder, "every message's publish time is at or before its log time");
  return byTopic;
}

const ticksOf = (list) => list.map(({ value }) => value.stamp.tick);
const increasing = (ticks) => ticks.every((t, i) => i === 0 || ticks[i - 1] < t);
const contiguous = (ticks) => ticks.every((t, i) => i === 0 || ticks[i - 1] + 1n === t);
const sorted = (ticks) => [...ticks].sort((a, b) => (a < b ? -1 : a > b ? 1 : 0));
// In log-time order, ticks may not increase at the start of a recording: a late-joining reliable
// reader gets the live samples first and the writer's history (KEEP_LAST 32) after its NACK.
const outOfOrder = (ticks) => ticks.filter((t, i) => i > 0 && ticks[i - 1] > t).length;

function checkNodes(byTopic, args) {
  const statuses = (byTopic.get("walk/node/status") ?? []).map(({ value }) => value);
  const names = new Set(statuses.map((s) => s.name));
  if (args.nodes) {
    check([...names].every((n) => args.nodes.includes(n)), `status names ${[...names]} within ${args.nodes}`);
    check(args.nodes.every((n) => names.has(n)), `a status of each of ${args.nodes} (got ${[...names]})`);
  }
  check(statuses.every((s) => s.state >= 0 && s.state <= 4), "every status state is a NodeState");
  if (args.recorder) {
    const own = statuses.filter((s) => s.name === args.recorder);
    check(own.length > 0, `statuses of the recorder ${args.recorder}`);
    check(own.every((s) => s.rejected_inputs === 0), `${args.recorder} reports 0 dropped in all ${own.length} statuses`);
  }
  return statuses;
}

function checkSource(byTopic, statuses, name) {
  const inLogOrder = ticksOf(byTopic.get("walk/sensor/state") ?? []);
  const ticks = sorted(inLogOrder);
  check(ticks.length > 10, `SensorState recorded (${ticks.length})`);
  check(contiguous(ticks), `SensorState ticks ${ticks[0]}..${ticks.at(-1)} each recorded once: nothing dropped`);
  const final = statuses.filter((s) => s.name === name).at(-1);
  check(final?.state === STATE_FINALIZED, `${name}'s last status is FINALIZED (state ${final?.state})`);
  check(final?.last_tick === ticks.at(-1),
    `last recorded tick ${ticks.at(-1)} = ${name}'s last sent tick ${final?.last_tick}`);
  console.log(`${name}: ticks ${ticks[0]}..${ticks.at(-1)}, ${ticks.length} recorded = ` +
    `${ticks.at(-1) - ticks[0] + 1n} sent since the recorder joined (${outOfOrder(inLogOrder)} arrived late)`);
}

function checkRelay(byTopic, name, gain) {
  const corrections = (byTopic.get("walk/control/correction") ?? []).filter(({ value }) => value.source === name);
  const ticks = sorted(ticksOf(corrections));
  const sensorTicks = new Set(ticksOf(byTopic.get("walk/sensor/state") ?? []));
  check(corrections.length > 10, `corrections of ${name} recorded (${corrections.length})`);
  check(increasing(ticks), `${name}: one correction per tick at most`);
  const wrong = corrections.filter(({ value }) => value.feet[0].ankle_dz !== gain * Number(value.stamp.tick));
  check(wrong.length === 0, `${name}: ankle_dz == ${gain} * tick (${wrong.length} differ, e.g. ${show(wrong[0]?.value)})`);
  const firstSensorTick = sorted([...sensorTicks])[0];
  const orphans = ticks.filter((t) => !sensorTicks.has(t) && t >= firstSensorTick);
  check(orphans.length === 0, `each correction answers a recorded tick (${orphans.length} do not)`);
}

function checkBench(byTopic, recorder) {
  for (const [topic, all] of byTopic) {
    if (topic === ROBOT_DESCRIPTION) continue;  // the recorder's own (checked by --foxglove)
    // The recorder's own statuses are in the file too; everything else came from the bench.
    const list = all.filter(({ value }) => topic !== "walk/node/status" || value.name !== recorder);
    const wrong = list.filter(({ value }) => !sameValue(value, benchExpected(topic, value)));
    check(wrong.length === 0, `${topic}: all ${list.length} messages equal the bench's samples` +
      (wrong.length ? ` (${wrong.length} differ, first ${show(wrong[0].value)} vs ${show(benchExpected(topic, wrong[0].value))})` : ""));
  }
  for (const topic of PER_TICK_TOPICS) {
    const ticks = ticksOf(byTopic.get(topic) ?? []);
    check(ticks.length > 0 && ticks[0] === 0n && contiguous(ticks), `${topic}: ticks 0..${ticks.at(-1)} all there`);
    check(ticks.length === byTopic.get("walk/sensor/state")?.length, `${topic}: as many as SensorState`);
  }
  const corrections = byTopic.get("walk/control/correction") ?? [];
  for (const source of ["bench_ctrl0", "bench_ctrl1", "bench_ctrl2"]) {
    const ticks = ticksOf(corrections.filter(({ value }) => value.source === source));
    check(ticks.length === byTopic.get("walk/sensor/state")?.length && contiguous(ticks), `${source}: every tick`);
  }
  for (const [topic, type] of Object.entries(TYPE_OF_TOPIC)) {
    // Every type is published; a second topic of an already published type may be left out. The
    // recorder's own walk/record/progress is not recorded (it is a report to the simulator).
    if (NOT_RECORDED.includes(topic)) continue;
    const typeSeen = [...byTopic.keys()].some((t) => TYPE_OF_TOPIC[t] === type);
    check(byTopic.has(topic) || typeSeen, `bench recording has ${topic} or another ${type} topic`);
  }
}

async function checkCsv(byTopic, dir) {
  for (const [topic, list] of byTopic) {
    if (topic === ROBOT_DESCRIPTION) continue;  // one string, the URDF: walk_export writes no CSV of it
    const file = join(dir, `${topic.replaceAll("/", ".")}.csv`);
    const rows = parseCsv(await readFile(file, "utf8"));
    const [header, ...body] = rows;
    check(header[0] === "log_time_ns" && header[1] === "publish_time_ns", `${file}: time columns`);
    check(body.length === list.length, `${file}: ${body.length} rows for ${list.length} messages`);
    const column = new Map(header.map((name, i) => [name, i]));
    const used = new Set([0, 1]);
    let bad = 0;
    list.forEach(({ message, value }, r) => {
      const row = body[r] ?? [];
      let ok = row.length === header.length && row[0] === message.logTime.toString() &&
        row[1] === message.publishTime.toString();
      const seen = new Set([0, 1]);
      for (const [path, leaf] of flatten(value)) {
        const i = column.get(path);
        ok &&= i !== undefined && cellMatches(row[i], leaf);
        seen.add(i);
        used.add(i);
      }
      ok &&= row.every((cell, i) => seen.has(i) || cell === "");
      if (!ok && bad++ < 3) console.error(`  ${file} row ${r + 1}: ${row.slice(0, 12)} vs ${show(value).slice(0, 300)}`);
    });
    check(bad === 0, `${file}: every cell equals the decoded field (${bad} rows differ)`);
    check(used.size === header.length, `${file}: every column is some message's field`);
  }
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  if (args.topicTable) {
    const lines = (await readFile(args.topicTable, "utf8")).split("\n").filter((l) => l.trim() !== "");
    TYPE_OF_TOPIC = Object.fromEntries(lines.map((l) => l.trim().split(/\s+/).slice(0, 2)));
    check(Object.keys(TYPE_OF_TOPIC).length > 0, `topic table ${args.topicTable} lists topics`);
  }
  const { reader, messages, attachments } = await readBoth(args.file, await loadDecompressHandlers());
  check(reader.header.library === "walk_record", `header library "${reader.header.library}"`);
  checkChannels(reader);
  const byTopic = decodeAll(reader, messages);
  for (const [topic, n] of args.min) {
    check((byTopic.get(topic)?.length ?? 0) >= n, `${topic}: ${byTopic.get(topic)?.length ?? 0} messages, at least ${n}`);
  }
  const statuses = checkNodes(byTopic, args);
  if (args.source) checkSource(byTopic, statuses, args.source);
  if (args.relay) checkRelay(byTopic, args.relay, args.gain);
  if (args.bench) checkBench(byTopic, args.recorder);
  if (args.csv) await checkCsv(byTopic, args.csv);
  if (args.foxglove) checkTransforms(byTopic, checkRobotDescription(byTopic, attachments));
  const summary = [...byTopic].map(([t, l]) => `${t} ${l.length}`).join(", ");
  console.log(`verified ${args.file}: ${messages.length} messages decoded (${summary})`);
}

await runChecks(main);
