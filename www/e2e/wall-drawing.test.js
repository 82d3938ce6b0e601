// The solid wall on the canvas: joints inside the wall drawn in the warning crimson with their
// depth (the pose shown, the ghosts, the joint sliders), the inside-wall readout and the words for
// screen readers, the two wall bars, the clean workspace overlay and the wall sequence's
// must-enter bracket. Expected values are computed here: forward kinematics written out below,
// the report's link lengths, pixels read through the canvas's data-viewport mapping.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, Lab, CVD, seenAs, deltaE, REPORT_RUN1, shownAngles, traceOf } from './harness.js';
import { joints as jointsOf, LENGTHS, LINK_COLOURS as PHALANGES, canvasPixelsAt } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

// The report's index finger: MP, PD, DE (mm) and the wall y = h.
const L = LENGTHS.index;
const H = -18;
// The canvas's colours for the solid wall (src/render/mod.rs) and the finger's (Okabe–Ito).
const INSIDE = [195, 0, 60];
const CLEAN = [105, 0, 255];
const TOUCH = [105, 0, 90];

/** M, P, D, E of the index finger at joint angles q (rad), by forward kinematics (geometry.js). */
const joints = (q) => jointsOf(q, L);

/** The RGB of the canvas pixels in a (2r+1)² window around a point in mm, moved by `dy` CSS px down. */
const windowAt = async (page, p, r = 0, dy = 0) => (await page.evaluate(canvasPixelsAt, { points: [p], r, dy }))[0].pixels;
const pixelAt = async (page, p, dy = 0) => (await windowAt(page, p, 0, dy))[0];
const near = (a, b, tol = 10) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

/** Records every text the finger canvas draws from now on, with its fill colour as [r, g, b]. */
async function recordText(page) {
  await page.evaluate(() => {
    const fill = CanvasRenderingContext2D.prototype.fillText;
    window.__texts = [];
    CanvasRenderingContext2D.prototype.fillText = function (text, ...rest) {
      // The finger canvas and its static layer (the grid, overlays, wall and legend, drawn off-screen).
      if (this.canvas.dataset.testid === 'canvas' || this.canvas.dataset.layer === 'static') {
        const s = String(this.fillStyle);
        const rgb = s.startsWith('#') ? [1, 3, 5].map((i) => parseInt(s.slice(i, i + 2), 16)) : (s.match(/[\d.]+/g) ?? []).slice(0, 3).map(Number);
        window.__texts.push({ text: String(text), rgb });
      }
      return fill.call(this, text, ...rest);
    };
  });
}
/** Forces a full redraw (a resize by a pixel, so the static layer is drawn again too) and returns
 * the texts the canvas drew in it. */
async function redrawnTexts(page) {
  await page.evaluate(() => { window.__texts = []; });
  const frame = await page.getAttribute('[data-testid="canvas"]', 'data-frame');
  const { width, height } = page.viewportSize();
  await page.setViewportSize({ width: width % 2 === 0 ? width - 1 : width + 1, height });
  await page.waitForFunction((f) => document.querySelector('[data-testid="canvas"]').dataset.frame !== f, frame);
  return page.evaluate(() => window.__texts);
}

test('run (1): the inside-wall readout, the description and the canvas name D, h − y_D deep, in crimson', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await recordText(page);
  const q = await shownAngles(page);
  assert.equal(q.length, 3);
  // The report's final joint variables of run (1), to the readout's 6 decimals.
  q.forEach((v, i) => assert.ok(Math.abs(v - REPORT_RUN1.end[i]) <= 5e-7 + 5e-8, `angle ${i}: ${v} rad vs the report's ${REPORT_RUN1.end[i]}`));
  const [M, P, D, E] = joints(q);
  // The angles are the trace's last pose: their tip is the trace's last tip.
  const { tips } = await traceOf(page);
  const last = tips[tips.length - 1];
  assert.ok(Math.hypot(E[0] - last[0], E[1] - last[1]) < 1e-4, `FK tip ${E} vs the trace's ${last}`);
  // y_D = L1 sin θM + L2 sin(θM + θP), about −24.1: D is about 6 mm inside; P and E are not.
  const depth = H - (L[0] * Math.sin(q[0]) + L[1] * Math.sin(q[0] + q[1]));
  assert.ok(Math.abs(depth - (H - D[1])) < 1e-12 && depth > 5.5 && depth < 6.5, `depth ${depth}`);
  assert.ok(P[1] > H && E[1] > H);
  const readout = (await page.textContent('[data-testid="inside-wall"]')).trim();
  const m = readout.match(/^D (\d+\.\d{3}) mm$/);
  assert.ok(m, `inside-wall readout "${readout}" names D alone with its depth`);
  assert.ok(Math.abs(Number(m[1]) - depth) <= 0.0006, `readout ${m[1]} mm vs h − y_D = ${depth}`);
  const described = await page.textContent('[data-testid="canvas-description"]');
  assert.ok(described.includes(`D is ${depth.toFixed(1)} mm inside the wall`), described);
  // The canvas: D's pixel is crimson; P's and M's are the black of a clean joint.
  assert.ok(near(await pixelAt(page, D), INSIDE), `D's pixel ${await pixelAt(page, D)}`);
  for (const [name, p] of [['P', P], ['M', M]]) {
    const c = await pixelAt(page, p);
    assert.ok(near(c, [0, 0, 0], 30) && !near(c, INSIDE, 60), `${name}'s pixel ${c}`);
  }
  // The depth label, in crimson.
  const texts = await redrawnTexts(page);
  const label = texts.find((t) => t.text === `D ${depth.toFixed(1)} mm inside`);
  assert.ok(label, `drawn: ${JSON.stringify(texts.map((t) => t.text))}`);
  assert.deepEqual(label.rgb, INSIDE);
  assert.ok(!texts.some((t) => /^[PE] .* inside$/.test(t.text)), 'no other joint is labelled inside');
  await screenshot(page, 'wall-run1');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the ghosts mark their joints inside the wall, and stepping back shows the start pose flagged', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  // Iteration 0 is the report's start: the straight finger at θM = −30°, θP = θD = 0.
  const start = joints([-Math.PI / 6, 0, 0]);
  const { tips } = await traceOf(page);
  assert.ok(Math.hypot(start[3][0] - tips[0][0], start[3][1] - tips[0][1]) < 1e-6, `start tip ${start[3]} vs ${tips[0]}`);
  const D0 = start[2];
  assert.ok(D0[1] < H - 10, `D at iteration 0 is ${H - D0[1]} mm inside`);
  // Shown: the last iteration; the ghost of iteration 0 has a crimson ring round its P (1.9 mm
  // in) and its E (21 mm in): crimson pixels 3 to 7 CSS px from the joint. (Its D lies under
  // the shown D's label.)
  const crimson = ([r, g, b]) => r > 150 && g < 80 && b > 30 && b < 130;
  const ringAround = async (p) => {
    const r = 8;
    const px = await windowAt(page, p, r);
    return px.filter((c, i) => {
      const d = Math.hypot((i % (2 * r + 1)) - r, Math.floor(i / (2 * r + 1)) - r);
      return d >= 3 && d <= 7 && crimson(c);
    }).length;
  };
  for (const [name, p] of [['P', start[1]], ['E', start[3]]]) {
    const n = await ringAround(p);
    assert.ok(n >= 12, `crimson pixels round the ghost's ${name}: ${n}`);
  }
  // Round the ghost's M (outside the wall): none.
  assert.equal(await ringAround([0, 0]), 0);
  // Step back to iteration 0: it is the pose shown, its D a crimson dot; its P (1.9 mm in) too.
  await lab.setInput('scrubber', 0);
  await page.waitForFunction(() => document.querySelector('[data-testid="iteration"]').textContent.startsWith('iteration 0 '));
  assert.ok(near(await pixelAt(page, D0), INSIDE), `D at iteration 0: ${await pixelAt(page, D0)}`);
  assert.ok(near(await pixelAt(page, start[1]), INSIDE), `P at iteration 0: ${await pixelAt(page, start[1])}`);
  const readout = await page.textContent('[data-testid="inside-wall"]');
  const want = [1, 2, 3].map((i) => `${'PDE'[i - 1]} ${(H - start[i][1]).toFixed(3)} mm`).join(', ');
  assert.equal(readout.trim(), want);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the joint sliders: a pose above the wall has no warning; the MCP bent down flags P, D and E', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.setInput('angle-0', 10);
  await lab.setInput('angle-1', -20);
  await page.waitForFunction(() => document.querySelector('[data-testid="inside-wall"]').textContent === '');
  const q = await shownAngles(page);
  const clean = joints(q);
  assert.ok(clean.every((p) => p[1] > H), `the pose ${q} is above the wall`);
  assert.ok((await page.textContent('[data-testid="canvas-description"]')).includes('No joint is inside the wall.'));
  for (const p of clean.slice(1, 3)) assert.ok(!near(await pixelAt(page, p), INSIDE, 60), `a clean joint is not crimson at ${p}`);
  // Bend the MCP to −60°: P = L1 (cos, sin)(−60°) is 16.5 mm inside, and all after it.
  await lab.setInput('angle-0', -60);
  await page.waitForFunction(() => document.querySelector('[data-testid="inside-wall"]').textContent.startsWith('P'));
  const bent = joints(await shownAngles(page));
  const want = [1, 2, 3].filter((i) => bent[i][1] < H).map((i) => `${'PDE'[i - 1]} ${(H - bent[i][1]).toFixed(3)} mm`).join(', ');
  assert.equal((await page.textContent('[data-testid="inside-wall"]')).trim(), want);
  assert.ok(want.startsWith('P 16.46'), want);
  for (const i of [1, 2, 3].filter((i) => bent[i][1] < H)) {
    assert.ok(near(await pixelAt(page, bent[i]), INSIDE), `${'PDE'[i - 1]} ${await pixelAt(page, bent[i])}`);
  }
  const described = await page.textContent('[data-testid="canvas-description"]');
  assert.ok(described.includes(`P is ${(H - bent[1][1]).toFixed(1)} mm inside the wall`), described);
  await screenshot(page, 'wall-sliders');
  assert.deepEqual(problems, []);
  await context.close();
});


test('two wall bars: plum where the tip touches, violet where it touches with no joint inside, each labelled', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await recordText(page);
  const described = await page.textContent('[data-testid="canvas-description"]');
  const plain = described.match(/the tip can touch it for x = (-?[\d.]+) to (-?[\d.]+) mm/).slice(1).map(Number);
  const clean = described.match(/With no joint inside the wall the tip can touch it for x = (-?[\d.]+) to (-?[\d.]+) mm/).slice(1).map(Number);
  // The report's coupled index: [7.81, 75.89] and [17.68, 75.89].
  assert.deepEqual(plain, [7.8, 75.9]);
  assert.deepEqual(clean, [17.7, 75.9]);
  // Along the wall: the plain bar (9 CSS px into the object) over the plain interval only, the
  // clean bar (on the line) over the clean interval only. (x = 12 to 16, under the tip, its target and its ellipse, is
  // skipped, and so is x = 40, where run (1)'s first step crosses the plain bar.)
  for (const x of [9, 48, 60, 72]) assert.ok(near(await pixelAt(page, [x, H], 9), TOUCH, 20), `plain bar at x = ${x}: ${await pixelAt(page, [x, H], 9)}`);
  for (const x of [20, 40, 60, 72]) assert.ok(near(await pixelAt(page, [x, H]), CLEAN, 20), `clean bar at x = ${x}: ${await pixelAt(page, [x, H])}`);
  for (const x of [2, 14, 16]) assert.ok(!near(await pixelAt(page, [x, H]), CLEAN, 60), `no clean bar at x = ${x}`);
  // (Beyond each end, inside the fit view: x = −37 to 83 mm at 1280×720.)
  for (const x of [-25, 3, 80]) {
    assert.ok(!near(await pixelAt(page, [x, H], 9), TOUCH, 40), `no plain bar at x = ${x}`);
    assert.ok(!near(await pixelAt(page, [x, H]), CLEAN, 60), `no clean bar at x = ${x}`);
  }
  // Labelled on the canvas, each in its bar's colour.
  const texts = await redrawnTexts(page);
  const drawn = (t) => texts.find((d) => d.text === t);
  assert.deepEqual(drawn('tip touches the wall')?.rgb, TOUCH);
  assert.deepEqual(drawn('touches with no joint inside')?.rgb, CLEAN);
  // The bars, the warning and the phalanges as drawn, as every viewer sees them: no two alike.
  const q = await shownAngles(page);
  const [, P, D, E] = joints(q);
  const mid = (a, b) => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  const drawnColours = {
    'plain bar': await pixelAt(page, [60, H], 9),
    'clean bar': await pixelAt(page, [60, H]),
    'warning': await pixelAt(page, D),
    'proximal': await pixelAt(page, mid([0, 0], P)),
    'intermediate': await pixelAt(page, mid(P, D)),
    'distal': await pixelAt(page, mid(D, E)),
  };
  assert.ok(near(drawnColours.proximal, PHALANGES[0]) && near(drawnColours.intermediate, PHALANGES[1]) && near(drawnColours.distal, PHALANGES[2]),
    JSON.stringify(drawnColours));
  const names = Object.keys(drawnColours);
  for (const [who, matrix] of [['normal', null], ...Object.entries(CVD)]) {
    for (const a of names.slice(0, 3)) {
      for (const b of names.filter((n) => n !== a)) {
        const d = deltaE(seenAs(drawnColours[a], matrix), seenAs(drawnColours[b], matrix));
        assert.ok(d >= 15, `${who}: the ${a} and the ${b} differ by ΔE ${d.toFixed(1)} only`);
      }
    }
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('the clean workspace is hatched violet where a clean pose reaches, and the legend names it', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await recordText(page);
  // Hatching: violet lines over the pale fills (blue well above green, red above green).
  const hatched = (px) => px.filter(([r, g, b]) => b - g > 45 && r > g).length;
  // (65, 10): in the clean workspace; (20, −50): reachable only inside the wall; (−30, 40): unreachable.
  // (src/scene/mod.rs's the_clean_overlay_is_the_clean_region_above_the_wall checks the three.)
  const inClean = hatched(await windowAt(page, [65, 10], 10));
  assert.ok(inClean >= 15, `hatch pixels in the clean workspace: ${inClean}`);
  assert.equal(hatched(await windowAt(page, [20, -50], 10)), 0, 'no hatch where the tip reaches only inside the wall');
  assert.equal(hatched(await windowAt(page, [-30, 40], 10)), 0, 'no hatch where the tip never goes');
  const texts = await redrawnTexts(page);
  assert.ok(texts.some((t) => t.text === 'clean workspace: no joint inside the wall'), JSON.stringify(texts.map((t) => t.text)));
  assert.ok((await page.textContent('[data-testid="canvas-description"]')).includes('The clean workspace, where the tip can go with no joint inside the wall, is shown hatched.'));
  assert.deepEqual(problems, []);
  await context.close();
});

test('the wall sequence: a crimson bracket over its path outside the clean touch, where the finger must enter the object', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await recordText(page);
  const before = await redrawnTexts(page);
  assert.ok(!before.some((t) => t.text === 'finger must enter the object'), 'no bracket without a sequence');
  for (const mode of ['cartesian', 'waypoints']) {
    await page.selectOption('[data-testid="wall-sequence-mode"]', mode);
    await page.click('[data-testid="wall-sequence"]');
    await page.waitForFunction(() => document.querySelector('[data-testid="status"]').textContent.startsWith('wall sequence'));
    const { tips } = await traceOf(page);
    const from = tips[0][0];
    assert.ok(Math.abs(from - 12) < 0.01, `the path starts at x = ${from}`);
    const described = await page.textContent('[data-testid="canvas-description"]');
    const clean = Number(described.match(/With no joint inside the wall the tip can touch it for x = (-?[\d.]+) to/)[1]);
    assert.ok(described.includes(`the finger must enter the object for x = ${from.toFixed(1)} to ${clean.toFixed(1)} mm`), described);
    // The bracket 8 CSS px above the line, dashed (7 on, 3 off): most of each stretch of it is crimson.
    const xs = Array.from({ length: 15 }, (_, i) => 12.3 + (i * (clean - 0.3 - 12.3)) / 14);
    const row = await Promise.all(xs.map((x) => pixelAt(page, [x, H], -8)));
    const crimson = row.filter((c) => near(c, INSIDE, 25)).length;
    assert.ok(crimson >= 8, `crimson along the bracket: ${crimson} of ${xs.length} (${JSON.stringify(row)})`);
    for (const x of [30, 50, 5]) assert.ok(!near(await pixelAt(page, [x, H], -8), INSIDE, 40), `no bracket at x = ${x}`);
    const texts = await redrawnTexts(page);
    assert.deepEqual(texts.find((t) => t.text === 'finger must enter the object')?.rgb, INSIDE);
  }
  await page.click('[data-testid="zoom-in"]');
  await page.click('[data-testid="zoom-in"]');
  await screenshot(page, 'wall-sequence');
  assert.deepEqual(problems, []);
  await context.close();
});
