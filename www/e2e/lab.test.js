// The interactive lab: drag, wall snap, keyboard nudge, playback, limits, solver, finger.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, Lab } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const close = (a, b, tol) => Math.abs(a - b) <= tol;

/** Canvas pixels of the workspace overlay's translucent sky-blue fill. */
function workspacePixels(page) {
  return page.$eval('[data-testid="canvas"]', (canvas) => {
    const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
    let n = 0;
    // 12 % of (86, 180, 233) over white: about (234, 245, 252); where the clean workspace lies
    // over it, 6 % of its violet (105, 0, 255) on top: about (226, 230, 252).
    const near = (i, [r, g, b]) => Math.abs(data[i] - r) <= 4 && Math.abs(data[i + 1] - g) <= 4 && Math.abs(data[i + 2] - b) <= 4;
    for (let i = 0; i < data.length; i += 4) {
      if (near(i, [234, 245, 252]) || near(i, [226, 230, 252])) n++;
    }
    return n;
  });
}

test('dragging the target solves as it moves and the tip follows', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  // Into the object, where the report's solver converges from its start: the solid wall, which
  // would stop the target on the wall line (see solid.test.js), is turned off.
  await page.uncheck('[data-testid="solid-wall"]');
  await lab.drag([20, 0], [40, -30], { hold: true });
  // While dragging, the converged pose is shown at once.
  const [tx, ty] = await lab.target();
  assert.ok(close(tx, 40, 0.5) && close(ty, -30, 0.5), `target ${tx}, ${ty}`);
  const [ex, ey] = await lab.tip();
  assert.ok(close(ex, tx, 0.01) && close(ey, ty, 0.01), `tip ${ex}, ${ey} vs target ${tx}, ${ty}`);
  assert.match(await lab.status(), /^converged after \d+ iterations/);
  await page.mouse.up();
  // On release the iterations replay from the start.
  assert.match(await lab.iteration(), /^iteration 0 of \d+$/);
  await screenshot(page, 'lab-dragged');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a click on the wall line puts the target exactly on it; a drag from there into the object slides along it (the solid wall)', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.clickAt([30, -18.3]);
  const [tx, ty] = await lab.target();
  assert.ok(close(tx, 30, 0.5), `x ${tx}`);
  assert.equal(ty, -18, 'snapped to y = −18 exactly');
  await lab.showLast();
  assert.equal((await lab.tip())[1], -18, 'the tip follows onto the wall');
  await lab.drag([30, -18.2], [45, -30]);
  const [sx, sy] = await lab.target();
  assert.ok(close(sx, 45, 0.5) && sy === -18, `slid to ${sx}, ${sy}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('arrow keys nudge the focused target, Shift by ten times as much', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await page.focus('[data-testid="canvas"]');
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await lab.target(), [12.5, -18]);
  await page.keyboard.press('Shift+ArrowUp');
  assert.deepEqual(await lab.target(), [12.5, -13]);
  // Down again, and once more: the solid wall stops the target on the wall line.
  await page.keyboard.press('Shift+ArrowDown');
  assert.deepEqual(await lab.target(), [12.5, -18]);
  await page.keyboard.press('Shift+ArrowDown');
  assert.deepEqual(await lab.target(), [12.5, -18]);
  assert.deepEqual(problems, []);
  await context.close();
});

test('play animates the iterations and the step buttons move one at a time', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  assert.equal(await lab.iteration(), 'iteration 5 of 5');
  await lab.click('step-back');
  await lab.click('step-back');
  assert.equal(await lab.iteration(), 'iteration 3 of 5');
  await lab.click('step-forward');
  assert.equal(await lab.iteration(), 'iteration 4 of 5');
  // Full speed, then play from the start: the counter runs up to the last iteration by itself.
  // (The speed slider is logarithmic: its last position is the fastest, 200 iterations/s.)
  await lab.setInput('speed', await page.getAttribute('[data-testid="speed"]', 'max'));
  await lab.setInput('scrubber', 0);
  assert.equal(await lab.iteration(), 'iteration 0 of 5');
  // Iteration 0 is the report's start: the straight finger at −30°, tip (67.55, −39.00).
  assert.deepEqual(await lab.tip(), [67.55, -39]);
  await lab.click('play');
  await page.waitForFunction(() => document.querySelector('[data-testid="iteration"]').textContent === 'iteration 5 of 5', null, { timeout: 5000 });
  assert.equal(await page.textContent('[data-testid="play"]'), '▶ play', 'stops at the last iteration');
  await screenshot(page, 'lab-played');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a limit slider changes the limit; a reversed limit is refused with a message', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  const set = (id, v) => lab.setInput(id, v);
  const before = await workspacePixels(page);
  await set('limit-mcp-max', 30);
  const after = await workspacePixels(page);
  assert.ok(after < before * 0.9, `the workspace overlay shrank: ${before} → ${after} pixels`);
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
  const lab = new Lab(page);
  await lab.clickAt([50, -10]);
  assert.match(await lab.status(), /stuck: singular pose held at a joint limit/);
  await lab.select('solver-select', 'robust');
  assert.match(await lab.status(), /^converged/);
  await lab.showLast();
  const [x, y] = await lab.tip();
  const [tx, ty] = await lab.target();
  assert.ok(Math.hypot(x - tx, y - ty) < 0.01 + 0.0015, `tip (${x}, ${y}) within 0.01 mm of (${tx}, ${ty})`);
  await lab.clickAt([90, 0]);
  // With the solid wall the nearest point is the nearest clean one: here the same, the straight finger's tip.
  assert.match(await lab.status(), /^unreachable — no pose within the joint limits reaches \(\S+, \S+\) mm; the tip is at the nearest clean reachable point/);
  await lab.showLast();
  // The nearest reachable point of a target beyond the reach (inside the MCP range) is the
  // straight finger's tip, 78 mm from M in the target's direction.
  const [fx, fy] = await lab.tip();
  const [gx, gy] = await lab.target();
  assert.ok(close(Math.hypot(fx, fy), 78, 0.002), `|tip| = ${Math.hypot(fx, fy)}`);
  // Towards the target: the straight finger is singular, and on that fold the robust solver
  // closes in on the nearest point only slowly (100 steps a start, DlsOptions): seen within
  // 1.8·10⁻⁴ rad; 5·10⁻⁴ rad is 0.04 mm at 78 mm from M.
  assert.ok(close(Math.atan2(fy, fx), Math.atan2(gy, gx), 5e-4), `tip (${fx}, ${fy}) towards target (${gx}, ${gy})`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('choosing the thumb gives two joints and disables the coupled model', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await new Lab(page).select('finger-select', 'thumb');
  assert.equal(await page.$eval('[data-testid="model-select"]', (el) => el.value), 'free');
  assert.equal(await page.$eval('[data-testid="model-select"] option[value="coupled"]', (el) => el.disabled), true);
  const angles = await page.textContent('[data-testid="angles"]');
  assert.match(angles, /^θM = -?\d+\.\d+°, θI = -?\d+\.\d+°$/);
  // Radians on hover: the same angles, converted.
  const title = await page.$eval('[data-testid="angles"]', (el) => el.title);
  const deg = angles.match(/-?\d+\.\d+/g).map(Number);
  const rad = title.match(/-?\d+\.\d+/g).map(Number);
  assert.equal(rad.length, 2);
  rad.forEach((r, i) => assert.ok(Math.abs((r * 180) / Math.PI - deg[i]) < 0.006, `${r} rad vs ${deg[i]}°`));
  assert.equal(await page.$$eval('input[type=range][data-testid^="limit-"]', (els) => els.length), 4);
  await screenshot(page, 'lab-thumb');
  assert.deepEqual(problems, []);
  await context.close();
});
