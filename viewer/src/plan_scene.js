// One plan's three.js scene: the fixture and the body (SE2 polygons extruded, SE3 convex hulls),
// the goal and start regions, the states as one Points cloud coloured by value, the feedback
// options and the rollouts as line sets, the body along the chosen rollout, and the picked state.
// Each is a named group (PlanScene.layers) so that the page can hide it and the tests can render it
// alone.
import * as THREE from 'three';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';
import { position, rotation, viridis } from './plan_data.js';

export const kMovingPoints = 2000;    // states drawn while the camera moves
export const kMovingRollouts = 40;   // rollouts drawn while the camera moves

export const kColors = {
  background: 0xffffff,
  fixture: 0x8c939b,
  body: 0xf28e2b,
  goal: 0xd62728,
  start: 0x1f77b4,
  success: 0x2ca02c,
  failure: 0xd62728,
  trace: 0xff00ff,
  option: 0x6baed6,
  picked: 0x111111,
};

// The shapes of a part: SE3 solids as the convex hulls of their points, SE2 polygons extruded from
// z = 0 to `thickness`.
function partGeometries(shapes, se2, thickness) {
  return shapes.map((flat) => {
    if (se2) {
      const shape = new THREE.Shape();
      for (let k = 0; k < flat.length; k += 2) {
        if (k === 0) shape.moveTo(flat[0], flat[1]);
        else shape.lineTo(flat[k], flat[k + 1]);
      }
      return new THREE.ExtrudeGeometry(shape, { depth: thickness, bevelEnabled: false });
    }
    const points = [];
    for (let k = 0; k < flat.length; k += 3) points.push(new THREE.Vector3(flat[k], flat[k + 1], flat[k + 2]));
    return new ConvexGeometry(points);
  });
}

function partGroup(geometries, color, opacity) {
  const group = new THREE.Group();
  const material = new THREE.MeshLambertMaterial({ color, transparent: opacity < 1, opacity, side: THREE.DoubleSide });
  const edges = new THREE.LineBasicMaterial({ color: new THREE.Color(color).multiplyScalar(0.55) });
  for (const g of geometries) {
    group.add(new THREE.Mesh(g, material));
    group.add(new THREE.LineSegments(new THREE.EdgesGeometry(g, 20), edges));
  }
  return group;
}

// A region's position box (SE2: x-y, from the floor to the parts' thickness).
function regionBox(region, se2, thickness, color, fill) {
  const lo = region.lo, hi = region.hi;
  const z0 = se2 ? 0 : lo[2], z1 = se2 ? thickness : hi[2];
  const size = new THREE.Vector3(hi[0] - lo[0], hi[1] - lo[1], z1 - z0);
  const centre = new THREE.Vector3((hi[0] + lo[0]) / 2, (hi[1] + lo[1]) / 2, (z0 + z1) / 2);
  const box = new THREE.BoxGeometry(Math.max(size.x, 1e-9), Math.max(size.y, 1e-9), Math.max(size.z, 1e-9));
  const group = new THREE.Group();
  const lines = new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color }));
  lines.position.copy(centre);
  group.add(lines);
  if (fill > 0) {
    const mesh = new THREE.Mesh(box, new THREE.MeshBasicMaterial({ color, transparent: true, opacity: fill, depthWrite: false }));
    mesh.position.copy(centre);
    group.add(mesh);
  }
  return group;
}

export class PlanScene {
  // `range`: the values the colour map spans, [lo, hi] (one for every plan on the page).
  constructor(d, range) {
    this.d = d;
    this.se2 = d.space === 'se2';
    const s = d.scene;
    this.thickness = this.se2 ? s.thickness : 0;
    this.z = this.thickness * 1.01;  // SE2 poses' points and traces: just above the parts' top faces
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(kColors.background);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.4, -0.7, 1.0);
    this.scene.add(sun);

    this.layers = {};
    const layer = (name) => {
      const g = new THREE.Group();
      g.name = name;
      this.layers[name] = g;
      this.scene.add(g);
      return g;
    };
    layer('fixture').add(partGroup(partGeometries(s.obstacles, this.se2, this.thickness), kColors.fixture, 1));
    const goals = layer('goal');
    for (const goal of s.goals) goals.add(regionBox(goal, this.se2, this.thickness, kColors.goal, 0.18));
    layer('start').add(regionBox(s.start, this.se2, this.thickness, kColors.start, 0));
    this.bodyGeometries = partGeometries(s.body, this.se2, this.thickness);
    [this.vmin, this.vmax] = range;
    this.buildStates(layer('states'));
    this.buildOptions(layer('options'));
    this.buildRollouts(layer('rollouts'));
    this.trace = layer('trace');
    this.body = layer('body');
    this.bodyPart = partGroup(this.bodyGeometries, kColors.body, 1);
    this.body.add(this.bodyPart);
    this.picked = layer('picked');
    this.box = new THREE.Box3().setFromObject(this.layers.fixture);
    this.box.union(new THREE.Box3().setFromObject(this.layers.goal));
    this.box.union(new THREE.Box3().setFromObject(this.layers.start));
  }

  buildStates(group) {
    const d = this.d;
    const xyz = new Float32Array(d.count * 3);
    const rgb = new Float32Array(d.count * 3);
    const p = new THREE.Vector3(), c = new THREE.Color();
    const goal = new THREE.Color(kColors.goal);
    for (let i = 0; i < d.count; ++i) {
      position(d.pose, d.dim, i, this.z, p).toArray(xyz, 3 * i);
      (d.goal[i] >= 0 ? goal : viridis((d.value[i] - this.vmin) / (this.vmax - this.vmin), c)).toArray(rgb, 3 * i);
    }
    this.stateXyz = xyz;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    g.setAttribute('color', new THREE.BufferAttribute(rgb, 3));
    const material = new THREE.PointsMaterial({ size: 4, sizeAttenuation: false, vertexColors: true });
    this.points = new THREE.Points(g, material);
    // While the camera moves, a point budget: every k-th state only (the same arrays, an index),
    // since software GL pays per point (docs/viewer.md); all of them once it rests.
    const every = Math.max(1, Math.ceil(d.count / kMovingPoints));
    const some = new THREE.BufferGeometry();
    some.setAttribute('position', g.getAttribute('position'));
    some.setAttribute('color', g.getAttribute('color'));
    const index = new Uint32Array(Math.ceil(d.count / every));
    for (let k = 0; k < index.length; ++k) index[k] = k * every;
    some.setIndex(new THREE.BufferAttribute(index, 1));
    this.somePoints = new THREE.Points(some, material);
    this.somePoints.visible = false;
    group.add(this.points, this.somePoints);
  }

  // All the states and rollouts, or the moving camera's budget of them.
  setMoving(moving) {
    this.points.visible = !moving;
    this.somePoints.visible = moving;
    this.rolloutLines.geometry.setDrawRange(0, moving ? this.movingVertices : Infinity);
  }

  buildOptions(group) {
    const o = this.d.options;
    const xyz = new Float32Array(o.length * 3);
    for (let k = 0; k < o.length; ++k) new THREE.Vector3().fromArray(this.stateXyz, 3 * o[k]).toArray(xyz, 3 * k);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(xyz, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: kColors.option, transparent: true, opacity: 0.6 })));
  }

  // Every rollout in one line set (one draw call: software GL pays per call), coloured by outcome.
  buildRollouts(group) {
    const d = this.d;
    const p = new THREE.Vector3();
    const segments = [], colours = [];
    const ok = new THREE.Color(kColors.success), failed = new THREE.Color(kColors.failure);
    this.movingVertices = Infinity;  // the first kMovingRollouts rollouts' vertices
    this.paths = d.rollouts.map((r, k) => {
      if (k === kMovingRollouts) this.movingVertices = segments.length / 3;
      const n = r.path.length / d.dim;
      const xyz = new Float32Array(n * 3);
      for (let i = 0; i < n; ++i) position(r.path, d.dim, i, this.z, p).toArray(xyz, 3 * i);
      const c = r.success ? ok : failed;
      for (let i = 0; i + 1 < n; ++i) {
        segments.push(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], xyz[3 * i + 3], xyz[3 * i + 4], xyz[3 * i + 5]);
        colours.push(c.r, c.g, c.b, c.r, c.g, c.b);
      }
      return { xyz, n };
    });
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(segments), 3));
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(colours), 3));
    this.rolloutLines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.45 }));
    group.add(this.rolloutLines);
  }

  // The body at step `step` of rollout `k`, and that rollout's trace up to it (empty if no rollouts).
  showStep(k, step) {
    this.trace.clear();
    const r = this.d.rollouts[k];
    this.body.visible = !!r;
    if (!r) return;
    const n = this.paths[k].n;
    const i = Math.max(0, Math.min(n - 1, step));
    position(r.path, this.d.dim, i, 0, this.bodyPart.position);
    rotation(r.path, this.d.dim, i, this.bodyPart.quaternion);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(this.paths[k].xyz.slice(0, 3 * (i + 1)), 3));
    this.trace.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: kColors.trace })));
    const tip = new THREE.BufferGeometry();
    tip.setAttribute('position', new THREE.BufferAttribute(this.paths[k].xyz.slice(3 * i, 3 * (i + 1)), 3));
    this.trace.add(new THREE.Points(tip, new THREE.PointsMaterial({ color: kColors.trace, size: 9, sizeAttenuation: false })));
  }

  // State i picked: a ring on it, the body there (translucent) and lines to its outcomes.
  showPicked(i, outcomes) {
    this.picked.clear();
    if (i < 0) return;
    const at = new THREE.Vector3().fromArray(this.stateXyz, 3 * i);
    const ghost = partGroup(this.bodyGeometries, kColors.body, 0.35);
    position(this.d.pose, this.d.dim, i, 0, ghost.position);
    rotation(this.d.pose, this.d.dim, i, ghost.quaternion);
    this.picked.add(ghost);
    const xyz = [];
    for (const o of outcomes) xyz.push(...at.toArray(), ...new THREE.Vector3().fromArray(this.stateXyz, 3 * o.next).toArray());
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(xyz), 3));
    this.picked.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: kColors.picked })));
    const dot = new THREE.BufferGeometry();
    dot.setAttribute('position', new THREE.BufferAttribute(new Float32Array(at.toArray()), 3));
    this.picked.add(new THREE.Points(dot, new THREE.PointsMaterial({ color: kColors.picked, size: 12, sizeAttenuation: false })));
  }
}
