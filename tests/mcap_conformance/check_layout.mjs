// The Foxglove layout (config/foxglove/walk_layout.json) against a real recording: every topic a panel
// names is a channel of the file, every plotted message path resolves to a number in its messages,
// the 3D panel follows a frame the transforms publish, and the log panel's topic has log lines.
// usage: node check_layout.mjs FILE.mcap LAYOUT.json          The last line reads "N passed, M failed".
import { readFile } from "node:fs/promises";

import { loadDecompressHandlers } from "@mcap/support";

import { check, decoderFor, readIndexed, runChecks } from "./lib/checks.mjs";

/** `"topic".a.b[2].c` -> { topic, steps: ["a", "b", 2, "c"] } (the quoted-topic form of Foxglove paths). */
function parsePath(value) {
  const match = /^"([^"]+)"\.(.+)$/.exec(value);
  if (!match) return undefined;
  const steps = [];
  for (const part of match[2].split(".")) {
    const [, name, indexes] = /^([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)$/.exec(part) ?? [];
    if (name === undefined) return undefined;
    steps.push(name, ...[...indexes.matchAll(/\[(\d+)\]/g)].map((m) => Number(m[1])));
  }
  return { topic: match[1], steps };
}

const resolve = (value, steps) => steps.reduce((v, s) => (v === undefined ? undefined : v[s]), value);

async function main() {
  const [file, layoutFile] = process.argv.slice(2);
  if (!file || !layoutFile) throw new Error("usage: node check_layout.mjs FILE.mcap LAYOUT.json");
  const layout = JSON.parse(await readFile(layoutFile, "utf8"));
  const { reader, messages } = await readIndexed(file, await loadDecompressHandlers());
  const channelOf = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
  const decoders = new Map();
  const firstValue = new Map();  // topic -> a decoded message from the middle of the file
  const middle = messages.slice(Math.floor(messages.length / 2)).concat(messages);
  for (const m of middle) {
    const channel = reader.channelsById.get(m.channelId);
    if (!firstValue.has(channel.topic)) {
      firstValue.set(channel.topic, decoderFor(reader.schemasById, decoders, channel).readMessage(m.data));
    }
  }
  const panels = Object.entries(layout.configById ?? {});
  check(panels.length > 0, `${layoutFile}: panels (${panels.length})`);
  for (const [id, config] of panels.filter(([id]) => id.startsWith("Plot!"))) {
    for (const { value } of config.paths) {
      const path = parsePath(value);
      check(path !== undefined, `${id}: path ${value} is "topic".field form`);
      if (path === undefined) continue;
      check(channelOf.has(path.topic), `${id}: ${path.topic} is a channel of the recording`);
      check(typeof resolve(firstValue.get(path.topic), path.steps) === "number", `${id}: ${value} is a number`);
    }
  }
  const [, threeD] = panels.find(([id]) => id.startsWith("3D!")) ?? [];
  check(threeD !== undefined, "a 3D panel");
  for (const topic of Object.keys(threeD?.topics ?? {})) check(channelOf.has(topic), `3D: ${topic} recorded`);
  for (const layer of Object.values(threeD?.layers ?? {}).filter((l) => l.sourceType === "topic")) {
    check(typeof firstValue.get(layer.topic)?.data === "string", `3D: URDF layer topic ${layer.topic} holds the URDF`);
  }
  const frames = new Set((firstValue.get("walk/tf/ground_truth")?.transforms ?? []).map((t) => t.child_frame_id));
  check(frames.has(threeD?.followTf), `3D: follows ${threeD?.followTf}, a frame of walk/tf/ground_truth`);
  const [, log] = panels.find(([id]) => id.startsWith("Log!")) ?? [];
  check(typeof firstValue.get(log?.topicToRender)?.message === "string", `Log: ${log?.topicToRender} has log lines`);
}

await runChecks(main);
