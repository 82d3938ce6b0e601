// The interactive lab: drag, wall snap, keyboard nudge, playback, limits, solver, finger.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, pagePoint, numbersIn } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const close = (a, b, tol) => Math.abs(a - b) <= tol;

test('dragging the target solves as it moves and the tip follows', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const from = await pagePoint(page, [20, 0]);
  const to = await pagePoint(page, [40, -30]);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 4 });
  await page.mouse.move(to.x, to.y, { steps: 4 });
  // While dragging, the converged pose is shown at once.
  const [tx, ty] = await numbersIn(page, 'target');
  assert.ok(close(tx, 40, 0.5) && close(ty, -30, 0.5), `target ${tx}, ${ty}`);
  const [ex, ey] = await numbersIn(page, 'tip');
  assert.ok(close(ex, tx, 0.01) && close(ey, ty, 0.01), `tip ${ex}, ${ey} vs target ${tx}, ${ty}`);
  assert.match(await page.textContent('[data-testid="status"]'), /^converged after \d+ iterations/);
  await page.mouse.up();
  // On release the iterations replay from the start.
  assert.match(await page.textContent('[data-testid="iteration"]'), /^iteration \d+ of \d+$/);
  await screenshot(page, 'lab-dragged');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a click on the wall line puts the target exactly on it; a drag from there slides along it', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const p = await pagePoint(page, [30, -18.3]);
  await page.mouse.click(p.x, p.y);
  const [tx, ty] = await numbersIn(page, 'target');
  assert.ok(close(tx, 30, 0.5), `x ${tx}`);
  assert.equal(ty, -18, 'snapped to y = −18 exactly');
  const q = await pagePoint(page, [45, -30]);
  await page.mouse.down();
  await page.mouse.move(q.x, q.y, { steps: 5 });
  await page.mouse.up();
  const [sx, sy] = await numbersIn(page, 'target');
  assert.ok(close(sx, 45, 0.5) && sy === -18, `slid to ${sx}, ${sy}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('arrow keys nudge the focused target, Shift by ten times as much', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await page.focus('[data-testid="canvas"]');
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await numbersIn(page, 'target'), [12.5, -18]);
  await page.keyboard.press('Shift+ArrowDown');
  assert.deepEqual(await numbersIn(page, 'target'), [12.5, -23]);
  assert.deepEqual(problems, []);
  await context.close();
});

test('play animates the iterations and the step buttons move one at a time', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  assert.equal(await page.textContent('[data-testid="iteration"]'), 'iteration 5 of 5');
  await page.click('[data-testid="step-back"]');
  await page.click('[data-testid="step-back"]');
  assert.equal(await page.textContent('[data-testid="iteration"]'), 'iteration 3 of 5');
  await page.click('[data-testid="step-forward"]');
  assert.equal(await page.textContent('[data-testid="iteration"]'), 'iteration 4 of 5');
  // Full speed, then play from the start: the counter runs up to the last iteration by itself.
  await page.$eval('[data-testid="speed"]', (el) => { el.value = '60'; el.dispatchEvent(new Event('input', { bubbles: true })); });
  await page.$eval('[data-testid="scrubber"]', (el) => { el.value = '0'; el.dispatchEvent(new Event('input', { bubbles: true })); });
  assert.equal(await page.textContent('[data-testid="iteration"]'), 'iteration 0 of 5');
  await page.click('[data-testid="play"]');
  await page.waitForFunction(() => document.querySelector('[data-testid="iteration"]').textContent === 'iteration 5 of 5', null, { timeout: 5000 });
  assert.equal(await page.textContent('[data-testid="play"]'), '▶ play', 'stops at the last iteration');
  await screenshot(page, 'lab-played');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a limit slider changes the limit; a reversed limit is refused with a message', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const set = (id, v) => page.$eval(`[data-testid="${id}"]`, (el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', { bubbles: true })); }, v);
  await set('limit-mcp-max', 30);
  assert.equal(await page.$eval('[data-testid="limit-mcp-max"]', (el) => el.value), '30');
  await set('limit-pip-min', 20);
  const notice = await page.textContent('[data-testid="notice"]');
  assert.match(notice, /^PIP min: joint PIP: limit \[20\.0°, 0\.0°\] has min above max \(swap them\?\)$/);
  // Nothing was lost: the slider shows the old limit again.
  assert.equal(await page.$eval('[data-testid="limit-pip-min"]', (el) => el.value), '-120');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the robust solver reaches what the report cannot, and says why the report failed', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await page.focus('[data-testid="canvas"]');
  const p = await pagePoint(page, [50, -10]);
  await page.mouse.click(p.x, p.y);
  assert.match(await page.textContent('[data-testid="status"]'), /stuck: singular pose held at a joint limit/);
  await page.selectOption('[data-testid="solver-select"]', 'robust');
  assert.match(await page.textContent('[data-testid="status"]'), /^converged/);
  const far = await pagePoint(page, [95, 0]);
  await page.mouse.click(far.x, far.y);
  assert.match(await page.textContent('[data-testid="status"]'), /^unreachable — nearest reachable point shown/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('choosing the thumb gives two joints and disables the coupled model', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await page.selectOption('[data-testid="finger-select"]', 'thumb');
  assert.equal(await page.$eval('[data-testid="model-select"]', (el) => el.value), 'free');
  assert.equal(await page.$eval('[data-testid="model-select"] option[value="coupled"]', (el) => el.disabled), true);
  const angles = await page.textContent('[data-testid="angles"]');
  assert.match(angles, /^θM = -?\d+\.\d+°, θI = -?\d+\.\d+°$/);
  assert.equal(await page.$$eval('[data-testid^="limit-"]', (els) => els.length), 4);
  await screenshot(page, 'lab-thumb');
  assert.deepEqual(problems, []);
  await context.close();
});
