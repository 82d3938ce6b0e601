// Solving: long runs spread over animation frames and cancelled, the report's wall sequence in
// both modes, and the closed-form solver. The trace's tips are read from
// <script type="application/json" data-testid="trace-json">: {"length": n, "tips": [[x, y], …]}.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, pagePoint, numbersIn, pageHadItsChance, traceOf } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const status = (page) => page.textContent('[data-testid="status"]');
const passesIn = (text) => Number((text.match(/([\d ]+) of 1 000 000 000 passes/) ?? [, 'NaN'])[1].replace(/ /g, ''));

async function setNumber(page, testid, value) {
  await page.fill(`[data-testid="${testid}"]`, String(value));
  await page.press(`[data-testid="${testid}"]`, 'Tab');
}

async function pressAt(page, mm) {
  const p = await pagePoint(page, mm);
  await page.mouse.click(p.x, p.y);
}

/** Plays the trace at the fastest speed until the last iteration is shown. */
async function playToTheEnd(page) {
  await page.$eval('[data-testid="speed"]', (el) => {
    el.value = el.max; // the logarithmic slider's fastest, 200 iterations/s
    el.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.click('[data-testid="play"]');
  await page.waitForFunction(() => {
    const m = document.querySelector('[data-testid="iteration"]').textContent.match(/iteration (\d+) of (\d+)/);
    return m && m[1] === m[2] && document.querySelector('[data-testid="play"]').textContent.includes('play');
  }, null, { timeout: 20000 });
}

test('a run of 10⁹ passes is spread over frames: the page answers clicks and Cancel stops it', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await setNumber(page, 'max-iterations', 1000000000);
  assert.match(await status(page), /^converged after 5 iterations/, 'a short solve still ends at once');
  // (−30, −85) from the report's start: 90.1 mm from M, beyond the reach (78 mm); the loop
  // swings on without ever repeating a pass, so only the cap would end it. The link sets this
  // exact target (a click would land within a pixel of it, where some targets cycle).
  // The page's CPU at a third of its speed (Chromium's throttling): the run comes no nearer after
  // 10⁶ passes and stops by itself, about 2 s of frames at full speed; slowed, the clicks
  // below reliably land while it still runs.
  const cdp = await context.newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 3 });
  await page.goto(`${server.url}?iter=1000000000&target=-30,-85`);
  await page.waitForSelector('body[data-ready="true"]');
  const [tx, ty] = await numbersIn(page, 'target');
  assert.deepEqual([tx, ty], [-30, -85]);
  // (The link's target lies inside the object: the status also names the joints of the pose shown there.)
  assert.match(await status(page), /^solving… [\d ]+ of 1 000 000 000 passes(; .* inside the wall.*)?$/);
  const first = passesIn(await status(page));
  await page.waitForFunction((n) => {
    const m = document.querySelector('[data-testid="status"]').textContent.match(/([\d ]+) of 1 000 000 000/);
    return m && Number(m[1].replace(/ /g, '')) > n + 50000;
  }, first, { timeout: 10000 });
  // While it solves, a click waits about a frame before its handler runs (the event's creation
  // time to the handler's time, on the page's own clock): the median under 200 ms, none 500 ms
  // or more (a page frozen by the run would make them seconds; a loaded CI machine, ~300 ms).
  await page.evaluate(() => {
    window.clickDelays = [];
    document.addEventListener('click', (e) => window.clickDelays.push(performance.now() - e.timeStamp), true);
  });
  // Five clicks spread over the run: after each, the run goes on (its count grows) before the next.
  for (let i = 0; i < 5; i++) {
    const at = passesIn(await status(page));
    await page.click('[data-testid="step-back"]');
    await page.waitForFunction((n) => {
      const m = document.querySelector('[data-testid="status"]').textContent.match(/^solving… ([\d ]+) of 1 000 000 000/);
      return !m || Number(m[1].replace(/ /g, '')) > n;
    }, at, { timeout: 10000 });
  }
  const delays = await page.evaluate(() => window.clickDelays);
  assert.equal(delays.length, 5);
  const median = [...delays].sort((x, y) => x - y)[2];
  assert.ok(median < 200 && Math.max(...delays) < 500, `click delays ${delays.map((d) => d.toFixed(1)).join(', ')} ms`);
  console.log(`click delays while solving: ${delays.map((d) => d.toFixed(1)).join(', ')} ms`);
  // The page's own timers also keep running: a 0 ms timeout fires within 500 ms.
  const lag = await page.evaluate(() => new Promise((r) => { const t = performance.now(); setTimeout(() => r(performance.now() - t), 0); }));
  assert.ok(lag < 500, `timer lag ${lag} ms`);
  // Cancel: the solver itself stops after 10⁶ passes without getting nearer (about two seconds
  // of frames here), long before the cap; on a busy machine the clicks above can take that
  // long, and the run can even end while Cancel is being clicked, so the run is started again
  // if it has ended, and cancelled at once (three tries).
  let line = null;
  let before = 0;
  for (let attempt = 0; attempt < 3 && line === null; attempt++) {
    if (!(await page.$('[data-testid="cancel"]'))) {
      assert.match(await status(page), /^stopped after [\d ]+ iterations: no nearer for a long while/, 'a run that ended by itself says why');
      await page.goto(`${server.url}?iter=1000000000&target=-30,-85`);
      await page.waitForSelector('body[data-ready="true"]');
    }
    before = passesIn(await status(page));
    assert.ok(before < 1e9, `${before}`);
    try {
      await page.click('[data-testid="cancel"]', { timeout: 5000 });
      line = await status(page);
    } catch (error) {
      if (error.name !== 'TimeoutError') throw error;
    }
  }
  assert.ok(line !== null, 'Cancel was clicked while a run went on');
  const m = line.match(/^cancelled after ([\d ]+) of 1 000 000 000 passes — /);
  assert.ok(m, line);
  const done = Number(m[1].replace(/ /g, ''));
  assert.ok(done >= before && done < before + 2e6, `${done} after ${before}`);
  assert.equal(await page.$('[data-testid="cancel"]'), null, 'no Cancel without a run');
  // It stays cancelled: the count does not move any more, over ten frames (each of which would
  // have run another budget of passes).
  await pageHadItsChance(page, { frames: 10 });
  assert.equal(await status(page), line);
  // The pose kept is the run's last one, on its trace: the tip readout is that iterate's tip.
  const trace = await traceOf(page);
  assert.equal(trace.length, 11000, 'the first 10 000 and the last 1 000 passes');
  assert.match(await page.textContent('[data-testid="iteration"]'), /^iteration 10999 of 10999$/);
  const [ex, ey] = await numbersIn(page, 'tip');
  assert.ok(Number.isFinite(ex) && Number.isFinite(ey) && Math.hypot(ex - tx, ey - ty) > 1, `tip ${ex}, ${ey}: far from the unreachable target`);
  await screenshot(page, 'solving-cancelled');
  assert.deepEqual(problems, []);
  await context.close();
});

test('dragging to an unreachable target spreads its 10 000 passes over frames, then replays them', async () => {
  const { page, problems } = await openPage(browser, server.url);
  // The target goes below the wall line: the solid wall, which would stop it there, is turned off.
  await page.uncheck('[data-testid="solid-wall"]');
  // Near (−20, −84), 86 mm from M and out of reach, most targets make the report's solver swing
  // on to its cap without ever repeating a pass (others fall into a cycle, which ends the run at
  // once). The pointer lands on whole pixels: find, by clicks, a pixel whose target runs all
  // 10 000 passes, then drag there.
  const around = await pagePoint(page, [-20, -84]);
  let to = null;
  for (let i = 0; i < 25 && !to; i++) {
    const candidate = { x: Math.round(around.x) + (i % 5) - 2, y: Math.round(around.y) + Math.floor(i / 5) - 2 };
    await page.mouse.click(candidate.x, candidate.y);
    await page.waitForFunction(() => !document.querySelector('[data-testid="status"]').textContent.startsWith('solving'), null, { timeout: 10000 });
    if ((await traceOf(page)).length === 10000) to = candidate;
  }
  assert.ok(to, 'a pixel near (−20, −84) whose target runs to the cap');
  // The same pixel of the canvas after the reset (the button may have scrolled the page).
  const origin = await pagePoint(page, [0, 0]);
  await page.click('[data-testid="reset-scene"]');
  await page.uncheck('[data-testid="solid-wall"]');
  const from = await pagePoint(page, [40, 10]);
  const shift = await pagePoint(page, [0, 0]);
  to = { x: to.x + shift.x - origin.x, y: to.y + shift.y - origin.y };
  // Every animation frame from here on: its time and the status line the frame found.
  await page.evaluate(() => {
    window.__frames = [];
    const sample = (t) => {
      window.__frames.push([t, document.querySelector('[data-testid="status"]').textContent]);
      if (!window.__stopFrames) requestAnimationFrame(sample);
    };
    requestAnimationFrame(sample);
  });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 4 });
  await page.waitForFunction(() => document.querySelector('[data-testid="status"]').textContent.startsWith('not found after 10 000 iterations'),
    null, { timeout: 10000 });
  const frames = await page.evaluate(() => { window.__stopFrames = true; return window.__frames; });
  // The last run (each move of the drag starts one, and some end at once): the frames that saw
  // it solving, the status counting up its passes. While the pointer is held a frame computes at
  // most 1 000 passes, so its 10 000 passes took at least ten frames.
  const counted = (i) => Number((frames[i][1].match(/^solving… ([\d ]+) of 10 000 passes/) ?? [, 'NaN'])[1].replace(/ /g, ''));
  let last = frames.length - 1;
  while (last >= 0 && Number.isNaN(counted(last))) last -= 1;
  let first = last;
  while (first > 0 && counted(first - 1) < counted(first)) first -= 1;
  const run = frames.slice(first, last + 1).map((_, k) => counted(first + k));
  console.log(`the drag's last run, frame by frame: ${run.join(', ')} passes, then done`);
  // The first frame finds the move's own 1 000 passes done, each later one 1 000 more (2 000 if
  // the app's frame callback ran before this sampler's in one frame and after it in the next).
  assert.ok(run.length >= 8, `the run was seen solving in ${run.length} frames only: ${run.join(', ')}`);
  assert.ok(run.at(-1) >= 8000, `the last frame seen solving had done ${run.at(-1)} passes`);
  assert.ok(run[0] <= 2000 && run.every((n, k) => k === 0 || n - run[k - 1] <= 2000), `more than a frame's passes between two frames: ${run.join(', ')}`);
  // Responsive meanwhile: the frames kept coming, none more than 500 ms after the one before.
  const gaps = frames.slice(first, last + 1).map(([t], k, all) => (k === 0 ? 0 : t - all[k - 1][0]));
  assert.ok(Math.max(...gaps) < 500, `frame gaps while solving: ${gaps.map((g) => g.toFixed(0)).join(', ')} ms`);
  await page.mouse.up();
  // On release the iterations replay from the start.
  await page.waitForFunction(() => document.querySelector('[data-testid="play"]').textContent.includes('pause'), null, { timeout: 5000 });
  const [shown, total] = (await page.textContent('[data-testid="iteration"]')).match(/(\d+) of (\d+)/).slice(1).map(Number);
  assert.equal(total, 9999, 'the trace has all 10 000 passes (iterations 0 … 9 999)');
  assert.ok(shown < 1000, `replay starts near the first iteration, not at ${shown}`);
  assert.deepEqual(problems, []);
});

test('the wall sequence by waypoints: the iterates leave the wall by the measured amount', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await page.selectOption('[data-testid="finger-select"]', 'ring');
  await page.selectOption('[data-testid="wall-sequence-mode"]', 'waypoints');
  await page.click('[data-testid="wall-sequence"]');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index', 'switched to the report\'s scene');
  assert.equal(await page.inputValue('[data-testid="model-select"]'), 'coupled');
  const line = await status(page);
  const trace = await traceOf(page);
  assert.equal(trace.tips.length, trace.length);
  // The largest |y + 18| over every iterate, computed here from the tips.
  let worst = -1; let at = -1;
  trace.tips.forEach(([, y], i) => { const d = Math.abs(y + 18); if (d > worst) { worst = d; at = i; } });
  assert.ok(worst > 0.02, `departure ${worst}`);
  assert.ok(line.includes(`largest departure from the wall ${worst.toFixed(6)} mm at waypoint 0, iterate ${at}`), `${line} vs ${worst} at ${at}`);
  await playToTheEnd(page);
  const [x, y] = await numbersIn(page, 'tip');
  assert.equal(y, -18, `tip y ${y}`);
  assert.ok(Math.abs(x - 18) < 0.01, `tip x ${x}`);
  await screenshot(page, 'solving-wall-waypoints');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the wall sequence by Cartesian sliding stays on the wall', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await page.selectOption('[data-testid="wall-sequence-mode"]', 'cartesian');
  await page.click('[data-testid="wall-sequence"]');
  const line = await status(page);
  const trace = await traceOf(page);
  const worst = Math.max(...trace.tips.map(([, y]) => Math.abs(y + 18)));
  assert.ok(worst < 1e-9, `${worst}`);
  const m = line.match(/stays within (\S+) mm of the wall/);
  assert.ok(m, line);
  assert.ok(Math.abs(Number(m[1]) - worst) <= 0.051 * worst + 1e-300, `${m[1]} vs ${worst}`);
  // Steps of at most 0.1 mm along the wall, from x ≈ 12 to 18.
  const xs = trace.tips.map(([x]) => x);
  assert.ok(xs.slice(1).every((x, i) => x - xs[i] > 0 && x - xs[i] <= 0.1 + 1e-9));
  assert.ok(Math.abs(xs[0] - 12) < 0.01 && Math.abs(xs[xs.length - 1] - 18) < 1e-9);
  await playToTheEnd(page);
  const [x, y] = await numbersIn(page, 'tip');
  assert.deepEqual([x, y], [18, -18]);
  await screenshot(page, 'solving-wall-cartesian');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the closed form: the exact tip, or the reason there is none; not offered for the free finger', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  // Every exact pose, wall or not: the solid wall (which keeps only the clean ones) is turned off.
  await page.uncheck('[data-testid="solid-wall"]');
  await page.selectOption('[data-testid="solver-select"]', 'closed');
  assert.match(await status(page), /^closed form: the exact pose nearest the current one/);
  assert.equal((await traceOf(page)).length, 1);
  assert.deepEqual(await numbersIn(page, 'tip'), [12, -18]);
  // A press near the palm joint M: inside the inner radius, and the status says how far.
  await pressAt(page, [4, -2]);
  const [tx, ty] = await numbersIn(page, 'target');
  const line = await status(page);
  const m = line.match(/^closed form: no pose reaches the target — inside the inner radius: the target is ([\d.]+) mm from M/);
  assert.ok(m, line);
  assert.ok(Math.abs(Number(m[1]) - Math.hypot(tx, ty)) < 0.002, `${m[1]} vs |(${tx}, ${ty})|`);
  await screenshot(page, 'solving-closed-none');
  // Back to a reachable target: the exact tip again, to 0.001 mm in the readouts.
  await pressAt(page, [30, -40]);
  const [ux, uy] = await numbersIn(page, 'target');
  assert.deepEqual(await numbersIn(page, 'tip'), [ux, uy]);
  // The free model: the option is disabled, and says why.
  await page.selectOption('[data-testid="solver-select"]', 'report');
  await page.selectOption('[data-testid="model-select"]', 'free');
  const option = await page.$eval('[data-testid="solver-select"] option[value="closed"]', (o) => [o.disabled, o.title]);
  assert.equal(option[0], true);
  assert.match(option[1], /^the free finger needs a tip angle/);
  await screenshot(page, 'solving-closed-free');
  assert.deepEqual(problems, []);
  await context.close();
});

test('at phone size the runs row fits and the status line reads the sliding run', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 390, height: 844, deviceScaleFactor: 2 });
  await page.selectOption('[data-testid="wall-sequence-mode"]', 'cartesian');
  await page.click('[data-testid="wall-sequence"]');
  assert.match(await status(page), /^wall sequence, cartesian \(true sliding\): 62 steps of at most 0.1 mm; stays within \S+ mm of the wall\. Cleanly, the tip touches y = -18 mm only for x = 17\.68 to 75\.89 mm, so 5\.69 of the path's 6\.00 mm \(x = 12\.00 to 17\.68 mm\) is impossible without a joint inside the object; along the run D reaches \S+ mm inside the wall/);
  for (const id of ['wall-sequence-mode', 'wall-sequence']) {
    const box = await page.$eval(`[data-testid="${id}"]`, (el) => { const r = el.getBoundingClientRect(); return [r.left, r.right]; });
    assert.ok(box[0] >= 0 && box[1] <= 390, `${id} at ${box}`);
  }
  await screenshot(page, 'solving-phone');
  assert.deepEqual(problems, []);
  await context.close();
});
