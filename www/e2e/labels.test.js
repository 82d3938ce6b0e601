// The canvas's labels and words where the report's scenes need them: the tip's letter E at the
// tip (runs (1), (2) and the wall sequence), a hovered point the tip cannot reach saying why, and
// the thumb's joint names the same on the sliders, the readouts and the canvas description.
// Expected values are computed here: the tip by forward kinematics from the angles readout
// (geometry.js), its pixel through the canvas's own data-viewport, the radii by hand.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, shownAngles, pagePoint, pageHadItsChance, Lab } from './harness.js';
import { LENGTHS, tip } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const INDEX = LENGTHS.index;

/** The device pixel of a point in mm, from the canvas's data-viewport, and the canvas's dpr. */
function pixelOf([x, y]) {
  const c = document.querySelector('[data-testid="canvas"]');
  const [x0, x1, y0, y1, left, top, width, height] = c.dataset.viewport.split(',').map(Number);
  return { at: [left + ((x - x0) / (x1 - x0)) * width, top + ((y1 - y) / (y1 - y0)) * height], dpr: c.width / c.clientWidth };
}

/** The CSS px between the tip E (forward kinematics of the shown angles) and its letter's centre. */
async function tipLetterDistance(page) {
  await pageHadItsChance(page, { frames: 3 });
  const q = await shownAngles(page);
  const e = tip(q, INDEX);
  const { at, dpr } = await page.evaluate(pixelOf, e);
  const label = (await page.getAttribute('[data-testid="canvas"]', 'data-tip-label')).split(',').map(Number);
  return Math.hypot(label[0] - at[0], label[1] - at[1]) / dpr;
}

for (const [width, height, scale] of [[1280, 800, 1], [390, 844, 3]]) {
  test(`the tip's letter E sits within 16 CSS px of the tip in runs (1), (2) and the wall sequence at ${width}×${height}`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, { width, height, deviceScaleFactor: scale });
    const lab = new Lab(page);
    for (const lesson of ['run1', 'run2', 'sliding']) {
      await lab.click(`lesson-${lesson}`);
      await page.waitForSelector('[data-testid="lesson-card"]');
      if (lesson !== 'sliding') await lab.showLast();
      else await pageHadItsChance(page, { ms: 50, frames: 3 });
      const d = await tipLetterDistance(page);
      assert.ok(d >= 12 && d <= 16, `${lesson}: E is ${d.toFixed(1)} CSS px from the tip`);
      if (lesson !== 'sliding') {
        // And at the start of the run (the scrubber at 0).
        await lab.setInput('scrubber', 0);
        const d0 = await tipLetterDistance(page);
        assert.ok(d0 >= 12 && d0 <= 16, `${lesson} at pass 0: E is ${d0.toFixed(1)} CSS px from the tip`);
        await lab.showLast();
      }
      if (width === 1280) await screenshot(page, `labels-${lesson}`);
    }
    assert.deepEqual(problems, []);
    await context.close();
  });
}

/** The least of f over [a, b]: a scan of 2000 steps (the radii's printed 0.1 mm is far coarser). */
function least(f, a, b) {
  let low = Infinity;
  for (let i = 0; i <= 2000; i++) low = Math.min(low, f(a + ((b - a) * i) / 2000));
  return low;
}

test('hovering a point the tip cannot reach says "not reachable here" and why: beyond r_max or inside r_min', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const note = () => page.textContent('[data-testid="hover-note"]');
  // The coupled index finger (θD = 2/3 θP, θP ∈ [−2π/3, 0]): r_max with the finger straight,
  // r_min the least distance of the tip from M over θP.
  const rMax = INDEX.reduce((a, b) => a + b, 0);
  const radius = (p) => Math.hypot(INDEX[0] + INDEX[1] * Math.cos(p) + INDEX[2] * Math.cos(p + (2 / 3) * p), INDEX[1] * Math.sin(p) + INDEX[2] * Math.sin(p + (2 / 3) * p));
  const rMin = least(radius, -2 * Math.PI / 3, 0);
  // The pointer lands on a whole CSS pixel (about 0.35 mm here): the distance within 0.5 mm.
  for (const [point, why, radius] of [[[60, 60], 'beyond r_max', rMax], [[5, -3], 'inside r_min', rMin]]) {
    const at = await pagePoint(page, point);
    await page.mouse.move(at.x, at.y, { steps: 3 });
    await page.waitForFunction((w) => document.querySelector('[data-testid="hover-note"]').textContent.includes(w), why, { timeout: 5000 })
      .catch(async () => assert.fail(`hover at ${point}: "${await note()}", not ${why}`));
    const m = (await note()).match(/^not reachable here: (\d+\.\d) mm from M, (beyond r_max|inside r_min) = (\d+\.\d) mm$/);
    assert.ok(m, await note());
    assert.ok(Math.abs(Number(m[1]) - Math.hypot(...point)) <= 0.5, `${m[1]} mm from M at ${point}`);
    assert.equal(m[3], radius.toFixed(1), why);
    await screenshot(page, `labels-unreachable-${point.join('_')}`);
  }
  // A reachable point shows its directions, not the note.
  const inside = await pagePoint(page, [40, -30]);
  await page.mouse.move(inside.x, inside.y, { steps: 3 });
  await page.waitForFunction(() => document.querySelector('[data-testid="hover-note"]').textContent.startsWith('φ'), null, { timeout: 5000 });
  assert.deepEqual(problems, []);
  await context.close();
});

test('on the thumb the sliders, the readouts and the canvas description all say MCP, IP, θM and θI', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const names = () => page.evaluate(() => ({
    angleSliders: [...document.querySelectorAll('[data-testid^="angle-"]')].map((el) => [el.getAttribute('aria-label'), el.closest('label').querySelector('span').textContent]),
    limitSliders: [...document.querySelectorAll('.limit input[type=range]')].map((el) => el.getAttribute('aria-label')),
    limitEntries: [...document.querySelectorAll('[data-testid$="-entry"]')].map((el) => el.dataset.testid),
    angles: document.querySelector('[data-testid="angles"]').textContent,
    title: document.querySelector('[data-testid="angles"]').getAttribute('title'),
    description: document.querySelector('[data-testid="canvas-description"]').textContent,
  }));
  // From the coupled index finger (two variables, θM and θP) to the thumb (two joints).
  const before = await names();
  assert.deepEqual(before.angleSliders.map(([, span]) => span), ['θM', 'θP']);
  await page.selectOption('[data-testid="finger-select"]', 'thumb');
  await page.waitForFunction(() => document.querySelector('[data-testid="angles"]').textContent.includes('θI'));
  const n = await names();
  assert.deepEqual(n.angleSliders, [['joint angle θM', 'θM'], ['joint angle θI', 'θI']]);
  assert.deepEqual(n.limitSliders, ['MCP min', 'MCP max', 'IP min', 'IP max']);
  assert.deepEqual(n.limitEntries, ['limit-mcp-min-entry', 'limit-mcp-max-entry', 'limit-ip-min-entry', 'limit-ip-max-entry']);
  for (const text of [n.angles, n.title, n.description]) {
    assert.match(text, /θM = .*θI = /, text);
    assert.doesNotMatch(text, /θP|θD|PIP|DIP/, text);
  }
  assert.ok(n.description.startsWith('thumb finger'), n.description);
  // And back: the index finger's names again.
  await page.selectOption('[data-testid="finger-select"]', 'index');
  await page.waitForFunction(() => document.querySelector('[data-testid="angles"]').textContent.includes('θP'));
  assert.deepEqual((await names()).limitSliders, ['MCP min', 'MCP max', 'PIP min', 'PIP max', 'DIP min', 'DIP max']);
  assert.deepEqual(problems, []);
  await context.close();
});
