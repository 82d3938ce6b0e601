// The panels: the iteration table, the error plot (log scale) and the Jacobian with its
// singular-pose warning and the manipulability ellipse. Expected values come from the report's
// run (1) and from an independent finite-difference Jacobian of the forward kinematics below.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, numbersIn, pagePoint, REPORT_RUN1 } from './harness.js';
import { canvasPixelsAt, LENGTHS, tip } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const INDEX = LENGTHS.index;
const K = 2 / 3;

/** J (columns) by central differences of the tip (geometry.js) in the model's variables u. */
function jacobian(lengths, qOf, u) {
  const h = 1e-6;
  return u.map((_, c) => {
    const up = [...u]; const dn = [...u];
    up[c] += h; dn[c] -= h;
    const a = tip(qOf(up), lengths); const b = tip(qOf(dn), lengths);
    return [(a[0] - b[0]) / (2 * h), (a[1] - b[1]) / (2 * h)];
  });
}

const scrubTo = (page, n) => page.$eval('[data-testid="scrubber"]', (el, n) => {
  el.value = String(n); el.dispatchEvent(new Event('input', { bubbles: true }));
}, n);

/** The cells of a table row: [pass, angles (deg)…, tip x, tip y, |error|] and the angles' radians. */
async function row(page, n) {
  return page.$eval(`[data-testid="iteration-row-${n}"]`, (tr) => ({
    cells: [...tr.children].map((c) => c.textContent),
    radians: [...tr.querySelectorAll('td[title]')].map((c) => parseFloat(c.title)),
    shown: tr.classList.contains('shown'),
  }));
}

/** The pixels of a canvas near an RGB colour: count and centroid (device px). */
function pixelsOf(page, testid, rgb, tol = 12) {
  return page.$eval(`[data-testid="${testid}"]`, (canvas, [rgb, tol]) => {
    const { data, width, height } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
    let n = 0; let sx = 0; let sy = 0;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const i = 4 * (y * width + x);
        if (Math.abs(data[i] - rgb[0]) <= tol && Math.abs(data[i + 1] - rgb[1]) <= tol && Math.abs(data[i + 2] - rgb[2]) <= tol) {
          n++; sx += x; sy += y;
        }
      }
    }
    return { n, x: sx / n, y: sy / n };
  }, [rgb, tol]);
}

test('the table row of the shown iteration is run (1) of the report and follows the step buttons', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 1280, height: 720 });
  assert.match(await page.textContent('[data-testid="iteration-window"]'), /^rows 0–5 of 6/);
  const last = await row(page, 5);
  assert.ok(last.shown, 'the converged pass is highlighted');
  // The report's run (1): pass 5, tip (11.995, −17.998) mm.
  assert.equal(last.cells[0], '5');
  const [tx, ty] = [Number(last.cells[4]), Number(last.cells[5])];
  assert.ok(Math.abs(tx - 11.995) <= 5e-4 && Math.abs(ty + 17.998) <= 5e-4, `tip ${tx}, ${ty}`);
  assert.equal(last.cells[4], await page.textContent('[data-testid="tip-x"]'));
  assert.equal(last.cells[5], await page.textContent('[data-testid="tip-y"]'));
  // The degrees shown are the radians of the tooltip, and the tip is their forward kinematics.
  last.radians.forEach((r, i) => assert.ok(Math.abs(Number(last.cells[1 + i]) - (r * 180) / Math.PI) <= 0.006));
  const [fx, fy] = tip(last.radians, INDEX);
  assert.ok(Math.abs(fx - tx) <= 2e-3 && Math.abs(fy - ty) <= 2e-3, `fk ${fx}, ${fy}`);
  assert.ok(Math.abs(Number(last.cells[6]) - Math.hypot(12 - fx, -18 - fy)) <= 2e-3, `|error| ${last.cells[6]}`);
  assert.ok(Math.abs(last.radians[2] - K * last.radians[1]) <= 2e-6, 'coupled: θD = 2/3 θP');

  await page.click('[data-testid="step-back"]');
  const four = await row(page, 4);
  assert.ok(four.shown && !(await row(page, 5)).shown, 'the highlight moved to pass 4');
  assert.equal(four.cells[4], await page.textContent('[data-testid="tip-x"]'));
  assert.equal(four.cells[5], await page.textContent('[data-testid="tip-y"]'));
  assert.equal(await page.$$eval('[data-testid^="iteration-row-"].shown', (r) => r.length), 1);
  await screenshot(page, 'panels-1280x720');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the error plot draws its line and its marker moves with the scrubber', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 1280, height: 900, deviceScaleFactor: 2 });
  const canvas = await page.$('[data-testid="error-plot"]');
  const size = await canvas.evaluate((c) => [c.width, c.clientWidth]);
  assert.equal(size[0], 2 * size[1], 'backing store at devicePixelRatio 2');
  const line = await pixelsOf(page, 'error-plot', [0, 114, 178]);
  assert.ok(line.n > 200, `line pixels ${line.n}`);
  const area = (await canvas.getAttribute('data-plot-area')).split(',').map(Number);
  const at5 = await pixelsOf(page, 'error-plot', [213, 94, 0], 8);
  assert.ok(at5.n > 50, `marker pixels ${at5.n}`);
  // Pass 5 of 0..5: the right edge of the plot area.
  assert.ok(Math.abs(at5.x - (area[0] + area[2])) <= 4, `marker x ${at5.x} vs ${area[0] + area[2]}`);
  await scrubTo(page, 0);
  const at0 = await pixelsOf(page, 'error-plot', [213, 94, 0], 8);
  assert.ok(Math.abs(at0.x - area[0]) <= 4, `marker x ${at0.x} vs left ${area[0]}`);
  // Pass 0 has the largest error: higher on the log axis than the converged pass.
  assert.ok(at0.y < at5.y - 20, `marker y ${at0.y} vs ${at5.y}`);
  await screenshot(page, 'panels-error-plot-dpr2');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the iteration axis labels whole passes, each once (the thumb\'s 3-pass trace)', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 1280, height: 900 });
  // Record the text each canvas draws from now on.
  await page.evaluate(() => {
    const fill = CanvasRenderingContext2D.prototype.fillText;
    window.__drawn = [];
    CanvasRenderingContext2D.prototype.fillText = function (text, ...rest) {
      window.__drawn.push([this.canvas.dataset.testid, String(text)]);
      return fill.call(this, text, ...rest);
    };
  });
  await page.selectOption('[data-testid="finger-select"]', 'thumb');
  await page.waitForFunction(() => document.querySelector('[data-testid="scrubber"]')?.max === '2');
  await page.waitForFunction(() => window.__drawn.some(([id, t]) => id === 'error-plot' && t === 'iteration'));
  const texts = await page.evaluate(() => window.__drawn.filter(([id]) => id === 'error-plot').map(([, t]) => t));
  // Tick labels of the iteration axis: plain whole numbers (the log axis's read like 1e-2); the
  // last drawing's start at its last "0". (Ticks every half pass printed 0 0 1 2 2.)
  const ticks = texts.filter((t) => /^\d+$/.test(t));
  const lastDraw = ticks.slice(ticks.lastIndexOf('0'));
  assert.deepEqual(lastDraw, ['0', '1', '2'], `iteration ticks ${JSON.stringify(texts)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the singular warning shows at the straight start pose and not at the converged pose; det J is the FK derivative', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 1280, height: 900 });
  const warning = '[data-testid="singular-warning"]';
  assert.equal(await page.textContent(warning), '');
  assert.equal(await page.isVisible(warning), false);
  // det J at the converged pose, against the finite difference of the FK (coupled: u = (θM, θP)).
  const r5 = await row(page, 5);
  const u = r5.radians.slice(0, 2);
  const j = jacobian(INDEX, ([m, p]) => [m, p, K * p], u);
  const det = j[0][0] * j[1][1] - j[1][0] * j[0][1];
  const [shownDet] = await numbersIn(page, 'jacobian-det');
  assert.ok(Math.abs(shownDet - det) <= 0.01 + 1e-4 * Math.abs(det), `det J ${shownDet} vs ${det}`);
  assert.match(await page.textContent('[data-testid="jacobian-det"]'), /mm²$/);

  await scrubTo(page, 0);
  assert.ok(await page.isVisible(warning));
  assert.match(await page.textContent(warning), /near a singular pose: the phalanges are almost in line — the Newton step is unreliable/);
  const [d0] = await numbersIn(page, 'jacobian-det');
  assert.ok(Math.abs(d0) <= 0.0005, `the straight finger: det J = ${d0}`);
  await screenshot(page, 'panels-singular-start');

  // The free model: the manipulability √det(J Jᵀ) against the same independent derivative.
  await page.selectOption('[data-testid="model-select"]', 'free');
  const last = await page.$$eval('[data-testid^="iteration-row-"]', (rows) => rows.length - 1);
  await scrubTo(page, last);
  const rf = await row(page, last);
  const jf = jacobian(INDEX, (q) => q, rf.radians);
  const a = jf.reduce((m, c) => [m[0] + c[0] * c[0], m[1] + c[0] * c[1], m[2] + c[1] * c[1]], [0, 0, 0]);
  const w = Math.sqrt(a[0] * a[2] - a[1] * a[1]);
  const [shownW] = await numbersIn(page, 'jacobian-manipulability');
  assert.ok(Math.abs(shownW - w) <= 0.01 + 1e-4 * w, `w ${shownW} vs ${w}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the manipulability ellipse is drawn at the tip; the panels fit a phone', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 390, height: 844, deviceScaleFactor: 2 });
  const ellipse = await pixelsOf(page, 'canvas', [150, 110, 20], 10);
  assert.ok(ellipse.n > 40, `ellipse pixels ${ellipse.n}`);
  // Centred at the tip: the ellipse's pixels about the device pixel of the report's final tip of
  // run (1), forward kinematics of its final pose here, through the canvas's data-viewport.
  const [E] = await page.evaluate(canvasPixelsAt, { points: [tip(REPORT_RUN1.end, LENGTHS.index)], r: 0 });
  assert.ok(Math.hypot(ellipse.x - E.at[0], ellipse.y - E.at[1]) < 6, `ellipse centred at px ${ellipse.x.toFixed(1)}, ${ellipse.y.toFixed(1)}; the tip at ${E.at}`);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  assert.ok(overflow <= 0, `page wider than the phone by ${overflow} px`);
  await screenshot(page, 'panels-phone-390x844');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a 10 000-iteration trace renders only a window of rows and scrubbing stays fast', async () => {
  // Out of reach, at a target where the report's solver never repeats a pass: it runs to its
  // cap of 10 000 passes (the link sets the target exactly).
  const { page, problems, context } = await openPage(browser, `${server.url}?target=-30,-85`, { width: 1280, height: 720 });
  await page.waitForFunction(() => /of 9999$/.test(document.querySelector('[data-testid="iteration"]').textContent));
  const times = [];
  for (const n of [5000, 9999, 0, 7321]) {
    const ms = await page.$eval('[data-testid="scrubber"]', (el, n) => new Promise((done) => {
      const t0 = performance.now();
      el.value = String(n); el.dispatchEvent(new Event('input', { bubbles: true }));
      requestAnimationFrame(() => done(performance.now() - t0));
    }), n);
    times.push(ms);
    const rows = await page.$$eval('[data-testid^="iteration-row-"]', (r) => r.map((tr) => Number(tr.dataset.testid.split('-').pop())));
    assert.ok(rows.length === 61, `${rows.length} rows rendered`);
    assert.ok(rows.includes(n) && rows[0] === Math.max(0, Math.min(n - 30, 10000 - 61)), `window ${rows[0]}–${rows.at(-1)} around ${n}`);
    assert.ok((await row(page, n)).shown);
    assert.equal(await page.textContent('[data-testid="iteration-window"]'),
      `rows ${rows[0]}–${rows.at(-1)} of 10000 (angles in degrees; hover for radians)`);
    const r = await row(page, n);
    assert.equal(r.cells[4], await page.textContent('[data-testid="tip-x"]'));
  }
  console.log(`scrub to render on a 10 000-pass trace: ${times.map((t) => t.toFixed(1)).join(', ')} ms`);
  assert.ok(Math.max(...times) < 200, `scrub times ${times}`);
  await screenshot(page, 'panels-long-trace');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the ellipse reaches as high above the tip as J says: s·‖row y of J‖', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 1280, height: 800, deviceScaleFactor: 2 });
  // For {J·Δu : ‖Δu‖ ≤ s} the largest rise of the tip is s times the norm of J's y row.
  const r5 = await row(page, 5);
  const j = jacobian(INDEX, ([m, p]) => [m, p, K * p], r5.radians.slice(0, 2));
  const s = 0.2;
  const rise = s * Math.hypot(j[0][1], j[1][1]);
  const [x0, x1, y0, y1, left, top, width, height] = (await page.getAttribute('[data-testid="canvas"]', 'data-viewport')).split(',').map(Number);
  const tip = [Number(await page.textContent('[data-testid="tip-x"]')), Number(await page.textContent('[data-testid="tip-y"]'))];
  const px = [left + ((tip[0] - x0) / (x1 - x0)) * width, top + ((y1 - tip[1]) / (y1 - y0)) * height];
  const perMm = height / (y1 - y0);
  const topmost = await page.$eval('[data-testid="canvas"]', (canvas, [cx, cy, r]) => {
    const ctx = canvas.getContext('2d');
    const box = [Math.round(cx - r), Math.round(cy - r)];
    const { data, width: w, height: h } = ctx.getImageData(box[0], box[1], Math.round(2 * r), Math.round(r));
    for (let y = 0; y < h; y++) {
      for (let x = 0; x < w; x++) {
        const i = 4 * (y * w + x);
        if (Math.abs(data[i] - 150) <= 10 && Math.abs(data[i + 1] - 110) <= 10 && Math.abs(data[i + 2] - 20) <= 10) return box[1] + y;
      }
    }
    return null;
  }, [px[0], px[1], rise * perMm * 2 + 20]);
  assert.ok(topmost !== null, 'ellipse pixels above the tip');
  const expected = px[1] - rise * perMm;
  assert.ok(Math.abs(topmost - expected) <= 4, `topmost ellipse pixel ${topmost} vs ${expected} (rise ${rise.toFixed(3)} mm)`);
  assert.deepEqual(problems, []);
  await context.close();
});
