// "Show this" on every claim of every lesson: the button sets the claim's scene and the canvas
// draws its construction in the palette's construction colour. Each construction's key points
// are checked at their pixels through the canvas's data-viewport, at places computed here
// (eq. 1 written out, the report's printed numbers, the workspace's inner radius by a scan), not
// read from the page; and a card whose scene changes says so and restores it in one click.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, Lab, pageHadItsChance } from './harness.js';
import { LENGTHS, joints, canvasPixelsAt } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const [L1, L2, L3] = LENGTHS.index;
const H = -18;
/** src/scene/palette.rs DEFAULT.construction. */
const GREEN = [20, 90, 20];
const isGreen = (p) => Math.hypot(p[0] - GREEN[0], p[1] - GREEN[1], p[2] - GREEN[2]) < 45;
const LESSONS = ['fk', 'wall', 'reach', 'coupled', 'run1', 'run2', 'sliding'];

/** The inner radius of the free index finger: |E| least over θP, θD ∈ [−2π/3, 0] (θM turns the
 * whole finger), by a 400 × 400 scan refined by golden sections. */
function rMin() {
  const r = (p, d) => Math.hypot(L1 + L2 * Math.cos(p) + L3 * Math.cos(p + d), L2 * Math.sin(p) + L3 * Math.sin(p + d));
  const lo = -2 * Math.PI / 3;
  let best = Infinity;
  for (let i = 0; i <= 400; i++) for (let j = 0; j <= 400; j++) best = Math.min(best, r(lo * i / 400, lo * j / 400));
  return best;
}
const R_MIN = rMin();

/** How many of `points` (mm) have a pixel of the construction's colour within `r` device px. */
async function greenAt(page, points, r = 2) {
  const got = await page.evaluate(canvasPixelsAt, { points, r });
  return got.map((g) => g.pixels !== null && g.pixels.some(isGreen));
}

/** Millimetres per CSS pixel on the canvas, vertically (from its data-viewport). */
const mmPerCssPx = (page) => page.evaluate(() => {
  const c = document.querySelector('[data-testid="canvas"]');
  const [, , y0, y1, , , , height] = c.dataset.viewport.split(',').map(Number);
  return ((y1 - y0) / height) * (c.width / c.clientWidth);
});

const onCircle = (r, angles) => angles.map((a) => [r * Math.cos(a), r * Math.sin(a)]);
const EIGHT = [...Array(8).keys()].map((k) => (k * Math.PI) / 4 + 0.2);
const startTip = [78 * Math.cos(Math.PI / 6), -78 * Math.sin(Math.PI / 6)];

/** What each claim's construction must show: points (mm) that must have the colour near them
 * (`rings`: a point's disc, every pixel of the 5 × 5 about it; a line of 2.5 px cannot fill
 * that; `lines`: within 2 px, on a line), and `none` points that must not. */
async function expected(page, id) {
  const k = await mmPerCssPx(page);
  // A range's end tick, between the wall line and its bar (bars 48 + 34·row CSS px below the
  // wall: row 0 the exact range, row 1 the report's), clear of the labels beside the bars.
  const tick = (x, row = 1) => [x, H - (row === 0 ? 40 : 65) * k];
  const d0 = joints([-Math.PI / 6, 0, 0], LENGTHS.index)[2];
  const q = [0.3, -0.8, -0.6];
  const jq = joints(q, LENGTHS.index);
  switch (id) {
    case 'fk.start_tip': case 'ik.run_1': return { rings: [startTip] };
    case 'fk.start_error': {
      const t = 0.6;
      return { rings: [startTip], lines: [[startTip[0] + t * (12 - startTip[0]), startTip[1] + t * (H - startTip[1])]] };
    }
    case 'fk.transform_rotation': return { lines: [[jq[2][0] + 10 * Math.cos(-0.55), jq[2][1] + 10 * Math.sin(-0.55)]] };
    case 'fk.transform_tip': return { rings: [jq[3]] };
    case 'coupled.dip_range': {
      const a = -Math.PI / 6 - Math.PI / 9; // a quarter into θD ∈ [−4π/9, 0] from the intermediate phalanx
      return { lines: [[d0[0] + L3 * Math.cos(a), d0[1] + L3 * Math.sin(a)]] };
    }
    case 'wall.a': return { rings: [[L1 + L2 * Math.sqrt(1 - ((H + L3) / L2) ** 2), H]] };
    // Case (b) under all limits: D = (x, h + L₃) at |MD| between θP = −2π/3 and θP = 0.
    case 'wall.b.positive': {
      const c = H + L3;
      const lo = Math.sqrt(L1 * L1 + L2 * L2 - L1 * L2 - c * c);
      const hi = Math.sqrt((L1 + L2) ** 2 - c * c);
      return { lines: [tick(34.48), tick(62.16), tick(lo, 0), tick(hi, 0)] };
    }
    case 'wall.b.negative': return { lines: [tick(-62.16), tick(-34.48)] };
    case 'wall.c.far': return { lines: [tick(48.37), tick(73.49)] };
    case 'wall.c.near': return { lines: [tick(6.11), tick(31.23)] };
    // The report's circle is dashed: where the 8 angles fall on its dashes moves with the scale, at least 4.
    case 'workspace.r_min': return { circles: [[R_MIN, 5], [Math.sqrt(461.16), 4]], none: onCircle(R_MIN / 2, EIGHT) };
    case 'workspace.r_max': return { circles: [[78, 4]], none: onCircle(50, EIGHT) };
    case 'workspace.x_max': return { rings: [[78, 0]] };
    case 'workspace.y_min': return { rings: [joints([-Math.PI / 3, -Math.PI / 6, 0], LENGTHS.index)[3]] };
    case 'ik.run_2': return { rings: [[7, -6], joints([-Math.PI / 3, -2 * Math.PI / 3, -4 * Math.PI / 9], LENGTHS.index)[3]] };
    case 'ik.run_3_illusion': {
      // The iterate the lesson zooms onto is off the wall (figure 27): the offset runs from the
      // wall line up (or down) to its tip, at the tip's x.
      const tip = [Number(await page.textContent('[data-testid="tip-x"]')), Number(await page.textContent('[data-testid="tip-y"]'))];
      assert.ok(Math.abs(tip[1] - H) > 0.01, `the shown iterate is ${tip[1] - H} mm off the wall`);
      return { lines: [[tip[0], (tip[1] + 2 * H) / 3]] };
    }
    default: throw new Error(`no expectation for ${id}`);
  }
}

async function pressed(page, id) {
  const frame = await page.getAttribute('[data-testid="canvas"]', 'data-frame');
  await page.click(`[data-testid="claim-${id}"] [data-testid="show-claim"]`);
  await page.waitForFunction((f) => document.querySelector('[data-testid="canvas"]').dataset.frame !== f, frame);
  await pageHadItsChance(page);
  assert.equal(await page.getAttribute(`[data-testid="claim-${id}"] [data-testid="show-claim"]`, 'aria-pressed'), 'true');
}

async function check(page, id) {
  const want = await expected(page, id);
  const fails = [];
  const discs = await page.evaluate(canvasPixelsAt, { points: want.rings ?? [], r: 2 });
  for (const [i, d] of discs.entries()) {
    if (d.pixels === null || !d.pixels.every(isGreen)) fails.push(`no disc at ${JSON.stringify(want.rings[i])}`);
  }
  for (const [i, ok] of (await greenAt(page, want.lines ?? [], 2)).entries()) if (!ok) fails.push(`line at ${JSON.stringify(want.lines[i])}`);
  for (const [r, atLeast] of want.circles ?? []) {
    const hits = (await greenAt(page, onCircle(r, EIGHT), 1)).filter(Boolean).length;
    if (hits < atLeast) fails.push(`circle r = ${r.toFixed(3)}: ${hits} of 8 angles`);
  }
  const inside = (await greenAt(page, want.none ?? [], 1)).filter(Boolean).length;
  if (inside > 0) fails.push(`${inside} points inside the circle have its colour`);
  return fails;
}

test('every "show this" of every lesson draws its construction at the claim\'s key points', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  const seen = [];
  const fails = [];
  for (const name of LESSONS) {
    await lab.click(`lesson-${name}`);
    await page.waitForSelector('[data-testid="lesson-card"]');
    const ids = await page.$$eval('[data-testid="lesson-card"] li[data-testid^="claim-"]', (els) => els.map((e) => e.dataset.testid.slice(6)));
    for (const id of ids) {
      assert.ok(await page.$(`[data-testid="claim-${id}"] [data-testid="show-claim"]`), `${id} has a "show this" button`);
      await pressed(page, id);
      seen.push(id);
      for (const f of await check(page, id)) fails.push(`${id}: ${f}`);
    }
  }
  assert.equal(seen.length, 17, `the report's 17 claims: ${seen.join(', ')}`);
  assert.deepEqual(fails, []);
  assert.deepEqual(problems, []);
});

test('show this is one undoable step; a changed limit makes the card stale, one click restores it', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.click('lesson-reach');
  await pressed(page, 'workspace.r_min');
  assert.deepEqual(await check(page, 'workspace.r_min'), []);
  assert.equal(await page.$('[data-testid="lesson-stale"]'), null, 'fresh: no stale note');
  await screenshot(page, 'showclaim-r-min');
  // Undo takes the construction away with its step; redo brings it back.
  await page.keyboard.press('Control+z');
  await page.waitForFunction(() => document.querySelector('[data-testid="show-claim"][aria-pressed="true"]') === null);
  await page.keyboard.press('Control+Shift+z');
  await page.waitForSelector('[data-testid="claim-workspace.r_min"] [data-testid="show-claim"][aria-pressed="true"]');
  // A changed PIP limit: the card says it describes another scene and names the limit.
  await lab.setInput('limit-pip-min', '-90');
  await page.waitForSelector('[data-testid="lesson-stale"]');
  const note = await page.textContent('[data-testid="lesson-stale"]');
  assert.match(note, /describes the report's scene, not this one: PIP min −90° \(the report's −120°\)/);
  await pageHadItsChance(page);
  const hits = (await greenAt(page, onCircle(R_MIN, EIGHT), 1)).filter(Boolean).length;
  assert.equal(hits, 0, 'the construction of the report\'s scene is gone from the changed one');
  await lab.click('lesson-restore');
  await page.waitForFunction(() => document.querySelector('[data-testid="lesson-stale"]') === null);
  assert.equal(await page.inputValue('[data-testid="limit-pip-min"]'), '-120');
  assert.deepEqual(problems, []);
});
