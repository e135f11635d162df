// The values walk_record_bench publishes (src/walk_record/bench/bench_samples.hpp), recomputed from
// the decoded message's tick: every field of every bench sample is checked. Keep the two in step.
const tickValue = (tick, i) => Number(tick) * 1e-3 + i;
const zeros = (n) => Array(n).fill(0);
const vector = (x = 0, y = 0, z = 0) => ({ x, y, z });
const quaternion = (w = 0) => ({ w, x: 0, y: 0, z: 0 });
const pose = () => ({ position: vector(), orientation: quaternion() });
const wrench = (fz = 0) => ({ force: vector(0, 0, fz), torque: vector() });
const stamp = (tick) => ({ tick, time_s: Number(tick) * 1e-3 });

/** The expected message for a decoded one, or undefined when the topic is not a bench topic. */
export function benchExpected(topic, m) {
  switch (topic) {
    case "walk/sensor/state": return {
      stamp: stamp(m.stamp.tick),
      joint_position: zeros(12).map((_, i) => tickValue(m.stamp.tick, i)),
      joint_velocity: zeros(12).map((_, i) => 0 - i),  // +0 for joint 0, as C++ writes it
      feet: [0, 1].map((f) => ({
        ankle_wrench: wrench(300 + f + Number(m.stamp.tick % 7n)),
        bump_compression_m: [0, 1, 2, 3].map((c) => 0.005 * c),
        bump_valid: [true, true, false, true],
      })),
      imu: { orientation: quaternion(1), angular_velocity: vector(), linear_acceleration: vector() },
    };
    case "walk/sim/ground_truth": return {
      stamp: stamp(m.stamp.tick), base_pose: pose(), base_linear_velocity: vector(),
      base_angular_velocity: vector(), com: vector(0, 0, 0.68), contact_wrench: [wrench(), wrench()],
      sole_height_m: [0, tickValue(m.stamp.tick, 1)], foot_pose: [pose(), pose()],
      joint_deflection: new Array(12).fill(0), joint_position: new Array(12).fill(0), contact_force_peak_n: [0, 0],
    };
    case "walk/planner/reference": {
      const ankle = [pose(), pose()];
      ankle[1].position.y = 0.1;
      return {
        stamp: stamp(m.stamp.tick), phase: Number(m.stamp.tick % 5n), support: 0, step_index: 0,
        swing_descending: 0, phase_progress: 0, com: vector(), com_velocity: vector(), dcm: vector(),
        zmp: vector(), ankle_pose: ankle, desired_force_z: [tickValue(m.stamp.tick, 2), 0],
      };
    }
    case "walk/commander/joint_command": return {
      stamp: stamp(m.stamp.tick), position: zeros(12).map((_, i) => tickValue(m.stamp.tick, i)),
    };
    case "walk/control/correction": {
      const source = Number(m.source.replace("bench_ctrl", ""));
      const foot = (dz) => ({ ankle_dz: dz, ankle_dpitch: 0, ankle_droll: 0, ankle_dx: 0, ankle_dy: 0 });
      return {
        stamp: stamp(m.stamp.tick), source: `bench_ctrl${source}`,
        feet: [foot(1e-6 * Number(m.stamp.tick)), foot(0)], com_offset: vector(source),
      };
    }
    case "walk/control/telemetry": {
      const source = Number(m.source.replace("bench_ctrl", ""));
      return {
        stamp: stamp(m.stamp.tick), source: `bench_ctrl${source}`, enabled: source !== 1,
        values: [0, 1, 2].map((i) => ({ name: `value${i}_m`, value: tickValue(m.stamp.tick, i + source) })),
      };
    }
    case "walk/node/status": {
      const node = Number(m.name.replace("bench_node", ""));
      return {
        name: `bench_node${node}`, state: 2, role: 0, last_tick: m.last_tick, rate_hz: 1000, rejected_inputs: 0,
        missed_deadlines: 0, faults: 0,
        parameters: [0, 1].map((p) => ({ name: `gain${p}`, value: 0.5 * p, min: 0, max: 10, live: true, unit: "1/s", description: `bench gain ${p}` })),
        message: `bench, node ${node}`,
      };
    }
    case "walk/launcher/status": return {
      processes: [0, 1, 2].map((p) => ({
        name: `bench_process${p}`, running: true, pid: 1000 + p, restarts: m.processes[0]?.restarts,
        last_exit_code: 0,
      })),
    };
    case "walk/node/request": return {
      id: m.id, client: "bench", target: "bench_nobody", kind: 3, parameter: "", value: 0,
    };
    case "walk/node/reply": return {
      id: m.id, client: "bench", target: "bench_nobody", ok: true,
      message: 'reply, with a comma and "quotes"',
    };
    case "walk/planner/command": return { id: m.id, kind: 2, step_length_m: 0.25 };
    case "walk/tf/estimated": {
      // The tick from the first stamp; every other field follows from it.
      const { sec, nsec } = m.transforms[0]?.timestamp ?? { sec: 0, nsec: 0 };
      const tick = BigInt(sec) * 1000n + BigInt(Math.round(nsec / 1e6));
      const timestamp = { sec: Number(tick / 1000n), nsec: Number(tick % 1000n) * 1000000 };
      const transform = (parent, child, translation) => ({
        timestamp, parent_frame_id: parent, child_frame_id: child, translation, rotation: { x: 0, y: 0, z: 0, w: 1 },
      });
      return {
        transforms: [transform("world", "bench_pelvis", vector(Number(tick) * 1e-3, 0, 0.7)),
          transform("bench_pelvis", "bench_foot", vector(0, -0.1, -0.6))],
      };
    }
    case "walk/log": return {
      timestamp: { sec: m.line, nsec: 0 }, level: 3, message: `bench line ${m.line}, with a comma`, name: "bench",
      file: "bench.cpp", line: m.line,
    };
    default: return undefined;
  }
}
