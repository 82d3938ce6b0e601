// The joint-space panel (issue 17): during the report's run (2) its iterates end pinned in the
// corner (θM, θP) = (−60°, −120°) of the limit box; the box's corners are where the panel's
// data-viewport puts them; the path follows the scrubber; pressing and hovering in the panel pose
// the finger at the angles under the pointer; and the page still keeps its canvas, status and
// playback row in view with the panel open. Chromium only.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, shownAngles, Lab, pageHadItsChance } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

// The report's joint limits of the index finger (deg): θM ∈ [−π/3, π/3], θP ∈ [−2π/3, 0].
const M = [-60, 60];
const P = [-120, 0];
const CORNER = [M[0], P[0]];
// The default palette's colours the panel draws with (src/scene/palette.rs, DEFAULT): the box in
// the joints' ink, the iterates in the tip path's orange, the pose shown in the middle phalanx's.
const INK = [0, 0, 0];
const PATH = [230, 159, 0];
const POSE = [213, 94, 0];
const near = (c, want, tol = 40) => Math.hypot(c[0] - want[0], c[1] - want[1], c[2] - want[2]) <= tol;

/** In the page: the panel's device pixels of points in degrees, from its data-viewport, and the
 * colours of the (2r+1)² pixels around each. */
function panelPixels({ points, r }) {
  const c = document.querySelector('[data-testid="joint-space"]');
  const [x0, x1, y0, y1, left, top, width, height] = c.dataset.viewport.split(',').map(Number);
  const ctx = c.getContext('2d');
  return points.map(([a, b]) => {
    const px = Math.round(left + ((a - x0) / (x1 - x0)) * width);
    const py = Math.round(top + ((y1 - b) / (y1 - y0)) * height);
    const data = ctx.getImageData(px - r, py - r, 2 * r + 1, 2 * r + 1).data;
    const pixels = [];
    for (let i = 0; i < data.length; i += 4) pixels.push([data[i], data[i + 1], data[i + 2]]);
    return { at: [px, py], pixels };
  });
}

/** In the page: the client point (CSS px) of a point in degrees on the panel, and the degrees
 * that point maps back to (through the same data-viewport, from the CSS px actually used). */
function panelPoint([a, b]) {
  const c = document.querySelector('[data-testid="joint-space"]');
  c.scrollIntoView({ block: 'nearest' });
  const [x0, x1, y0, y1, left, top, width, height] = c.dataset.viewport.split(',').map(Number);
  const dpr = c.width / c.clientWidth;
  const r = c.getBoundingClientRect();
  const x = Math.round(r.left + c.clientLeft + (left + ((a - x0) / (x1 - x0)) * width) / dpr);
  const y = Math.round(r.top + c.clientTop + (top + ((y1 - b) / (y1 - y0)) * height) / dpr);
  const ox = (x - r.left - c.clientLeft) * dpr;
  const oy = (y - r.top - c.clientTop) * dpr;
  return { x, y, deg: [x0 + ((ox - left) / width) * (x1 - x0), y1 - ((oy - top) / height) * (y1 - y0)] };
}

async function openRunTwo(size = { width: 1280, height: 800 }) {
  const opened = await openPage(browser, server.url, size);
  const lab = new Lab(opened.page);
  await lab.click('lesson-run2');
  await opened.page.waitForSelector('[data-testid="lesson-card"]');
  await opened.page.waitForFunction(() => !document.querySelector('[data-testid="status"]').textContent.includes('solving'));
  await lab.showLast();
  await lab.click('joint-space-toggle');
  await opened.page.waitForSelector('[data-testid="joint-space"][data-viewport]');
  await pageHadItsChance(opened.page);
  return { ...opened, lab };
}

test('run (2): the iterates end pinned in the corner (−60°, −120°) of the drawn limit box', async () => {
  const { page, problems, lab } = await openRunTwo();
  // The box: its other three corners and a point a quarter along each edge are drawn in ink …
  // (the path runs along the bottom edge from θM = −20° to the corner, so none is taken there).
  const edges = [[M[0], P[1]], [M[1], P[1]], [M[1], P[0]], [30, P[0]], [M[1], -30], [M[1], -90], [M[0], -60]];
  for (const { at, pixels } of await page.evaluate(panelPixels, { points: edges, r: 3 })) {
    assert.ok(pixels.some((c) => near(c, INK, 60)), `no box line at pixel ${at}`);
  }
  // … and a little inside the box there is none.
  const inside = [[M[1] - 6, P[1] - 8], [M[0] + 6, P[0] + 8]];
  for (const { at, pixels } of await page.evaluate(panelPixels, { points: inside, r: 1 })) {
    assert.ok(!pixels.some((c) => near(c, INK, 60)), `a box line inside the box at pixel ${at}`);
  }
  // The last iterate: the path's orange at the corner, ringed by the pose shown.
  const [corner] = await page.evaluate(panelPixels, { points: [CORNER], r: 1 });
  assert.ok(corner.pixels.some((c) => near(c, PATH)), `the iterates do not end at the corner ${corner.at}: ${JSON.stringify(corner.pixels)}`);
  const [ring] = await page.evaluate(panelPixels, { points: [CORNER], r: 9 });
  assert.ok(ring.pixels.some((c) => near(c, POSE)), 'the pose shown is not ringed at the corner');
  // The scrubber at iteration 0: the path is that pass's pose only (the angles readout's), and
  // nothing is drawn at the corner yet.
  await lab.setInput('scrubber', 0);
  await pageHadItsChance(page);
  const [m0, p0] = (await shownAngles(page)).map((v) => (v * 180) / Math.PI);
  assert.ok(Math.hypot(m0 - CORNER[0], p0 - CORNER[1]) > 10, `iteration 0 at (${m0}, ${p0}) is already near the corner`);
  const [start, empty] = await page.evaluate(panelPixels, { points: [[m0, p0], CORNER], r: 1 });
  assert.ok(start.pixels.some((c) => near(c, PATH)), `iteration 0 is not drawn at its pose (${m0}, ${p0})`);
  assert.ok(!empty.pixels.some((c) => near(c, PATH)), 'iteration 0 shows the corner already');
  assert.match(await page.textContent('[data-testid="joint-space-legend"]'), /singular \(det J = 0\): θP = 0\.0°/);
  await screenshot(page, 'joint-space-run2');
  assert.deepEqual(problems, []);
});

test('pressing, then hovering, in the panel poses the finger at the angles under the pointer', async () => {
  const { page, problems } = await openRunTwo();
  const check = async (point, what) => {
    const [m, p, d] = await shownAngles(page);
    const want = point.deg.map((v) => (v * Math.PI) / 180);
    assert.ok(Math.abs(m - want[0]) < 2e-6 && Math.abs(p - want[1]) < 2e-6, `${what}: angles ${m}, ${p}, not ${want}`);
    assert.ok(Math.abs(d - (2 / 3) * p) < 2e-6, `${what}: θD = ${d} is not (2/3)·θP`);
    const sliders = await page.$$eval('[data-testid^="angle-"]', (els) => els.map((e) => Number(e.value)));
    assert.ok(Math.abs(sliders[0] - point.deg[0]) <= 0.051 && Math.abs(sliders[1] - point.deg[1]) <= 0.051,
      `${what}: sliders ${sliders}, not ${point.deg}`);
  };
  const pressed = await page.evaluate(panelPoint, [20, -80]);
  await page.mouse.click(pressed.x, pressed.y);
  await pageHadItsChance(page);
  await check(pressed, 'a press');
  // Now posed (nothing solved): a hover follows the pointer.
  const hovered = await page.evaluate(panelPoint, [-40, -20]);
  await page.mouse.move(hovered.x, hovered.y, { steps: 4 });
  await pageHadItsChance(page);
  await check(hovered, 'a hover');
  // The hover after the press is a step of its own: one undo goes back to the pressed pose.
  await page.keyboard.press('Control+z');
  await pageHadItsChance(page);
  await check(pressed, 'undoing the hover');
  assert.deepEqual(problems, []);
});

for (const size of [{ width: 1280, height: 720 }, { width: 1366, height: 768 }, { width: 1920, height: 1080 }]) {
  test(`at ${size.width}×${size.height} with the panel open the canvas, status, playback row and panel are in view`, async () => {
    const { page, problems } = await openPage(browser, `${server.url}?jointspace=1`, size);
    await page.waitForSelector('[data-testid="joint-space"][data-viewport]');
    const boxes = await page.evaluate(() => Object.fromEntries(
      [['canvas', '[data-testid="canvas"]'], ['status', '[data-testid="status"]'], ['playback', '.playback'],
        ['panel', '[data-testid="joint-space"]']].map(([k, s]) => {
        const r = document.querySelector(s).getBoundingClientRect();
        return [k, { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width }];
      })));
    for (const [what, b] of Object.entries(boxes)) {
      assert.ok(b.left >= 0 && b.top >= 0 && b.right <= size.width && b.bottom <= size.height, `${what} out of view: ${JSON.stringify(b)}`);
    }
    assert.ok(boxes.panel.left >= boxes.canvas.right - 1, 'the panel stands beside the canvas');
    assert.ok(boxes.canvas.width >= 0.4 * size.width, `the canvas is ${boxes.canvas.width} px wide`);
    await screenshot(page, `joint-space-open-${size.width}x${size.height}`);
    assert.deepEqual(problems, []);
  });
}
