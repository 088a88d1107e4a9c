// Loads pages written by `cmdp view` from disk in Debian's Chromium (headless, software GL) and
// checks them as a user would see them: no console error; at fixed camera poses the fixture, the
// goal region and the states are drawn where they must be; the chosen rollout's trace grows to the
// slider's end with the body on it; a click on a state opens its panel with that state's value.
//   node viewer/test/view_test.mjs [--screenshots DIR] [--fps] PAGE.html...
// Exit status 1 with what failed. --fps prints frames per second of an orbiting camera instead of
// asserting anything about speed (bench/, docs/benchmarks.md).
import { chromium } from 'playwright-core';
import path from 'node:path';
import fs from 'node:fs';

const args = process.argv.slice(2);
let shots = null, fps = false;
const pages = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--screenshots') shots = args[++i];
  else if (args[i] === '--fps') fps = true;
  else pages.push(args[i]);
}
if (!pages.length) {
  console.error('usage: node view_test.mjs [--screenshots DIR] [--fps] PAGE.html...');
  process.exit(2);
}

const failures = [];
const check = (ok, what) => {
  if (!ok) failures.push(what);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
};

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-quic',
    '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
try {
  for (const file of pages) {
    const name = path.basename(file, '.html');
    const page = await browser.newPage({ viewport: { width: 1200, height: 800 } });
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push(`fetched ${r.url()}`); });
    await page.goto('file://' + path.resolve(file));
    await page.waitForFunction(() => window.cmdpView && window.cmdpView.ready, null, { timeout: 60000 });
    const info = await page.evaluate(() => ({ plans: cmdpView.plans, states: cmdpView.states, trials: cmdpView.trials }));
    console.log(`${name}: ${info.plans} plan(s), states ${info.states.join(' + ')}, ${info.trials} trials`);

    if (fps) {
      await page.evaluate(() => cmdpView.setView('iso'));
      const moving = await page.evaluate(() => cmdpView.measureFps(120));
      const all = await page.evaluate(() => cmdpView.measureFps(30, true));
      console.log(`${name}: ${moving.toFixed(1)} frames per second orbiting (120 frames, 1200 x 800, the moving camera's ` +
        `point budget); ${all.toFixed(1)} with every state drawn (30 frames)`);
      await page.close();
      continue;
    }

    for (let p = 0; p < info.plans; ++p) {
      const tag = `${name} plan ${p}`;
      // From above, every layer alone: drawn, and inside its viewport (not a stray pixel).
      await page.evaluate(() => cmdpView.setView('top'));
      const fixture = await page.evaluate((p) => cmdpView.probe('fixture', p), p);
      const goal = await page.evaluate((p) => cmdpView.probe('goal', p), p);
      const start = await page.evaluate((p) => cmdpView.probe('start', p), p);
      const states = await page.evaluate((p) => cmdpView.probe('states', p), p);
      check(fixture.count > 2000, `${tag}: the fixture is drawn from above (${fixture.count} pixels)`);
      check(goal.count > 20, `${tag}: the goal region is drawn (${goal.count} pixels)`);
      check(start.count > 200, `${tag}: the start region is drawn (${start.count} pixels)`);
      // The goal is where the task is done: across the screen within the fixture's extent (SE2's
      // pivot box may stand above the surface: up the screen from above).
      check(goal.box[0] >= fixture.box[0] && goal.box[2] <= fixture.box[2],
        `${tag}: the goal region lies across the fixture (x ${goal.box[0]}-${goal.box[2]} in ${fixture.box[0]}-${fixture.box[2]})`);
      check(states.count > Math.min(200, info.states[p]), `${tag}: the states are drawn (${states.count} pixels)`);
      const wide = 1200 / info.plans;
      check(fixture.box[2] - fixture.box[0] > wide / 4, `${tag}: the camera frames the fixture (box ${fixture.box.join(', ')})`);

      // The chosen rollout: at the slider's end its trace is longer than at its start.
      if (info.trials > 0) {
        await page.evaluate(() => cmdpView.setView('iso'));
        await page.evaluate(() => cmdpView.setTrial(0));
        const atStart = await page.evaluate((p) => cmdpView.probe('trace', p), p);
        const end = await page.evaluate(() => cmdpView.steps());
        await page.evaluate((k) => cmdpView.setStep(k), end);
        const atEnd = await page.evaluate((p) => cmdpView.probe('trace', p), p);
        const body = await page.evaluate((p) => cmdpView.probe('body', p), p);
        check(end > 0 && atEnd.count > atStart.count + 10,
          `${tag}: trial 0's trace grows to the slider's end (${atStart.count} -> ${atEnd.count} pixels over ${end} steps)`);
        check(body.count > 50, `${tag}: the body is drawn on the trace (${body.count} pixels)`);
      }

      // A click on a state shows its panel: the state nearest the click, its value.
      await page.evaluate(() => cmdpView.setView('top'));
      const target = await page.evaluate((p) => {
        const n = cmdpView.states[p];
        for (let k = 0; k < 200; ++k) {
          const i = Math.floor((k * 7919 + 13) % n);
          const at = cmdpView.screenOf(p, i);
          if (!at.behind && at.x > 350 && at.x < window.innerWidth - 350 && at.y > 150 && at.y < window.innerHeight - 80)
            return { i, ...at };
        }
        return null;
      }, p);
      check(target !== null, `${tag}: a state is on screen to click`);
      if (target) {
        await page.mouse.click(target.x, target.y);
        const picked = await page.evaluate(() => cmdpView.picked());
        const text = await page.evaluate(() => cmdpView.panelText());
        const at = await page.evaluate(({ p, s }) => cmdpView.screenOf(p, s), { p, s: picked.state });
        const value = await page.evaluate(({ p, s }) => cmdpView.value(p, s), { p, s: picked.state });
        check(picked.plan === p && picked.state >= 0 && Math.hypot(at.x - target.x, at.y - target.y) < 2,
          `${tag}: the click picks the state under it (asked ${target.i}, picked ${picked.state})`);
        check(text.includes(`state ${picked.state}\n`) && text.includes(`value ${value.toFixed(6)}`) && text.includes('action: '),
          `${tag}: the panel shows the state, its value and its action`);
        if (shots) {
          fs.mkdirSync(shots, { recursive: true });
          await page.screenshot({ path: path.join(shots, `${name}-${p}-picked.png`) });
        }
        await page.mouse.click(5, 795);  // off every state: the panel closes
      }
    }
    // Every control as a user works it: each toggle off and on, each view, the last trial, play.
    for (const box of await page.$$('#controls input[type=checkbox]')) { await box.click(); await box.click(); }
    for (const button of await page.$$('#controls button')) await button.click();
    if (info.trials > 0) {
      const options = await page.$$eval('#trial option', (o) => o.map((x) => x.value));
      await page.selectOption('#trial', options[options.length - 1]);
      const before = await page.textContent('#step-label');
      await page.click('#play');
      await page.waitForTimeout(700);
      const during = await page.textContent('#step-label');
      await page.click('#play');
      check(before !== during, `${name}: play moves the slider (${before} -> ${during})`);
    }
    if (shots) {
      await page.evaluate(() => { cmdpView.setView('iso'); cmdpView.setTrial(0); cmdpView.setStep(cmdpView.steps()); });
      await page.screenshot({ path: path.join(shots, `${name}.png`) });
    }
    check(errors.length === 0, `${name}: no console error or request off the page${errors.length ? ': ' + errors.join('; ') : ''}`);
    await page.close();
  }
} finally {
  await browser.close();
}
if (failures.length) {
  console.error(`${failures.length} check(s) failed`);
  process.exit(1);
}
