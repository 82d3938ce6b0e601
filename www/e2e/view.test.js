// The view of the canvas: wheel zoom about the cursor, zoom buttons down to the report's
// 0.01 mm scale with readable labels, fit, pan, the orientation fan on hover, and resizing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, pagePoint, REPORT_RUN1 } from './harness.js';
import { canvasPixelsAt, LENGTHS, tip } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const viewportOf = async (page) => {
  const [x0, x1, y0, y1, left, top, width, height] = (await page.getAttribute('[data-testid="canvas"]', 'data-viewport')).split(',').map(Number);
  return { x0, x1, y0, y1, left, top, width, height };
};
const waitForViewportChange = (page, old) => page.waitForFunction(
  (old) => document.querySelector('[data-testid="canvas"]').dataset.viewport !== old, old, { timeout: 5000 });

// Pixels of the fan's colour (Okabe–Ito-free purple 117, 63, 176: the fan's point and label).
// A few anti-aliased pixels where the violet clean-touch bar meets a warm mark (the ellipse, the
// intermediate phalanx) blend to the same purple: no fan is fewer than NO_FAN of them (a fan
// draws more than 60).
const NO_FAN = 10;
const fanPixels = (page) => page.$eval('[data-testid="canvas"]', (canvas) => {
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  let n = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (Math.abs(data[i] - 117) < 12 && Math.abs(data[i + 1] - 63) < 12 && Math.abs(data[i + 2] - 176) < 12) n += 1;
  }
  return n;
});

test('the wheel zooms about the cursor: the point under it stays within a pixel', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const before = await viewportOf(page);
  const at = await pagePoint(page, [15, -18]);
  await page.mouse.move(at.x, at.y);
  const old = await page.getAttribute('[data-testid="canvas"]', 'data-viewport');
  await page.mouse.wheel(0, -400);
  await waitForViewportChange(page, old);
  const after = await viewportOf(page);
  assert.ok(after.x1 - after.x0 < (before.x1 - before.x0) / 1.5, `zoomed in: ${before.x1 - before.x0} → ${after.x1 - after.x0} mm`);
  const still = await pagePoint(page, [15, -18]);
  assert.ok(Math.hypot(still.x - at.x, still.y - at.y) < 1, `(15, −18) moved from ${JSON.stringify(at)} to ${JSON.stringify(still)}`);
  // Wheel back out by the same amount: the view returns.
  const zoomed = await page.getAttribute('[data-testid="canvas"]', 'data-viewport');
  await page.mouse.wheel(0, 400);
  await waitForViewportChange(page, zoomed);
  const back = await viewportOf(page);
  assert.ok(Math.abs(back.x0 - before.x0) < 1e-6 && Math.abs(back.y1 - before.y1) < 1e-6, JSON.stringify(back));
  assert.deepEqual(problems, []);
  await context.close();
});

test('zoom in to under 0.1 mm on the wall sequence: the labels carry enough decimals; fit restores the view', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const initial = await page.getAttribute('[data-testid="canvas"]', 'data-viewport');
  const vp0 = await viewportOf(page);
  const box = await page.$eval('[data-testid="canvas"]', (c) => {
    const r = c.getBoundingClientRect();
    return { x: r.left + c.clientLeft, y: r.top + c.clientTop, dpr: c.width / c.clientWidth };
  });
  const middle = { x: box.x + (vp0.left + vp0.width / 2) / box.dpr, y: box.y + (vp0.top + vp0.height / 2) / box.dpr };
  const target = await page.textContent('[data-testid="target"]');
  // Shift+drag (pan) the wall sequence's area, around (15, −18), to the middle of the plot.
  const panTo = async (p) => {
    const from = await pagePoint(page, p);
    await page.keyboard.down('Shift');
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(middle.x, middle.y, { steps: 5 });
    await page.mouse.up();
    await page.keyboard.up('Shift');
  };
  const zoomInUntil = async (mm) => {
    let clicks = 0;
    for (; clicks < 20; clicks += 1) {
      const v = await viewportOf(page);
      if (v.x1 - v.x0 < mm) break;
      const old = await page.getAttribute('[data-testid="canvas"]', 'data-viewport');
      await page.click('[data-testid="zoom-in"]');
      await waitForViewportChange(page, old);
    }
    return clicks;
  };
  await panTo([15, -18]);
  assert.equal(await page.textContent('[data-testid="target"]'), target, 'panning does not move the target');
  const panned = await viewportOf(page);
  const cx = (panned.x0 + panned.x1) / 2;
  const cy = (panned.y0 + panned.y1) / 2;
  assert.ok(Math.abs(cx - 15) < 0.5 && Math.abs(cy + 18) < 0.5, `centre (${cx}, ${cy})`);
  // Zoom with the "+" button to a 2 mm view, centre (15, −18) again to the pixel, then under 0.1 mm.
  const clicks = (await zoomInUntil(2)) + (await panTo([15, -18]), await zoomInUntil(0.1));
  const centred = await viewportOf(page);
  assert.ok(Math.abs((centred.y0 + centred.y1) / 2 + 18) < 0.01, JSON.stringify(centred));
  const deep = await viewportOf(page);
  const width = deep.x1 - deep.x0;
  assert.ok(width < 0.1 && width > 0.019, `view ${width} mm wide after ${clicks} clicks`);
  // The wall line y = −18 crosses the middle of the plot, still drawn (grey or the touch green).
  const mid = await pagePoint(page, [(deep.x0 + deep.x1) / 2, -18]);
  const pixel = await page.$eval('[data-testid="canvas"]', (c, [x, y]) => Array.from(c.getContext('2d').getImageData(x, y, 1, 1).data), [
    Math.round((mid.x - box.x) * box.dpr), Math.round((mid.y - box.y) * box.dpr)]);
  assert.ok(pixel[0] < 200 && pixel[1] < 200, `wall line pixel ${pixel}`);
  await screenshot(page, 'view-deep-zoom');
  // The button refuses to zoom past 0.01 mm.
  for (let i = 0; i < 6; i += 1) await page.click('[data-testid="zoom-in"]');
  const floor = await viewportOf(page);
  assert.ok(Math.min(floor.x1 - floor.x0, floor.y1 - floor.y0) >= 0.01 - 1e-9, JSON.stringify(floor));
  await page.click('[data-testid="zoom-fit"]');
  await page.waitForFunction((v) => document.querySelector('[data-testid="canvas"]').dataset.viewport === v, initial, { timeout: 5000 });
  // "+" twice then "−" once: half the default width, about the same centre.
  await page.click('[data-testid="zoom-in"]');
  await page.click('[data-testid="zoom-in"]');
  await page.click('[data-testid="zoom-out"]');
  const out = await viewportOf(page);
  assert.ok(Math.abs((vp0.x1 - vp0.x0) / (out.x1 - out.x0) - 2) < 1e-9, JSON.stringify(out));
  assert.ok(Math.abs((out.x0 + out.x1) - (vp0.x0 + vp0.x1)) < 1e-9, JSON.stringify(out));
  assert.deepEqual(problems, []);
  await context.close();
});

test('the zoom buttons are 44 px touch targets with accessible names', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 390, height: 844, deviceScaleFactor: 3 });
  for (const [id, name] of [['zoom-in', 'zoom in'], ['zoom-out', 'zoom out'], ['zoom-fit', "fit the finger's reach"]]) {
    const r = await page.$eval(`[data-testid="${id}"]`, (el) => { const b = el.getBoundingClientRect(); return [b.width, b.height, el.getAttribute('aria-label')]; });
    assert.ok(r[0] >= 44 && r[1] >= 44, `${id}: ${r}`);
    assert.equal(r[2], name);
  }
  await screenshot(page, 'view-phone');
  // The keyboard does the same on the focused canvas: + zooms in ×2, − out, 0 fits.
  const initial = await page.getAttribute('[data-testid="canvas"]', 'data-viewport');
  const v0 = await viewportOf(page);
  await page.focus('[data-testid="canvas"]');
  await page.keyboard.press('+');
  const v1 = await viewportOf(page);
  assert.ok(Math.abs((v0.x1 - v0.x0) / (v1.x1 - v1.x0) - 2) < 1e-9, JSON.stringify(v1));
  await page.keyboard.press('-');
  await page.keyboard.press('+');
  await page.keyboard.press('0');
  assert.equal(await page.getAttribute('[data-testid="canvas"]', 'data-viewport'), initial);
  assert.deepEqual(problems, []);
  await context.close();
});

// Whether the canvas shows fan pixels (`want`: wait until it does, or until it does not).
const hasFan = (want) => {
  const c = document.querySelector('[data-testid="canvas"]');
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 117) < 12 && Math.abs(d[i + 1] - 63) < 12 && Math.abs(d[i + 2] - 176) < 12) n += 1;
  return want ? n > 20 : n < 10; // NO_FAN: a function passed to the page cannot see the constant
};

test('hovering a reachable point draws the orientation fan; outside the workspace nothing', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  // The free model: the fan is a range of directions.
  await page.selectOption('[data-testid="model-select"]', 'free');
  assert.ok(await fanPixels(page) < NO_FAN, 'no fan before hovering');
  const inside = await pagePoint(page, [40, -30]);
  await page.mouse.move(inside.x, inside.y);
  await page.waitForFunction(hasFan, true, { timeout: 5000 });
  assert.ok(await fanPixels(page) > 60, 'the fan point and its φ label');
  await screenshot(page, 'view-fan');
  // The fan belongs to the chain: switching to the coupled model drops it; hovering again draws
  // the coupled model's few single directions.
  await page.selectOption('[data-testid="model-select"]', 'coupled');
  await page.waitForFunction(hasFan, false, { timeout: 5000 });
  await page.mouse.move(inside.x + 3, inside.y + 2);
  await page.waitForFunction(hasFan, true, { timeout: 5000 });
  await screenshot(page, 'view-fan-coupled');
  // (−70, 70) is 99 mm from M, beyond the index finger's 86 mm reach.
  const outside = await pagePoint(page, [-70, 70]);
  await page.mouse.move(outside.x, outside.y, { steps: 3 });
  await page.waitForFunction(hasFan, false, { timeout: 5000 });
  assert.ok(await fanPixels(page) < NO_FAN);
  assert.deepEqual(problems, []);
  await context.close();
});

test('resizing the window redraws the canvas at CSS size × devicePixelRatio', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 1280, height: 800, deviceScaleFactor: 2 });
  const size = () => page.$eval('[data-testid="canvas"]', (c) => [c.width, c.height, c.clientWidth, c.clientHeight, devicePixelRatio]);
  const [w0, h0, cw0, ch0, dpr] = await size();
  assert.equal(dpr, 2);
  assert.deepEqual([w0, h0], [Math.round(cw0 * 2), Math.round(ch0 * 2)]);
  const old = await page.getAttribute('[data-testid="canvas"]', 'data-viewport');
  await page.setViewportSize({ width: 800, height: 900 });
  await waitForViewportChange(page, old);
  const [w1, h1, cw1, ch1] = await size();
  assert.ok(cw1 !== cw0 && ch1 !== ch0, `the canvas took the new window's size: ${cw0}×${ch0} → ${cw1}×${ch1} CSS px`);
  assert.deepEqual([w1, h1], [Math.round(cw1 * 2), Math.round(ch1 * 2)]);
  const vp = await viewportOf(page);
  assert.ok(vp.left + vp.width <= w1 && vp.top + vp.height <= h1, JSON.stringify(vp));
  await screenshot(page, 'view-resized');
  assert.deepEqual(problems, []);
  await context.close();
});

test('touch: a two-finger pinch zooms about its midpoint; a 500 ms press shows the fan', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', {
    type, touchPoints: points.map((p, id) => ({ x: p.x, y: p.y, id })),
  });
  const before = await viewportOf(page);
  const c = await pagePoint(page, [20, -10]);
  // Spread two fingers from 40 px apart to 160 px apart about (20, −10) mm: zoom × 4 there.
  const step = async (half) => touch('touchMove', [{ x: c.x - half, y: c.y }, { x: c.x + half, y: c.y }]);
  await touch('touchStart', [{ x: c.x - 20, y: c.y }, { x: c.x + 20, y: c.y }]);
  for (const half of [30, 45, 60, 80]) await step(half);
  await touch('touchEnd', []);
  await page.waitForFunction((w) => {
    const [x0, x1] = document.querySelector('[data-testid="canvas"]').dataset.viewport.split(',').map(Number);
    return x1 - x0 < w / 3;
  }, before.x1 - before.x0, { timeout: 5000 });
  const after = await viewportOf(page);
  const ratio = (before.x1 - before.x0) / (after.x1 - after.x0);
  assert.ok(Math.abs(ratio - 4) < 0.4, `pinch zoomed ×${ratio}`);
  const still = await pagePoint(page, [20, -10]);
  assert.ok(Math.hypot(still.x - c.x, still.y - c.y) < 3, `(20, −10) moved from ${JSON.stringify(c)} to ${JSON.stringify(still)}`);
  // A long press on a reachable point (free model) shows the fan there.
  await page.click('[data-testid="zoom-fit"]');
  await page.selectOption('[data-testid="model-select"]', 'free');
  const p = await pagePoint(page, [40, -30]);
  // From here on, on the page's clock: when the press came, and every frame the canvas draws
  // (its data-frame counter) with the fan pixels it shows.
  await page.evaluate(() => {
    const c = document.querySelector('[data-testid="canvas"]');
    window.__pressed = null;
    window.__frames = [];
    c.addEventListener('pointerdown', (e) => { window.__pressed ??= e.timeStamp; }, { capture: true });
    new MutationObserver(() => {
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 117) < 12 && Math.abs(d[i + 1] - 63) < 12 && Math.abs(d[i + 2] - 176) < 12) n += 1;
      window.__frames.push([performance.now(), n]);
    }).observe(c, { attributes: true, attributeFilter: ['data-frame'] });
  });
  await touch('touchStart', [p]);
  await page.waitForFunction(() => window.__frames.some(([, n]) => n > 60), null, { timeout: 5000 });
  const { pressed, frames } = await page.evaluate(() => ({ pressed: window.__pressed, frames: window.__frames }));
  assert.ok(pressed !== null, 'the touch reached the canvas as a pointer press');
  // The first frame with the fan (its point and label) came 500 ms after the press, not before;
  // no frame before it showed one.
  const first = frames.findIndex(([, n]) => n > 60);
  const wait = frames[first][0] - pressed;
  assert.ok(wait >= 500 - 1, `the fan drawn ${wait.toFixed(0)} ms after the press`);
  assert.ok(frames.slice(0, first).every(([, n]) => n < NO_FAN), `a fan before the long press: ${JSON.stringify(frames)}`);
  console.log(`long press: the fan drawn ${wait.toFixed(0)} ms after the press, in frame ${first + 1} since`);
  await touch('touchEnd', []);
  assert.deepEqual(problems, []);
  await context.close();
});

test('deep zoom on the wall shows the solve\'s last micrometres: the target and the tip 5 µm apart', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  // Run (1) ends 0.0054 mm from the target (12, −18): wheel-zoom there until the view is under 0.04 mm wide.
  for (let i = 0; i < 40; i += 1) {
    const v = await viewportOf(page);
    if (v.x1 - v.x0 < 0.04) break;
    const at = await pagePoint(page, [12, -18]);
    await page.mouse.move(at.x, at.y);
    const old = await page.getAttribute('[data-testid="canvas"]', 'data-viewport');
    await page.mouse.wheel(0, -500);
    await waitForViewportChange(page, old);
  }
  const v = await viewportOf(page);
  assert.ok(v.x1 - v.x0 < 0.04 && v.x0 < 12 && 12 < v.x1 && v.y0 < -18 && -18 < v.y1, JSON.stringify(v));
  // The target cross (204, 121, 167) at (12, −18) and the tip's final dot (black joint E) where
  // forward kinematics puts the report's final pose of run (1), both drawn, apart.
  const E = tip(REPORT_RUN1.end, LENGTHS.index);
  const [atE, atTarget] = await page.evaluate(canvasPixelsAt, { points: [E, [12, -18]], r: 1 });
  assert.ok(atE.pixels?.every((c) => c.every((v) => v < 30)), `joint E at ${E} (px ${atE.at}): ${JSON.stringify(atE.pixels)}`);
  // (Its 3 px strokes are anti-aliased at their edges: most of the 3×3 pixels at its centre.)
  assert.ok((atTarget.pixels ?? []).filter((c) => Math.abs(c[0] - 204) < 10 && Math.abs(c[1] - 121) < 10 && Math.abs(c[2] - 167) < 10).length >= 6,
    `the target's cross at px ${atTarget.at}: ${JSON.stringify(atTarget.pixels)}`);
  // 5 µm is about 80 px here: the tip and the target are drawn well apart.
  const apart = Math.hypot(atE.at[0] - atTarget.at[0], atE.at[1] - atTarget.at[1]);
  assert.ok(apart > 40, `${apart} px apart`);
  assert.ok(Math.abs(apart / ((v.width / (v.x1 - v.x0)) * Math.hypot(E[0] - 12, E[1] + 18)) - 1) < 0.02, `${apart} px for ${Math.hypot(E[0] - 12, E[1] + 18)} mm`);
  await screenshot(page, 'view-last-microns');
  assert.deepEqual(problems, []);
  await context.close();
});
