// cmdp's plan viewer: the page `cmdp view` writes (docs/viewer.md). One or more plans side by side,
// one camera for all (orbit, zoom, pan); layers to show or hide; a state's action, value and
// outcomes on click; the rollouts animated with a time slider, one trial number for every plan
// (the same seeded start and noise in each). window.cmdpView is the page's API for its tests.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { decodePlan, describeState, valueRange, viridis } from './plan_data.js';
import { PlanScene, kColors } from './plan_scene.js';

const css = `
body { margin: 0; overflow: hidden; font: 13px system-ui, sans-serif; color: #222; }
#view { position: fixed; inset: 0; }
.panel { position: fixed; background: rgba(255,255,255,0.92); border: 1px solid #ccc; border-radius: 6px; padding: 8px 10px; }
#controls { left: 8px; top: 8px; max-width: 330px; }
#controls h1 { font-size: 14px; margin: 0 0 4px; }
#controls .plan { margin: 2px 0; color: #444; }
#controls label { display: inline-block; margin-right: 8px; white-space: nowrap; }
#controls button, #player button { margin: 2px 2px 2px 0; }
#state { right: 8px; top: 8px; width: 330px; max-height: 70vh; overflow: auto; display: none; white-space: pre-wrap; font-family: ui-monospace, monospace; font-size: 12px; }
#player { left: 8px; right: 8px; bottom: 8px; display: flex; gap: 8px; align-items: center; }
#player input[type=range] { flex: 1; }
.caption { position: fixed; bottom: 64px; font-weight: 600; color: #333; pointer-events: none; }
.swatch { display: inline-block; width: 18px; height: 4px; vertical-align: middle; margin-right: 4px; }
`;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'style') e.style.cssText = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

const hex = (c) => '#' + new THREE.Color(c).getHexString();

// The colour bar of plan `s`'s values (viridis, low to high) with the goal's colour beside it.
function legend(s) {
  const bar = el('canvas', { width: 160, height: 10, style: 'vertical-align: middle; border: 1px solid #999' });
  const g = bar.getContext('2d');
  for (let x = 0; x < 160; ++x) {
    g.fillStyle = '#' + viridis(x / 159).getHexString(THREE.SRGBColorSpace);
    g.fillRect(x, 0, 1, 10);
  }
  return el('div', {},
    el('div', {}, `value ${s.vmin.toFixed(3)} `, bar, ` ${s.vmax.toFixed(3)}`),
    el('div', {},
      el('span', { class: 'swatch', style: `background: ${hex(kColors.goal)}` }), 'goal states / region  ',
      el('span', { class: 'swatch', style: `background: ${hex(kColors.start)}` }), 'start region'),
    el('div', {},
      el('span', { class: 'swatch', style: `background: ${hex(kColors.success)}` }), 'reached  ',
      el('span', { class: 'swatch', style: `background: ${hex(kColors.failure)}` }), 'failed  ',
      el('span', { class: 'swatch', style: `background: ${hex(kColors.trace)}` }), 'chosen trial  ',
      el('span', { class: 'swatch', style: `background: ${hex(kColors.option)}` }), 'option'));
}

function main() {
  const data = JSON.parse(document.getElementById('cmdp-data').textContent);
  document.head.append(el('style', {}, css));
  document.title = data.title;
  const decoded = data.plans.map(decodePlan);
  const ranges = decoded.map(valueRange);
  const range = [Math.min(...ranges.map((r) => r[0])), Math.max(...ranges.map((r) => r[1]))];
  const plans = decoded.map((d) => new PlanScene(d, range));

  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setScissorTest(true);
  const canvas = renderer.domElement;
  const view = el('div', { id: 'view' }, canvas);
  document.body.append(view);

  // One camera for every plan: z up, framed on the union of the plans' fixtures and regions.
  const box = plans.reduce((b, s) => b.union(s.box), new THREE.Box3());
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(1e-9, box.getSize(new THREE.Vector3()).length() / 2);
  const camera = new THREE.PerspectiveCamera(40, 1, radius / 100, radius * 100);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, canvas);
  const presets = {
    iso: [1.1, -1.9, 1.3],
    top: [0, -0.0001, 2.8],
    front: [0, -2.8, 0],
    side: [2.8, 0, 0],
  };
  // The camera on the preset's direction, as far as the whole box needs in the narrower of the
  // viewport's two fields of view.
  const setView = (name) => {
    const dir = new THREE.Vector3(...(presets[name] || presets.iso)).normalize();
    const aspect = (view.clientWidth / plans.length) / Math.max(1, view.clientHeight);
    const half = THREE.MathUtils.degToRad(camera.fov / 2);
    const narrow = Math.min(half, Math.atan(Math.tan(half) * aspect));
    camera.position.copy(centre).addScaledVector(dir, 1.08 * radius / Math.sin(narrow));
    controls.target.copy(centre);
    controls.update();
    requestRender();
  };
  for (const s of plans) if (s.se2) presets.iso = [0.6, -1.6, 2.0];

  // The page's panels.
  const captions = plans.map((s) => el('div', { class: 'caption' }, s.d.label));
  for (const c of captions) document.body.append(c);
  const toggles = { fixture: true, regions: true, states: true, options: plans.every((s) => s.d.options.length / 2 <= 2000), rollouts: true, body: true };
  const controlsPanel = el('div', { id: 'controls', class: 'panel' }, el('h1', {}, data.title));
  for (const s of plans) {
    const e = s.d.evaluation;
    const ev = e && e.trials ? `; rollouts ${e.successes}/${e.trials} reached (95% ${(100 * e.lo).toFixed(1)}-${(100 * e.hi).toFixed(1)}%)` : '';
    controlsPanel.append(el('div', { class: 'plan' }, `${s.d.label}${ev}`));
  }
  const toggleRow = el('div');
  for (const name of Object.keys(toggles)) {
    const box = el('input', { type: 'checkbox', id: `show-${name}` });
    box.checked = toggles[name];
    box.addEventListener('change', () => { toggles[name] = box.checked; applyToggles(); });
    toggleRow.append(el('label', {}, box, ` ${name}`));
  }
  const seeThrough = el('input', { type: 'checkbox', id: 'see-through' });
  seeThrough.addEventListener('change', () => applyToggles());
  toggleRow.append(el('label', {}, seeThrough, ' see-through fixture'));
  controlsPanel.append(toggleRow);
  const viewRow = el('div', {}, 'view: ');
  for (const name of Object.keys(presets)) viewRow.append(el('button', { onclick: () => setView(name) }, name));
  controlsPanel.append(viewRow, legend(plans[0]));
  document.body.append(controlsPanel);

  const statePanel = el('div', { id: 'state', class: 'panel' });
  document.body.append(statePanel);

  const trials = Math.max(0, ...plans.map((s) => s.d.rollouts.length));
  const trialSelect = el('select', { id: 'trial' });
  for (let k = 0; k < trials; ++k) {
    const marks = plans.map((s) => {
      const r = s.d.rollouts[k];
      return r ? (r.success ? `reached in ${r.steps}` : `failed (${r.steps})`) : '-';
    });
    trialSelect.append(el('option', { value: k }, `trial ${plans[0].d.rollouts[k]?.trial ?? k}: ${marks.join(' | ')}`));
  }
  const slider = el('input', { type: 'range', id: 'step', min: 0, max: 0, value: 0 });
  const stepLabel = el('span', { id: 'step-label' }, 'step 0');
  const play = el('button', { id: 'play' }, 'play');
  const player = el('div', { id: 'player', class: 'panel' }, 'rollout ', trialSelect, play, slider, stepLabel);
  if (trials > 0) document.body.append(player);

  let trial = 0, step = 0, playing = null, picked = { plan: -1, state: -1 };
  const steps = () => Math.max(0, ...plans.map((s) => (s.paths[trial] ? s.paths[trial].n - 1 : 0)));
  const showStep = () => {
    slider.max = steps();
    step = Math.min(step, steps());
    slider.value = step;
    stepLabel.textContent = `step ${step} of ${steps()}`;
    for (const s of plans) s.showStep(trial, step);
    applyToggles();
  };
  trialSelect.addEventListener('change', () => { trial = Number(trialSelect.value); step = 0; showStep(); });
  slider.addEventListener('input', () => { step = Number(slider.value); showStep(); });
  play.addEventListener('click', () => {
    const stop = () => { clearInterval(playing); playing = null; play.textContent = 'play'; setMoving(false); };
    if (playing) { stop(); return; }
    if (step >= steps()) step = 0;
    play.textContent = 'pause';
    setMoving(true);
    playing = setInterval(() => {
      if (step >= steps()) { stop(); return; }
      ++step;
      showStep();
    }, 120);
  });

  function applyToggles() {
    for (const s of plans) {
      for (const [name, on] of Object.entries(toggles)) {
        if (name === 'body') { s.body.visible = on && !!s.d.rollouts[trial]; s.trace.visible = on; }
        else if (name === 'regions') s.layers.goal.visible = s.layers.start.visible = on;
        else s.layers[name].visible = on;
      }
      s.layers.fixture.traverse((o) => {
        if (o.isMesh) { o.material.transparent = seeThrough.checked; o.material.opacity = seeThrough.checked ? 0.3 : 1; o.material.depthWrite = !seeThrough.checked; }
      });
    }
    requestRender();
  }

  // Viewports: the plans side by side, left to right.
  const viewport = (i) => {
    const w = canvas.clientWidth / plans.length;
    return { x: i * w, y: 0, w, h: canvas.clientHeight };
  };
  function render() {
    const W = view.clientWidth, H = view.clientHeight;
    if (canvas.width !== W || canvas.height !== H) renderer.setSize(W, H, true);
    plans.forEach((s, i) => {
      const v = viewport(i);
      camera.aspect = v.w / v.h;
      camera.updateProjectionMatrix();
      renderer.setViewport(v.x, v.y, v.w, v.h);
      renderer.setScissor(v.x, v.y, v.w, v.h);
      renderer.render(s.scene, camera);
      captions[i].style.left = `${v.x + v.w / 2 - captions[i].clientWidth / 2}px`;
      captions[i].style.display = plans.length > 1 ? 'block' : 'none';
    });
  }
  let pending = false;
  function requestRender() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; render(); });
  }
  // While the camera moves or a rollout plays: the point budget (PlanScene.setMoving); all states
  // once it rests.
  let moving = false;
  const setMoving = (on) => {
    if (on === moving) return;
    moving = on;
    for (const s of plans) s.setMoving(on);
    renderer.setPixelRatio(on ? 0.5 : 1);  // and half the resolution: software GL pays per pixel too
    requestRender();
  };
  controls.addEventListener('start', () => setMoving(true));
  controls.addEventListener('end', () => setMoving(!!playing));
  controls.addEventListener('change', requestRender);
  window.addEventListener('resize', requestRender);

  // The state nearest the pointer on screen (within 10 px), in the viewport under it.
  const screenOf = (planIndex, state) => {
    const s = plans[planIndex], v = viewport(planIndex);
    camera.aspect = v.w / v.h;
    camera.updateProjectionMatrix();
    const p = new THREE.Vector3().fromArray(s.stateXyz, 3 * state).project(camera);
    const r = canvas.getBoundingClientRect();
    return { x: r.left + v.x + (p.x + 1) / 2 * v.w, y: r.top + (1 - p.y) / 2 * v.h, behind: p.z > 1 };
  };
  function pick(clientX, clientY) {
    const r = canvas.getBoundingClientRect();
    const planIndex = Math.min(plans.length - 1, Math.floor((clientX - r.left) / (canvas.clientWidth / plans.length)));
    const s = plans[planIndex], v = viewport(planIndex);
    if (!s.layers.states.visible) return { plan: planIndex, state: -1 };
    camera.aspect = v.w / v.h;
    camera.updateProjectionMatrix();
    const m = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    const e = m.elements, xyz = s.stateXyz;
    let best = -1, bestD = 100, bestDepth = Infinity;
    for (let i = 0; i < s.d.count; ++i) {
      const x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
      const w = e[3] * x + e[7] * y + e[11] * z + e[15];
      if (w <= 0) continue;
      const sx = r.left + v.x + ((e[0] * x + e[4] * y + e[8] * z + e[12]) / w + 1) / 2 * v.w;
      const sy = r.top + (1 - (e[1] * x + e[5] * y + e[9] * z + e[13]) / w) / 2 * v.h;
      const d2 = (sx - clientX) ** 2 + (sy - clientY) ** 2;
      if (d2 < bestD || (d2 === bestD && w < bestDepth)) { best = i; bestD = d2; bestDepth = w; }
    }
    return { plan: planIndex, state: best };
  }
  function select(planIndex, state) {
    picked = { plan: planIndex, state };
    plans.forEach((s, i) => s.showPicked(-1, []));
    if (state < 0) { statePanel.style.display = 'none'; requestRender(); return; }
    const s = plans[planIndex];
    const info = describeState(s.d, state);
    s.showPicked(state, info.outcomes);
    const units = s.d.units ? ` (${s.d.units})` : '';
    const lines = [
      `${s.d.label}`,
      `state ${state}`,
      `pose${units}: ${info.coords}`,
      `value ${info.value.toFixed(6)}`,
      `action: ${info.action}`,
      `outcomes (${info.outcomes.length}):`,
      ...info.outcomes.slice(0, 12).map((o) => `  -> state ${o.next}  p ${o.prob.toFixed(3)}  steps ${o.tau.toFixed(1)}`),
    ];
    if (info.outcomes.length > 12) lines.push(`  ... ${info.outcomes.length - 12} more`);
    statePanel.textContent = lines.join('\n');
    statePanel.style.display = 'block';
    requestRender();
  }
  let down = null;
  canvas.addEventListener('pointerdown', (ev) => { down = [ev.clientX, ev.clientY]; });
  canvas.addEventListener('pointerup', (ev) => {
    if (!down || Math.hypot(ev.clientX - down[0], ev.clientY - down[1]) > 4) return;
    const p = pick(ev.clientX, ev.clientY);
    select(p.plan, p.state);
  });

  // For the tests (tests/viewer): the camera presets, where a state is on screen, a layer rendered
  // alone and its pixels counted, the frame rate of an orbiting camera.
  window.cmdpView = {
    plans: plans.length,
    states: plans.map((s) => s.d.count),
    trials,
    setView: (name) => { setView(name); render(); },
    screenOf,
    setTrial: (k) => { trial = k; trialSelect.value = k; step = 0; showStep(); render(); },
    setStep: (k) => { step = k; showStep(); render(); },
    steps,
    picked: () => picked,
    panelText: () => statePanel.style.display === 'none' ? '' : statePanel.textContent,
    value: (planIndex, state) => plans[planIndex].d.value[state],
    // Pixels of plan `planIndex`'s viewport that differ from the background when only `layer` is
    // drawn: {count, box: [x0, y0, x1, y1] in canvas pixels from the top left}. Redraws as shown after.
    probe(layer, planIndex = 0) {
      const s = plans[planIndex];
      const saved = Object.fromEntries(Object.entries(s.layers).map(([k, g]) => [k, g.visible]));
      for (const [k, g] of Object.entries(s.layers)) g.visible = k === layer;
      render();
      const gl = renderer.getContext(), v = viewport(planIndex);
      const w = Math.floor(v.w), h = Math.floor(v.h), x0 = Math.floor(v.x);
      const px = new Uint8Array(w * h * 4);
      gl.readPixels(x0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      for (const [k, g] of Object.entries(s.layers)) g.visible = saved[k];
      render();
      let count = 0, bx0 = Infinity, by0 = Infinity, bx1 = -1, by1 = -1;
      for (let y = 0; y < h; ++y) for (let x = 0; x < w; ++x) {
        const o = 4 * (y * w + x);
        if (px[o] > 245 && px[o + 1] > 245 && px[o + 2] > 245) continue;
        ++count;
        const top = h - 1 - y;
        bx0 = Math.min(bx0, x); bx1 = Math.max(bx1, x); by0 = Math.min(by0, top); by1 = Math.max(by1, top);
      }
      return { count, box: [bx0, by0, bx1, by1] };
    },
    // Frames per second over `frames` frames, the camera turning about the target meanwhile (as a
    // drag turns it: the point budget unless `all`).
    measureFps(frames = 120, all = false) {
      if (!all) setMoving(true);
      return new Promise((resolve) => {
        let k = 0, t0 = 0;
        const offset = camera.position.clone().sub(controls.target);
        const frame = (t) => {
          if (k === 10) t0 = t;
          if (k === frames + 10) { setMoving(false); resolve(1000 * frames / (t - t0)); return; }
          offset.applyAxisAngle(camera.up, 0.01);
          camera.position.copy(controls.target).add(offset);
          camera.lookAt(controls.target);
          render();
          renderer.getContext().finish();
          ++k;
          requestAnimationFrame(frame);
        };
        requestAnimationFrame(frame);
      });
    },
    ready: false,
  };

  setView('iso');
  showStep();
  render();
  window.cmdpView.ready = true;
}

try {
  main();
} catch (e) {
  document.body.textContent = `cmdp view: this page could not be shown: ${e.message}`;
  throw e;
}
