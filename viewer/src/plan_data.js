// The page's data as `cmdp view` writes it (docs/viewer.md): JSON with the large arrays as base64
// little-endian typed arrays, every length in the scene's units. This file turns it into typed
// arrays and poses into positions and rotations; it knows nothing of three.js's scene graph.
import * as THREE from 'three';

const kTypes = { f32: Float32Array, u32: Uint32Array, i32: Int32Array, i8: Int8Array };

// {type: 'f32', b64: '...'} -> Float32Array (etc.).
export function decodeArray(field) {
  if (!field) return null;
  const bytes = Uint8Array.from(atob(field.b64), (c) => c.charCodeAt(0));
  const Type = kTypes[field.type];
  if (!Type) throw new Error(`unknown array type '${field.type}'`);
  return new Type(bytes.buffer, 0, bytes.byteLength / Type.BYTES_PER_ELEMENT);
}

// The plan's arrays decoded once; the JSON's small fields as they are.
export function decodePlan(p) {
  const d = {
    label: p.label,
    space: p.space,
    axes: p.axes,
    twistAxes: p.twist_axes,
    units: p.units,
    scene: p.scene,
    info: p.info,
    evaluation: p.evaluation,
    dim: p.states.dim,
    count: p.states.count,
    pose: decodeArray(p.states.pose),
    value: decodeArray(p.states.value),
    goal: decodeArray(p.states.goal),
    action: decodeArray(p.policy.action),
    first: decodeArray(p.policy.first),
    next: decodeArray(p.policy.next),
    prob: decodeArray(p.policy.prob),
    tau: decodeArray(p.policy.tau),
    actions: p.actions,
    optionTarget: decodeArray(p.option_target),
    options: decodeArray(p.options),
    rollouts: p.rollouts.map((r) => ({ ...r, path: decodeArray(r.path) })),
  };
  return d;
}

// The pivot's position of pose `i` in a flat array of `dim`-coordinate poses. SE2 poses lie in the
// plane at height `z`.
export function position(poses, dim, i, z, out = new THREE.Vector3()) {
  const o = i * dim;
  if (dim === 3) return out.set(poses[o], poses[o + 1], z);
  return out.set(poses[o], poses[o + 1], poses[o + 2]);
}

// The rotation of pose `i`: SE2's theta about z; SE3's rotation vector (axis times angle).
export function rotation(poses, dim, i, out = new THREE.Quaternion()) {
  const o = i * dim;
  if (dim === 3) return out.setFromAxisAngle(new THREE.Vector3(0, 0, 1), poses[o + 2]);
  const r = new THREE.Vector3(poses[o + 3], poses[o + 4], poses[o + 5]);
  const angle = r.length();
  if (angle < 1e-12) return out.identity();
  return out.setFromAxisAngle(r.divideScalar(angle), angle);
}

// Viridis at t in [0, 1] (matplotlib's map, as the PNG pictures draw it), five-stop piecewise linear.
const kViridis = [
  [0.267, 0.005, 0.329],
  [0.229, 0.322, 0.546],
  [0.128, 0.567, 0.551],
  [0.369, 0.789, 0.383],
  [0.993, 0.906, 0.144],
];
export function viridis(t, out = new THREE.Color()) {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * (kViridis.length - 1);
  const i = Math.min(kViridis.length - 2, Math.floor(x));
  const f = x - i;
  const a = kViridis[i], b = kViridis[i + 1];
  return out.setRGB(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), THREE.SRGBColorSpace);
}

// The range of the non-goal states' values (what the colour map spans).
export function valueRange(d) {
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < d.count; ++i) {
    if (d.goal[i] >= 0) continue;
    lo = Math.min(lo, d.value[i]);
    hi = Math.max(hi, d.value[i]);
  }
  if (!(lo <= hi)) return [0, 1];
  if (hi - lo < 1e-12) return [lo, lo + 1e-12];
  return [lo, hi];
}

export const kNoAction = 2147483647;  // policy.action of a goal state or one without rows

// What state i's policy does, in words, and its outcomes (next state, probability, steps), most
// likely first.
export function describeState(d, i) {
  const o = i * d.dim;
  const coords = d.axes.map((name, k) => `${name} ${d.pose[o + k].toFixed(4)}`).join(', ');
  const a = d.action[i];
  let action;
  if (d.goal[i] >= 0) action = `goal state (${d.scene.goals[d.goal[i]]?.name ?? 'goal'}): absorbing`;
  else if (a === kNoAction) action = 'no action (no rows)';
  else if (a >= 0) action = `primitive ${a}: (${d.actions[a].map((c) => c.toFixed(3)).join(', ')})`;
  else action = `feedback option to state ${d.optionTarget[-a - 1]}`;
  const outcomes = [];
  for (let k = d.first[i]; k < d.first[i + 1]; ++k) outcomes.push({ next: d.next[k], prob: d.prob[k], tau: d.tau[k] });
  outcomes.sort((x, y) => y.prob - x.prob);
  return { index: i, coords, value: d.value[i], action, outcomes };
}
