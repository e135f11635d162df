// What Foxglove's 3D panel needs from a recording, checked on the decoded messages: the robot model
// (a robot_description channel and the same URDF as an attachment) and two frame trees whose links
// are the URDF's (walk/tf/ground_truth from the simulator's truth, walk/tf/estimated prefixed).
import { check } from "./checks.mjs";

export const ROBOT_DESCRIPTION = "robot_description";
export const ROBOT_DESCRIPTION_TYPE = "std_msgs::msg::String";

const linkNames = (urdf) => [...urdf.matchAll(/<link\s+name="([^"]+)"/g)].map((m) => m[1]);

/** The URDF text of the recording (checked to be there, once, and equal to its attachment). */
export function checkRobotDescription(byTopic, attachments) {
  const list = byTopic.get(ROBOT_DESCRIPTION) ?? [];
  check(list.length === 1, `${ROBOT_DESCRIPTION}: one message (${list.length})`);
  const urdf = list[0]?.value.data ?? "";
  check(linkNames(urdf).length > 0, `${ROBOT_DESCRIPTION}: a URDF with links (${linkNames(urdf).length})`);
  const urdfAttachments = attachments.filter((a) => a.name.endsWith(".urdf"));
  check(urdfAttachments.length === 1, `one .urdf attachment (${attachments.map((a) => a.name)})`);
  const attached = Buffer.from(urdfAttachments[0]?.data ?? []).toString("utf8");
  check(attached === urdf, "the attachment holds the same URDF as the robot_description message");
  return urdf;
}

function transformPose(t) {
  const { x, y, z, w } = t.rotation;
  return { p: [t.translation.x, t.translation.y, t.translation.z], q: [w, x, y, z] };
}
const qmul = ([aw, ax, ay, az], [bw, bx, by, bz]) => [
  aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
  aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw];
const rotate = (q, [x, y, z]) => qmul(qmul(q, [0, x, y, z]), [q[0], -q[1], -q[2], -q[3]]).slice(1);
const compose = (a, b) => ({ p: rotate(a.q, b.p).map((v, i) => v + a.p[i]), q: qmul(a.q, b.q) });

/** Pose of `frame` in "world", chaining the message's transforms as a viewer does. */
function worldPose(transforms, frame) {
  const byChild = new Map(transforms.map((t) => [t.child_frame_id, t]));
  let pose = { p: [0, 0, 0], q: [1, 0, 0, 0] };
  for (let f = frame, hops = 0; f !== "world"; hops += 1) {
    const t = byChild.get(f);
    if (t === undefined || hops > 64) return undefined;
    pose = compose(transformPose(t), pose);
    f = t.parent_frame_id;
  }
  return pose;
}

function nearestInTime(list, logTime) {
  let best;
  for (const entry of list) {
    const gap = Math.abs(Number(entry.message.logTime - logTime));
    if (best === undefined || gap < best.gap) best = { gap, entry };
  }
  return best?.entry;
}

/** Both trees: every URDF link under its prefix, unit quaternions, and the truth tree's feet where the
 * simulator's ground truth puts them (nearest message in log time; a foot moves < 1 m/s). */
export function checkTransforms(byTopic, urdf) {
  const links = linkNames(urdf);
  for (const [topic, prefix] of [["walk/tf/ground_truth", ""], ["walk/tf/estimated", "estimated/"]]) {
    const list = byTopic.get(topic) ?? [];
    check(list.length > 10, `${topic}: messages (${list.length})`);
    const missing = new Set();
    let badQuaternion = 0;
    for (const { value } of list) {
      const children = new Set(value.transforms.map((t) => t.child_frame_id));
      for (const link of links) if (!children.has(prefix + link)) missing.add(prefix + link);
      for (const t of value.transforms) {
        const { x, y, z, w } = t.rotation;
        if (Math.abs(x * x + y * y + z * z + w * w - 1) > 1e-9) badQuaternion += 1;
      }
    }
    check(missing.size === 0, `${topic}: every URDF link in every message (missing ${[...missing].slice(0, 5)})`);
    check(badQuaternion === 0, `${topic}: unit quaternions (${badQuaternion} are not)`);
  }
  const truths = byTopic.get("walk/sim/ground_truth") ?? [];
  let worst = 0;
  for (const { message, value } of byTopic.get("walk/tf/ground_truth") ?? []) {
    const truth = nearestInTime(truths, message.logTime)?.value;
    for (const [f, link] of [[0, "r_foot"], [1, "l_foot"]]) {
      const pose = worldPose(value.transforms, link);
      const expected = truth?.foot_pose[f].position;
      if (pose === undefined || expected === undefined) { worst = Infinity; continue; }
      worst = Math.max(worst, Math.hypot(pose.p[0] - expected.x, pose.p[1] - expected.y, pose.p[2] - expected.z));
    }
  }
  check(worst < 0.02, `walk/tf/ground_truth: feet within 2 cm of the simulator's foot poses (worst ${(worst * 1000).toFixed(1)} mm)`);
}
