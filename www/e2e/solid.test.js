// The solid wall (issue 13): a target dragged into the object stops on its surface and the
// robust solver's pose stays out of it; a drag from the target moves it freely; the one-click
// re-solve after the report's solver fails on a reachable target; the setting off restores the
// old behaviour. Poses are checked by forward kinematics written here, from the joint angles
// the page shows (in radians, in the readout's title).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, Lab, shownAngles, traceOf } from './harness.js';
import { joints, LENGTHS } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const WALL = -18;
const close = (a, b, tol) => Math.abs(a - b) <= tol;

/** P, D and E of the report's index finger (39.8, 22.4, 15.8 mm) for the angles the page shows. */
async function jointsShown(page) {
  const q = await shownAngles(page);
  assert.equal(q.length, 3, `angles ${q}`);
  const [, P, D, E] = joints(q, LENGTHS.index);
  return { P, D, E };
}

/** The joints below the wall line, by the FK above (the angles are shown to 10⁻⁶ rad: 0.1 µm slack). */
async function insideByFk(page) {
  const joints = await jointsShown(page);
  return Object.entries(joints).filter(([, at]) => at[1] < WALL - 1e-4).map(([j]) => j);
}

test('a target dragged deep into the object stops on the wall line; the robust solver\'s pose stays clean', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  assert.equal(await page.isChecked('[data-testid="solid-wall"]'), true, 'on by default');
  // The report's solver: the target stops on the surface and the tip touches it, not inside.
  await lab.drag([12, WALL], [29, -49], { steps: 10 });
  const [tx, ty] = await lab.target();
  assert.ok(close(tx, 29, 0.5), `x ${tx}`);
  assert.equal(ty, WALL, 'on the wall line exactly');
  await lab.showLast();
  const [ex, ey] = await lab.tip();
  assert.ok(close(ex, tx, 0.01) && close(ey, WALL, 0.01), `tip ${ex}, ${ey}`);
  // The robust solver, dragged on along and into the object: the target slides along the wall.
  await lab.select('solver-select', 'robust');
  await lab.drag([tx, WALL], [45, -60], { steps: 12 });
  const [sx, sy] = await lab.target();
  assert.ok(close(sx, 45, 0.5) && sy === WALL, `slid to ${sx}, ${sy}`);
  await lab.showLast();
  const joints = await jointsShown(page);
  assert.ok(close(joints.E[0], sx, 0.01) && close(joints.E[1], WALL, 0.01), `tip by FK ${joints.E}`);
  assert.deepEqual(await insideByFk(page), [], `every joint on or above the wall: ${JSON.stringify(joints)}`);
  const trace = await traceOf(page);
  assert.deepEqual(trace.inside_wall.at(-1), [], 'the trace-json hook agrees');
  assert.equal(trace.solid_wall, true);
  assert.match(await lab.status(), /^converged after \d+ iterations/);
  assert.doesNotMatch(await lab.status(), /inside the wall/);
  await screenshot(page, 'solid-dragged-into-the-object');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a drag that starts on the target moves it freely, also off the wall line; a click near the line snaps onto it', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  // The default target sits on the wall line: a drag from it upward lifts it (it used to slide).
  await lab.drag([12, WALL], [20, 0]);
  const [tx, ty] = await lab.target();
  assert.ok(close(tx, 20, 0.5) && close(ty, 0, 0.5), `target ${tx}, ${ty}`);
  // A click near the wall line puts the target exactly on it.
  await lab.clickAt([30, WALL - 0.3]);
  const [cx, cy] = await lab.target();
  assert.ok(close(cx, 30, 0.5) && cy === WALL, `snapped to ${cx}, ${cy}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the report\'s solver fails on a reachable target: the status says which solver reaches it and one click re-solves', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  assert.equal(await page.$('[data-testid="resolve-with"]'), null, 'no re-solve offered on run (1)');
  // From the straight start pose the report's solver is stuck at θP = 0 for (50, −10).
  await page.goto(`${server.url}?target=50,-10`);
  await page.waitForSelector('body[data-ready="true"]');
  const failed = await lab.status();
  assert.match(failed, /^not found after 10 000 iterations — stuck: singular pose/);
  assert.match(failed, /the target is reachable: the robust solver reaches it with no joint inside the wall, and so does the closed form$/);
  const button = await page.waitForSelector('[data-testid="resolve-with"]');
  assert.equal((await button.textContent()).trim(), '↻ re-solve with the robust solver');
  const limitBefore = await page.inputValue('[data-testid="limit-pip-min"]');
  await button.click();
  assert.match(await lab.status(), /^converged after \d+ iterations/);
  assert.equal(await page.inputValue('[data-testid="solver-select"]'), 'robust');
  assert.deepEqual(await lab.target(), [50, -10], 'the target is kept');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index');
  assert.equal(await page.inputValue('[data-testid="limit-pip-min"]'), limitBefore, 'the limits are kept');
  await lab.showLast();
  const joints = await jointsShown(page);
  assert.ok(close(joints.E[0], 50, 0.01) && close(joints.E[1], -10, 0.01), `tip by FK ${joints.E}`);
  assert.deepEqual(await insideByFk(page), []);
  assert.equal(await page.$('[data-testid="resolve-with"]'), null, 'nothing left to offer: the button is gone');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the solid wall off: the target goes into the object and the finger after it, flagged; the link says solid=0', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await page.uncheck('[data-testid="solid-wall"]');
  await lab.drag([12, WALL], [29, -49], { steps: 10 });
  const [tx, ty] = await lab.target();
  assert.ok(close(tx, 29, 0.5) && close(ty, -49, 0.5), `target ${tx}, ${ty}`);
  await lab.showLast();
  const [ex, ey] = await lab.tip();
  assert.ok(close(ex, tx, 0.01) && close(ey, ty, 0.01), `the tip follows into the object: ${ex}, ${ey}`);
  // The penetrations are still said, joint by joint, with depths from the FK here.
  const joints = await jointsShown(page);
  const status = await lab.status();
  const inside = await insideByFk(page);
  // The tip at (29, −49) is inside by the FK here, so the loop below checks at least E.
  assert.ok(inside.includes('E'), `inside by FK: ${inside}`);
  for (const j of inside) {
    assert.ok(status.includes(`${j} ${(WALL - joints[j][1]).toFixed(1)} mm`) || status.includes(`${j} is ${(WALL - joints[j][1]).toFixed(1)} mm`), `${j} in ${status}`);
  }
  assert.match(status, /inside the wall$/);
  assert.ok((await traceOf(page)).inside_wall.at(-1).some((p) => p.joint === 'E'), 'the tip itself is inside');
  await page.waitForFunction(() => location.search.includes('solid=0'));
  // On again: the scene is solved again and the target, typed into the object before, kept.
  await page.check('[data-testid="solid-wall"]');
  assert.deepEqual((await lab.target()).map((v) => Math.round(v)), [29, -49]);
  // The report's solver is the report's algorithm, wall or not: its pose is flagged, not changed.
  assert.match(await lab.status(), /^converged after \d+ iterations .* inside the wall$/);
  // The robust solver: the target is inside the object, and the tip goes to the nearest clean point.
  await lab.select('solver-select', 'robust');
  assert.match(await lab.status(), /^the target \(\S+, \S+\) mm is inside the object \(below the wall line y = -18 mm\); the tip is at the nearest clean reachable point/);
  await lab.showLast();
  assert.deepEqual(await insideByFk(page), []);
  await page.waitForFunction(() => location.search.includes('solid=1'));
  assert.deepEqual(problems, []);
  await context.close();
});

test('a link with a wall line above M is read with a message naming the field, the rule and a hint', async () => {
  const { page, problems, context } = await openPage(browser, `${server.url}?finger=ring&wall=5&target=30,-10&solid=0`);
  const lab = new Lab(page);
  const notices = await page.textContent('[data-testid="read-notices"]');
  assert.ok(notices.includes('wall "5": wall line y = 5 mm: a solid wall must lie below the MCP joint M at y = 0 (h < 0 mm)'), notices);
  assert.ok(notices.includes('e.g. -18'), notices);
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'ring', 'the rest of the scene is kept');
  assert.deepEqual(await lab.target(), [30, -10]);
  assert.equal(await page.isChecked('[data-testid="solid-wall"]'), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the wall controls read well on a projector', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { width: 1024, height: 768 });
  const wall = await page.$('fieldset:has([data-testid="solid-wall"])');
  await wall.scrollIntoViewIfNeeded();
  await screenshot(page, 'solid-controls');
  await wall.screenshot({ path: new URL('./screenshots/solid-wall-fieldset.png', import.meta.url).pathname });
  const toggles = await page.$('[data-testid="show-clean"]');
  assert.ok(await toggles.isVisible());
  assert.deepEqual(problems, []);
  await context.close();
});
