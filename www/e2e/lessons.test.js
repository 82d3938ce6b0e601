// The lessons: each of the report's experiments opens in one click, sets up its scene, and
// shows the report's value beside the computed one with a verdict. Expected values here come
// from independent computations in the test (eq. 1 by hand, distances from the readouts), and
// the verdicts are checked against those numbers, not against copies of the page's text.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, numbersIn, Lab } from './harness.js';
import { LENGTHS, tip } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const INDEX = LENGTHS.index;
const LIMIT = -2 * Math.PI / 3; // θP and θD of the free finger: [−2π/3, 0]

/** The distance of the tip from M: it depends on θP and θD only (θM turns the whole finger). */
const radius = (p, d) => Math.hypot(INDEX[0] + INDEX[1] * Math.cos(p) + INDEX[2] * Math.cos(p + d), INDEX[1] * Math.sin(p) + INDEX[2] * Math.sin(p + d));

/** The least of f over [a, b]: a scan of 300 steps, then golden-section search about the best. */
function least(f, a, b) {
  const n = 300;
  let [best, low] = [a, f(a)];
  for (let i = 1; i <= n; i++) { const x = a + ((b - a) * i) / n; const v = f(x); if (v < low) [best, low] = [x, v]; }
  let [lo, hi] = [Math.max(a, best - (b - a) / n), Math.min(b, best + (b - a) / n)];
  const g = (Math.sqrt(5) - 1) / 2;
  for (let i = 0; i < 100; i++) { const [c, d] = [hi - g * (hi - lo), lo + g * (hi - lo)]; if (f(c) < f(d)) hi = d; else lo = c; }
  return f((lo + hi) / 2);
}

/** The inner radius of the free index finger (θP, θD each in [−2π/3, 0]) and of the coupled one (θD = 2/3 θP). */
const R_MIN_FREE = least((p) => least((d) => radius(p, d), LIMIT, 0), LIMIT, 0);
const R_MIN_COUPLED = least((p) => radius(p, (2 / 3) * p), LIMIT, 0);

const LESSONS = ['fk', 'wall', 'reach', 'coupled', 'run1', 'run2', 'sliding'];
const claim = (page, id, part) => page.textContent(`[data-testid="claim-${id}"] [data-testid="claim-${part}"]`);

async function open(lab, name) {
  await lab.click(`lesson-${name}`);
  await lab.page.waitForSelector('[data-testid="lesson-card"]');
  assert.equal(await lab.page.getAttribute(`[data-testid="lesson-${name}"]`, 'aria-pressed'), 'true');
}

test('every lesson opens a card with its claims, each with the report\'s value, the computed one and a verdict', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  const seen = new Set();
  for (const name of LESSONS) {
    await open(lab, name);
    const items = await page.$$eval('[data-testid="lesson-card"] [data-testid^="claim-"]:is(li)', (els) => els.map((el) => ({
      id: el.dataset.testid,
      report: el.querySelector('[data-testid="claim-report"]').textContent,
      exact: el.querySelector('[data-testid="claim-exact"]').textContent,
      verdict: el.querySelector('[data-testid="claim-verdict"]').textContent,
    })));
    assert.ok(items.length >= 1, `${name}: no claims`);
    for (const it of items) {
      assert.ok(!seen.has(it.id), `${it.id} shown by two lessons`);
      seen.add(it.id);
      assert.ok(it.report.length > 0 && it.exact.length > 0, JSON.stringify(it));
      assert.match(it.verdict, /^(right|right up to rounding|wrong|right only under fewer limits)$/);
    }
    const sentences = (await page.textContent('.lesson-text')).split(/[.:;]\s/).length;
    assert.ok(sentences >= 2, `${name}: the explanation is a single sentence`);
  }
  assert.equal(seen.size, 17, `all 17 claims of the report, each once: ${[...seen].join(', ')}`);
  await lab.click('lesson-close');
  assert.equal(await page.$('[data-testid="lesson-card"]'), null);
  assert.deepEqual(problems, []);
});

test('forward kinematics: the start pose of run (1), its tip as eq. (1) gives it by hand', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.setInput('scrubber', 3);
  await open(lab, 'fk');
  // The report's start: the straight finger at θM = −30°.
  const [x, y] = tip([-Math.PI / 6, 0, 0], INDEX);
  const [tx, ty] = await lab.tip();
  assert.ok(Math.abs(tx - x) < 5e-4 && Math.abs(ty - y) < 5e-4, `tip ${tx}, ${ty} vs eq. (1) ${x}, ${y}`);
  assert.match(await lab.iteration(), /iteration 0 of 5/);
  // The report prints (67.54, −39): the exact 67.5500 rounds to 67.55, hence "up to rounding".
  assert.match(await claim(page, 'fk.start_tip', 'report'), /67\.54/);
  assert.equal(await claim(page, 'fk.start_tip', 'verdict'), 'right up to rounding');
  assert.equal(await claim(page, 'fk.transform_rotation', 'verdict'), 'wrong');
  assert.deepEqual(problems, []);
});

test('the workspace lesson shows the pose at the true inner radius, nearer to M than the report\'s 21.47 mm', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await open(lab, 'reach');
  assert.equal(await page.isChecked('[data-testid="workspace-toggle"]'), true);
  assert.equal(await page.inputValue('[data-testid="model-select"]'), 'free');
  // The tip is at the inner radius computed here, and so is the card's r_min.
  const [tx, ty] = await lab.tip();
  const r = Math.hypot(tx, ty);
  assert.ok(Math.abs(r - R_MIN_FREE) < 2e-3, `the tip is ${r} mm from M; the inner radius is ${R_MIN_FREE}`);
  const exact = await claim(page, 'workspace.r_min', 'exact');
  const shown = Number(exact.match(/r_min = ([\d.]+)/)[1]);
  assert.ok(Math.abs(shown - R_MIN_FREE) < 2e-3, `the card says r_min = ${shown}; the inner radius is ${R_MIN_FREE}`);
  assert.ok(R_MIN_FREE < 21.47 - 1, `r_min = ${R_MIN_FREE}`);
  assert.equal(await claim(page, 'workspace.r_min', 'verdict'), 'wrong');
  await screenshot(page, 'lesson-workspace');
  assert.deepEqual(problems, []);
});

test('run (2): from (−π/6, −π/4) to (7, −6) the joints end at their lower limits after 10 000 iterations', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await open(lab, 'run2');
  assert.match(await lab.status(), /^not found after 10 000 iterations/);
  const [tx, ty] = await numbersIn(page, 'target');
  assert.deepEqual([tx, ty], [7, -6]);
  // The target is 9.2 mm from M, inside the smallest distance the coupled finger's tip can have
  // (computed here), so no pose reaches it: the tip shown ends on or beyond that radius, at
  // least the difference away from the target.
  assert.ok(Math.hypot(tx, ty) < R_MIN_COUPLED - 5, `|target| ${Math.hypot(tx, ty)} vs r_min ${R_MIN_COUPLED}`);
  await lab.showLast();
  const [ex, ey] = await lab.tip();
  assert.ok(Math.hypot(ex, ey) >= R_MIN_COUPLED - 1e-3, `the tip is ${Math.hypot(ex, ey)} mm from M, inside r_min ${R_MIN_COUPLED}`);
  assert.ok(Math.hypot(ex - tx, ey - ty) >= R_MIN_COUPLED - Math.hypot(tx, ty) - 1e-3, `the tip ${ex}, ${ey} is nearer the target than any pose can be`);
  const [θM, θP] = await numbersIn(page, 'angles');
  assert.ok(Math.abs(θM + 60) < 0.05 && Math.abs(θP + 120) < 0.05, `angles ${θM}, ${θP}`);
  // The tip shown is those angles' forward kinematics (θD = 2/3 θP), to the readouts' rounding.
  const q = [θM, θP, (2 / 3) * θP].map((a) => (a * Math.PI) / 180);
  const [x, y] = tip(q, INDEX);
  assert.ok(Math.hypot(x - ex, y - ey) < 0.05, `tip ${ex}, ${ey} vs the angles' ${x}, ${y}`);
  assert.equal(await claim(page, 'ik.run_2', 'verdict'), 'right');
  assert.deepEqual(problems, []);
});

test('the wall sequence lesson zooms onto the iterate farthest from the wall line', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await open(lab, 'sliding');
  const [xMin, xMax, yMin, yMax] = (await page.getAttribute('[data-testid="canvas"]', 'data-viewport')).split(',').map(Number);
  assert.ok(xMax - xMin < 1, `the view is ${xMax - xMin} mm wide`);
  const [tx, ty] = await lab.tip();
  assert.ok(ty > -18 + 0.01, `the shown tip is ${ty + 18} mm above the wall`);
  assert.ok(tx > xMin && tx < xMax && ty > yMin && ty < yMax, 'the shown tip is in view');
  // The card's departure is this tip's height above the wall.
  const exact = await claim(page, 'ik.run_3_illusion', 'exact');
  const departure = Number(exact.match(/largest departure from the wall is ([\d.]+) mm/)[1]);
  assert.ok(Math.abs(departure - (ty + 18)) < 1e-3, `card ${departure}, tip ${ty + 18}`);
  await screenshot(page, 'lesson-wall-sequence');
  assert.deepEqual(problems, []);
});
