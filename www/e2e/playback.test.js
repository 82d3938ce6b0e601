// Playback that tells the truth (issue 16): where run (2)'s passes start to repeat and the
// jump there, a capped run (1) still closing in, the start the robust solver really uses, the
// logarithmic speed slider and "auto". Expected values are computed here: the report's loop
// for run (2) written out in JavaScript, distances by forward kinematics (geometry.js), the
// robust solver's start from the limit box, the slider's middle as the geometric mean.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, tablePoses, pageHadItsChance, Lab } from './harness.js';
import { LENGTHS, tip } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const K = 2 / 3;
const [L1, L2, L3] = LENGTHS.index;
const deg = (r) => (r * 180) / Math.PI;

/** Run (2) as the report runs it: target (7, −6), from the pose run (1) ended in. */
const RUN2 = 'target=7,-6&start=current&pose=-0.1437613345237769,-2.0357499135343513,0';

/**
 * The report's loop on the coupled index finger (θD = ⅔θP), written out: clamp θM to
 * [−π/3, π/3] and θP to [−2π/3, 0], stop within 0.01 mm, else step by the inverse of the 2×2
 * Jacobian (the pseudo-inverse of a full-rank square matrix). Returns the first pass whose
 * clamped pose the next pass repeats exactly, or null.
 */
function firstRepeatedPass(start, target) {
  let [m, p] = start;
  let previous = null;
  for (let pass = 0; pass < 10000; pass++) {
    m = Math.min(Math.PI / 3, Math.max(-Math.PI / 3, m));
    p = Math.min(0, Math.max((-2 * Math.PI) / 3, p));
    if (previous && previous[0] === m && previous[1] === p) return pass - 1;
    const [a, b, c] = [m, m + p, m + p + K * p];
    const x = L1 * Math.cos(a) + L2 * Math.cos(b) + L3 * Math.cos(c);
    const y = L1 * Math.sin(a) + L2 * Math.sin(b) + L3 * Math.sin(c);
    const [ex, ey] = [target[0] - x, target[1] - y];
    if (Math.hypot(ex, ey) < 0.01) return null;
    // Columns: ∂tip/∂θM, ∂tip/∂θP (θD moves with θP at the rate k).
    const j11 = -L1 * Math.sin(a) - L2 * Math.sin(b) - L3 * Math.sin(c);
    const j21 = L1 * Math.cos(a) + L2 * Math.cos(b) + L3 * Math.cos(c);
    const j12 = -L2 * Math.sin(b) - (1 + K) * L3 * Math.sin(c);
    const j22 = L2 * Math.cos(b) + (1 + K) * L3 * Math.cos(c);
    const det = j11 * j22 - j12 * j21;
    previous = [m, p];
    m += (j22 * ex - j12 * ey) / det;
    p += (-j21 * ex + j11 * ey) / det;
  }
  return null;
}

const shown = async (lab) => (await lab.iteration()).match(/iteration (\d+) of (\d+)/).slice(1).map(Number);

test('run (2): the status and the scrubber say from which pass on it repeats, and the jump lands there', async () => {
  const { page, problems, context } = await openPage(browser, `${server.url}?${RUN2}`);
  const lab = new Lab(page);
  const from = firstRepeatedPass([-0.1437613345237769, -2.0357499135343513], [7, -6]);
  assert.equal(from, 43, 'the issue: the scrubber says "of 43"');
  await lab.showLast();
  assert.deepEqual(await shown(lab), [from, from]);
  assert.match(await lab.status(), new RegExp(`^not found after 10 000 iterations — held at a joint limit.*; from pass ${from} on, every pass repeats the same pose`));
  assert.equal(await lab.text('repeat-note'),
    `passes 0–${from} shown of 10 000; from pass ${from} on, every pass repeats the same pose (passes ${from}–9 999)`);
  assert.ok(await page.isVisible('[data-testid="repeat-note"]'));
  // The note is the scrubber's description.
  assert.equal(await page.getAttribute('[data-testid="scrubber"]', 'aria-describedby'), 'repeat-note');
  // From an early pass, while playing: the jump stops the replay on the repeat's first pass.
  await lab.setInput('scrubber', 5);
  await lab.click('play');
  await lab.click('jump-to-stuck');
  assert.deepEqual(await shown(lab), [from, from]);
  assert.match(await lab.text('play'), /play/);
  // Its pose is the final one: both variables on their lower limits (−60°, −120°).
  const rows = await tablePoses(page);
  assert.ok(Math.abs(rows[from][0] + Math.PI / 3) < 1e-6 && Math.abs(rows[from][1] + (2 * Math.PI) / 3) < 1e-6, `${rows[from]}`);
  await screenshot(page, 'playback-run2-repeats');
  assert.deepEqual(problems, []);
  await context.close();
});

test('run (1) capped at 3 is "still closing in", and has no stall to jump to', async () => {
  const { page, problems, context } = await openPage(browser, `${server.url}?iter=3`);
  const lab = new Lab(page);
  await lab.showLast();
  const status = await lab.status();
  assert.match(status, /^not found after 3 iterations — stopped at the cap after 3 passes, still closing in/);
  assert.doesNotMatch(status, /held|stuck/);
  // The trace itself: each pass nearer to (12, −18) than the one before (forward kinematics here).
  const rows = await tablePoses(page);
  const d = [0, 1, 2].map((n) => { const [x, y] = tip(rows[n], LENGTHS.index); return Math.hypot(x - 12, y + 18); });
  assert.ok(d[2] < d[1] && d[1] < d[0], `${d}`);
  assert.equal(await page.getAttribute('[data-testid="jump-to-stuck"]', 'aria-disabled'), 'true');
  assert.match(await page.getAttribute('[data-testid="jump-to-stuck"]', 'title'), /still closing in/);
  // No repeat to tell of: the note is empty (its line stays, so that the canvas keeps its size).
  assert.equal(await lab.text('repeat-note'), '');
  // (aria-disabled, not disabled: a click still reaches it and says why.)
  await page.$eval('[data-testid="jump-to-stuck"]', (el) => el.click());
  assert.match(await lab.text('notice'), /still closing in/);
  assert.deepEqual(await shown(lab), [2, 2]);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the start menu names the robust solver\'s real start, and its trace begins there', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  const visible = () => page.$eval('[data-testid="start"]', (el) => el.selectedOptions[0].textContent);
  assert.equal(await visible(), "report's (−30°, 0°)");
  await lab.select('solver-select', 'robust');
  // A fifth of the way from the straight finger (−30°, 0°) to the centre (0°, −60°) of the
  // limit box: (−24°, −12°), θD = ⅔·θP.
  const want = [-30 + (0 - -30) / 5, 0 + (-60 - 0) / 5];
  want.push(K * want[1]);
  const text = await visible();
  assert.match(text, /moved off the singularity/);
  // The angles lead the label, within the width the closed menu shows (less its arrow).
  const [shownWidth, room] = await page.$eval('[data-testid="start"]', (el) => {
    const ctx = document.createElement('canvas').getContext('2d');
    ctx.font = getComputedStyle(el).font;
    return [ctx.measureText(el.selectedOptions[0].textContent.split(':')[0]).width, el.clientWidth - 28];
  });
  assert.ok(shownWidth <= room, `the angles take ${shownWidth} px of the menu's ${room} px`);
  const named = [...text.matchAll(/(−?\d+(?:\.\d)?)°/g)].map((m) => Number(m[1].replace('−', '-')));
  assert.deepEqual(named, want.map((v) => Math.round(v * 10) / 10));
  // The first pass (the table shows the rows about the iteration shown).
  await lab.showLast();
  await lab.setInput('scrubber', 0);
  const first = (await tablePoses(page))[0].map(deg);
  first.forEach((v, i) => assert.ok(Math.abs(v - want[i]) < 1e-4, `joint ${i}: ${v}° against ${want[i]}°`));
  await screenshot(page, 'playback-robust-start');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the speed slider is logarithmic; auto plays the robust solver\'s long replay in about 10 s', async () => {
  const { page, problems, context } = await openPage(browser, `${server.url}?${RUN2}`);
  const lab = new Lab(page);
  const rate = async () => Number(await page.getAttribute('[data-testid="speed-rate"]', 'data-rate'));
  const max = Number(await page.getAttribute('[data-testid="speed"]', 'max'));
  await lab.setInput('speed', 0);
  assert.equal(await lab.text('speed-rate'), '0.5 it/s');
  await lab.setInput('speed', max);
  assert.equal(await lab.text('speed-rate'), '200 it/s');
  // Half way along a logarithmic scale: the geometric mean √(0.5 · 200) = 10 it/s.
  await lab.setInput('speed', max / 2);
  assert.ok(Math.abs(await rate() - Math.sqrt(0.5 * 200)) < 1e-9, `${await rate()}`);
  await lab.select('solver-select', 'robust');
  await lab.showLast();
  const [, passes] = await shown(lab);
  assert.ok(passes > 100, `a long replay: ${passes} passes`);
  await page.check('[data-testid="speed-auto"]');
  assert.ok(Math.abs(await rate() - passes / 10) < 1e-9, `auto: ${await rate()} it/s for ${passes} passes`);
  assert.equal(await page.inputValue('[data-testid="speed"]'), String(Math.round((max * Math.log(passes / 10 / 0.5)) / Math.log(400))));
  // Played from the start on the page's own clock: never faster than the rate says (timers do
  // not fire early), and done well within the test's patience.
  await lab.setInput('scrubber', 0);
  await page.waitForFunction(() => /^iteration 0 of/.test(document.querySelector('[data-testid="iteration"]').textContent));
  const took = await page.evaluate(() => new Promise((done) => {
    const counter = document.querySelector('[data-testid="iteration"]');
    const t0 = performance.now();
    document.querySelector('[data-testid="play"]').click();
    const poll = () => {
      const m = counter.textContent.match(/iteration (\d+) of (\d+)/);
      if (m && m[1] === m[2]) done((performance.now() - t0) / 1000); else setTimeout(poll, 20);
    };
    poll();
  }));
  assert.ok(took >= 9.5 && took < 30, `the replay took ${took.toFixed(2)} s of page time`);
  // Moving the slider turns auto off.
  await lab.setInput('speed', 0);
  assert.equal(await page.isChecked('[data-testid="speed-auto"]'), false);
  await pageHadItsChance(page);
  await screenshot(page, 'playback-auto-speed');
  assert.deepEqual(problems, []);
  await context.close();
});
