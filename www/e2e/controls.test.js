// Every control of the lab, by its effect, in Chromium, Firefox and WebKit (engines.js; ENGINES
// picks a subset). Each test sets a value and checks what it must do, with the expected numbers
// computed here: forward kinematics and the Jacobian written out below (geometry.js), the report's
// runs, and identities. Where a pose is asserted, the canvas is read at the phalanges' midpoints
// through the page's own world↔pixel mapping (checkPoseDrawn), so a finger drawn in another pose fails.
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { engineNames, startEngine, pagePoint } from './engines.js';
import { serveDist } from './harness.js';
import { LENGTHS, joints, tip, checkPoseDrawn, canvasPixelsAt } from './geometry.js';
import { captureDownloads } from './downloads.js';

const deg = (d) => (d * Math.PI) / 180;
const L = LENGTHS.index;
// The report's run (1): the coupled index finger (θD = 2/3 θP), target (12, −18), tolerance 0.01 mm.
const K = 2 / 3;
const TARGET = [12, -18];

// ---- In the page (each function is sent as source text: self-contained) ----

/** Sets an input's value and fires the event its handler listens to. */
function setControl({ id, value, event }) {
  const el = document.querySelector(`[data-testid="${id}"]`);
  el.value = String(value);
  el.dispatchEvent(new Event(event, { bubbles: true }));
}
/** What a student sees of the lab, read in one go. */
function readLab() {
  const text = (id) => document.querySelector(`[data-testid="${id}"]`)?.textContent ?? null;
  const canvas = document.querySelector('[data-testid="canvas"]');
  const title = document.querySelector('[data-testid="angles"]').getAttribute('title');
  const rows = [...document.querySelectorAll('[data-testid^="iteration-row-"]')].map((tr) => ({
    pass: Number(tr.dataset.testid.slice('iteration-row-'.length)),
    q: [...tr.querySelectorAll('td[title]')].map((td) => Number(td.title.match(/-?\d+\.\d+/)[0])),
  }));
  const matrix = [...document.querySelectorAll('[data-testid="jacobian-matrix"] tbody tr')]
    .map((tr) => [...tr.querySelectorAll('td')].map((td) => Number(td.textContent)));
  return {
    status: text('status'), iteration: text('iteration'), target: text('target'), residual: text('residual'),
    angles: text('angles'), anglesRad: [...title.matchAll(/= (-?\d+\.\d+) rad/g)].map((m) => Number(m[1])),
    tip: [Number(text('tip-x')), Number(text('tip-y'))], rows, matrix,
    inside: text('inside-wall'), warning: text('singular-warning'),
    det: text('jacobian-det'), manipulability: text('jacobian-manipulability'), singular: text('jacobian-singular-values'),
    frame: Number(canvas.dataset.frame), viewport: canvas.dataset.viewport.split(',').map(Number),
    trace: JSON.parse(text('trace-json')), notice: text('notice'), playing: text('play').includes('pause'),
    search: location.search,
  };
}

// ---- Computed here ----

/** The Jacobian of the tip in the joint angles q (mm/rad): column i is ẑ × (E − joint i). */
function jacobian(q, lengths) {
  const j = joints(q, lengths);
  const e = j.at(-1);
  return [lengths.map((_, i) => -(e[1] - j[i][1])), lengths.map((_, i) => e[0] - j[i][0])];
}
/** The singular values of a 2×n matrix, from the eigenvalues of A·Aᵀ (2×2, closed form). */
function singularValues(a) {
  const dot = (u, v) => u.reduce((s, x, i) => s + x * v[i], 0);
  const [p, r, s] = [dot(a[0], a[0]), dot(a[0], a[1]), dot(a[1], a[1])];
  const mean = (p + s) / 2;
  const spread = Math.hypot((p - s) / 2, r);
  return [Math.sqrt(mean + spread), Math.sqrt(Math.max(0, mean - spread))];
}
const numbers = (text) => (text.match(/-?\d+(\.\d+)?/g) ?? []).map(Number);
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
const near = (a, b, tol) => Math.abs(a - b) <= tol;

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

for (const name of engineNames()) {
  describe(`every control in ${name}`, () => {
    let engine;
    let tab;
    before(async () => { engine = await startEngine(name); tab = await engine.open(server.url); });
    after(async () => { await tab?.close(); await engine?.close(); });

    const lab = () => tab.eval(readLab);
    const set = (id, value, event = 'input') => tab.eval(setControl, { id, value, event });
    /** The speed slider's position for `rate` iterations/s: logarithmic over 0.5–200 it/s in 100 steps. */
    const speedAt = (rate) => Math.round((100 * Math.log(rate / 0.5)) / Math.log(200 / 0.5));
    /** Opens a scene from its link query: a link sets every field it names and the rest to the
     * report's scene (an empty query would restore the scene kept in the browser instead). */
    async function open(query = '') {
      await tab.goto(`${server.url}?${query.includes('finger=') ? query : `finger=index&${query}`}`);
      tab.problems.length = 0;
      // The page replays the iterations on load: stop, so that each test chooses what is shown.
      if ((await lab()).playing) await tab.click('[data-testid="play"]');
      return lab();
    }
    /** Waits until the lab satisfies `predicate` (run here on each reading), then returns the reading. */
    async function until(predicate, what, timeout = 10000) {
      const start = Date.now();
      let seen;
      for (;;) {
        seen = await lab();
        if (predicate(seen)) return seen;
        if (Date.now() - start > timeout) assert.fail(`timed out waiting for ${what}; last seen: ${JSON.stringify({ ...seen, rows: seen.rows.length, trace: seen.trace.length })}`);
        await tab.eval(() => new Promise((ok) => requestAnimationFrame(() => ok())));
      }
    }
    /** Stops any replay and shows the last iteration (the scrubber clamps to the trace); returns the lab then. */
    async function showLast() {
      if ((await lab()).playing) await tab.click('[data-testid="play"]');
      await set('scrubber', 1e9);
      return until((r) => r.iteration === `iteration ${r.trace.length - 1} of ${r.trace.length - 1}` && r.rows.some((row) => row.pass === r.trace.length - 1), 'the last iteration shown');
    }
    /** The canvas draws `q` (angles in rad) and none of `others`: at least after the frame `after`. */
    async function assertDrawn(q, lengths, others, after) {
      await until((s) => s.frame > after, `a frame after frame ${after}`);
      const failures = await checkPoseDrawn((fn, arg) => tab.eval(fn, arg), q, lengths, others);
      assert.deepEqual(failures, [], `the canvas in ${name}`);
    }
    const noProblems = () => assert.deepEqual(tab.problems, [], `problems in ${name}`);

    test('the joint-angle sliders pose the free finger: tip, angles, drawing and Jacobian follow', async () => {
      await open('model=free');
      const q = [deg(-30), deg(-45), deg(-20)];
      const before = (await lab()).frame;
      for (const [j, d] of [-30, -45, -20].entries()) await set(`angle-${j}`, d);
      const s = await until((r) => r.anglesRad.length === 3 && near(r.anglesRad[2], q[2], 1e-6), 'the pose (−30°, −45°, −20°)');
      assert.deepEqual(s.anglesRad.map((a) => Number(a.toFixed(5))), q.map((a) => Number(a.toFixed(5))));
      assert.deepEqual(numbers(s.angles), [-30, -45, -20], 'the angles readout in degrees');
      const e = tip(q, L);
      assert.ok(near(s.tip[0], e[0], 5e-4) && near(s.tip[1], e[1], 5e-4), `tip ${s.tip} vs forward kinematics ${e}`);
      // The residual is the tip's distance to the target (12, −18), 4 decimals.
      assert.ok(near(numbers(s.residual)[0], dist(e, TARGET), 5e-5 + 1e-9), `residual ${s.residual} vs ${dist(e, TARGET)}`);
      // J in mm/rad (3 decimals), its singular values and the manipulability √det(J Jᵀ) = σ₁σ₂.
      const jac = jacobian(q, L);
      jac.forEach((row, r) => row.forEach((v, c) => assert.ok(near(s.matrix[r][c], v, 5e-4 + 1e-9), `J[${r}][${c}] = ${s.matrix[r][c]} vs ${v}`)));
      const [s1, s2] = singularValues(jac);
      const [r1, r2, ratio] = numbers(s.singular);
      assert.ok(near(r1, s1, 5e-4) && near(r2, s2, 5e-4) && near(ratio, s2 / s1, 5e-4), `σ ${s.singular} vs ${s1}, ${s2}`);
      assert.ok(near(numbers(s.manipulability)[0], s1 * s2, 5e-4 + 1e-9 * s1 * s2), `w ${s.manipulability} vs ${s1 * s2}`);
      assert.equal(s.warning, '', 'σ₂/σ₁ = 0.23: not near singular');
      // The inside-wall readout: each joint below the wall line y = −18 mm, with its depth (3 decimals).
      const below = joints(q, L).slice(1).map((p, i) => ['P', 'D', 'E'][i] + ' ' + (-18 - p[1]).toFixed(3) + ' mm').filter((_, i) => joints(q, L)[i + 1][1] < -18);
      assert.equal(s.inside, below.join(', '), 'the joints inside the wall');
      await assertDrawn(q, L, [], before);
      // The straight finger is singular: σ₂ = 0, w = 0, and the page warns.
      for (const j of [0, 1, 2]) await set(`angle-${j}`, 0);
      const straight = await until((r) => r.anglesRad.every((a) => a === 0), 'the straight finger');
      // J = [[0, 0, 0], [MP + PD + DE, PD + DE, DE]]: σ₁ is that row's length, σ₂ = 0.
      const sigma1 = Math.hypot(L[0] + L[1] + L[2], L[1] + L[2], L[2]);
      assert.deepEqual(numbers(straight.singular), [Number(sigma1.toFixed(3)), 0, 0]);
      assert.match(straight.warning, /near a singular pose/);
      assert.equal(numbers(straight.manipulability)[0], 0);
      noProblems();
    });

    test('on the coupled finger the θP slider moves θD = k·θP with it, and det J is of the two variables', async () => {
      await open('model=coupled');
      await set('angle-0', -10);
      await set('angle-1', -60);
      const s = await until((r) => near(r.anglesRad[1], deg(-60), 1e-6) && near(r.anglesRad[0], deg(-10), 1e-6), 'the pose (−10°, −60°)');
      const q = [deg(-10), deg(-60), K * deg(-60)];
      assert.ok(near(s.anglesRad[2], q[2], 1e-6), `θD ${s.anglesRad[2]} = 2/3 θP ${q[2]}`);
      const e = tip(q, L);
      assert.ok(near(s.tip[0], e[0], 5e-4) && near(s.tip[1], e[1], 5e-4), `tip ${s.tip} vs ${e}`);
      // The variables' Jacobian: ∂E/∂θM, and ∂E/∂θP + k ∂E/∂θD; det of that 2×2.
      const jq = jacobian(q, L);
      const jv = jq.map((row) => [row[0], row[1] + K * row[2]]);
      const det = jv[0][0] * jv[1][1] - jv[0][1] * jv[1][0];
      assert.ok(near(numbers(s.det)[0], det, 5e-4 + 1e-9 * Math.abs(det)), `det J ${s.det} vs ${det}`);
      jv.forEach((row, r) => row.forEach((v, c) => assert.ok(near(s.matrix[r][c], v, 5e-4 + 1e-9), `J[${r}][${c}]`)));
      noProblems();
    });

    test('k typed in: k = 1 makes θD equal θP in the solved pose', async () => {
      await open('model=coupled');
      await tab.type('[data-testid="coupling"]', '1');
      await tab.key('Tab');
      await until((r) => /[?&]k=1(&|$)/.test(r.search), 'k = 1 in the scene');
      const s = await showLast();
      const [m, p, d] = s.anglesRad;
      assert.ok(near(d, p, 1e-6) && p !== 0, `θD ${d} = θP ${p}`);
      const e = tip([m, p, p], L);
      assert.ok(near(s.tip[0], e[0], 5e-4 + 1e-4) && near(s.tip[1], e[1], 5e-4 + 1e-4), `tip ${s.tip} vs ${e}`);
      noProblems();
    });

    test('tolerance typed in: 0.001 mm takes more iterations than 0.01 mm and ends within 0.001 mm', async () => {
      const before = await open('');
      assert.equal(before.iteration, 'iteration 5 of 5', 'run (1): 5 iterations at 0.01 mm');
      await tab.type('[data-testid="tolerance"]', '0.001');
      await tab.key('Tab');
      await until((r) => r.search.includes('tol=0.001'), 'tolerance 0.001 in the scene');
      const s = await showLast();
      const n = s.trace.length - 1;
      assert.ok(n > 5, `${n} iterations`);
      const last = s.rows.find((r) => r.pass === n);
      const e = tip([last.q[0], last.q[1], last.q[2]], L);
      assert.ok(dist(e, TARGET) < 0.001, `the last pose's tip is ${dist(e, TARGET)} mm from the target`);
      noProblems();
    });

    test('a value typed during a replay is kept as typed: the ticks do not overwrite the field', async () => {
      // Run (2) from the report's guess, capped at 300 passes: a fixed point from pass 47, so 48
      // iterations to replay; at 5 it/s (the clock keeps its rate however busy the machine)
      // about 10 s of ticks, one every 200 ms, so some fall between the keys below.
      await open('target=7,-6&iter=300');
      await set('speed', speedAt(5));
      await set('scrubber', 0);
      await tab.click('[data-testid="play"]');
      await until((r) => r.playing, 'the replay');
      // One key a frame or two, so that ticks fall between the keys.
      await tab.type('[data-testid="tolerance"]', '0');
      for (const key of '.001') {
        await tab.eval(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok()))));
        await tab.key(key);
      }
      const typed = await tab.eval(() => document.querySelector('[data-testid="tolerance"]').value);
      const s = await lab();
      assert.ok(s.playing, 'the replay was still running while the keys were typed');
      assert.equal(typed, '0.001', 'the field holds what was typed');
      await tab.key('Tab');
      await until((r) => r.search.includes('tol=0.001'), 'tolerance 0.001 in the scene');
      noProblems();
    });

    test('the iteration cap typed in: 3 stops run (1) after 3 passes, short of the tolerance', async () => {
      await open('');
      await tab.type('[data-testid="max-iterations"]', '3');
      await tab.key('Tab');
      await until((r) => r.search.includes('iter=3&'), 'cap 3 in the scene');
      const s = await showLast();
      // The report's loop checks the tolerance at the top of each pass: three passes see q0, q1, q2.
      assert.equal(s.trace.length, 3, 'passes 0, 1, 2');
      const last = s.rows.find((r) => r.pass === 2);
      assert.ok(dist(tip(last.q, L), TARGET) > 0.01, 'not converged after 3 passes');
      assert.match(s.status, /^not found after 3 iterations/);
      noProblems();
    });

    test('the start menu: run (2) from the report\'s guess starts at (−30°, 0°, 0°), from the current pose at that pose, and the traces differ', async () => {
      // Run (2): target (7, −6), from the pose run (1) ended in.
      const run2 = 'target=7,-6&start=current&pose=-0.1437613345237769,-2.0357499135343513,0';
      const current = await open(run2);
      const first = current.rows.find((r) => r.pass === 0).q;
      assert.ok(near(first[0], -0.143761, 1e-6) && near(first[1], -2.03575, 1e-5), `from the current pose: ${first}`);
      await set('start', 'report', 'change');
      const s = await until((r) => r.search.includes('start=report'), 'start=report');
      const guess = s.rows.find((r) => r.pass === 0).q;
      assert.deepEqual(guess, [Number((-Math.PI / 6).toFixed(6)), 0, 0], 'the report\'s guess θM = −30°, θP = θD = 0');
      assert.notDeepEqual(s.trace.tips, current.trace.tips, 'another start, another trace');
      noProblems();
    });

    test('the solver menu: the robust solver and the closed form reach run (1)\'s target; the closed form in one step', async () => {
      // With the wall not solid: run (1)'s target is reachable only with D inside the wall.
      const report = await open('solid=0');
      await set('solver-select', 'robust', 'change');
      await until((r) => r.search.includes('solver=robust'), 'solver=robust');
      const robust = await showLast();
      assert.notDeepEqual(robust.trace.tips, report.trace.tips);
      const last = robust.rows.at(-1).q;
      assert.ok(dist(tip(last, L), TARGET) < 0.01 + 1e-4, `robust: ${dist(tip(last, L), TARGET)} mm`);
      await set('solver-select', 'closed', 'change');
      await until((r) => r.search.includes('solver=closed'), 'solver=closed');
      const closed = await showLast();
      const q = closed.anglesRad;
      assert.ok(near(q[2], K * q[1], 1e-6), 'the coupled pose');
      assert.ok(dist(tip(q, L), TARGET) < 1e-4, `closed form: ${dist(tip(q, L), TARGET)} mm`);
      noProblems();
    });

    test('the finger menu: each finger is drawn and solved with its own phalanx lengths; the thumb has two joints', async () => {
      await open('');
      for (const finger of ['middle', 'ring', 'little', 'thumb']) {
        const before = (await lab()).frame;
        await set('finger-select', finger, 'change');
        await until((r) => r.search.includes(`finger=${finger}`), `finger=${finger}`);
        const s = await showLast();
        const q = s.anglesRad;
        assert.equal(q.length, LENGTHS[finger].length, `${finger}: one angle per joint`);
        const e = tip(q, LENGTHS[finger]);
        assert.ok(near(s.tip[0], e[0], 5e-4 + 1e-5) && near(s.tip[1], e[1], 5e-4 + 1e-5), `${finger}: tip ${s.tip} vs ${e}`);
        await assertDrawn(q, LENGTHS[finger], [], before);
      }
      noProblems();
    });

    test('the model menu: free has three joint sliders and θD independent; coupled two', async () => {
      await open('model=coupled');
      assert.equal(await tab.eval(() => document.querySelectorAll('[data-testid^="angle-"]').length), 2);
      await set('model-select', 'free', 'change');
      await until((r) => r.search.includes('model=free'), 'model=free');
      assert.equal(await tab.eval(() => document.querySelectorAll('[data-testid^="angle-"]').length), 3);
      await set('angle-2', -33);
      const s = await until((r) => near(r.anglesRad[2], deg(-33), 1e-6), 'θD = −33°');
      const e = tip(s.anglesRad, L);
      assert.ok(near(s.tip[0], e[0], 5e-4 + 1e-5) && near(s.tip[1], e[1], 5e-4 + 1e-5));
      assert.ok(!near(s.anglesRad[2], K * s.anglesRad[1], 1e-3), 'θD no longer follows θP');
      noProblems();
    });

    test('the joint-limit sliders: each narrows its own joint; the solve and the angle slider respect it', async () => {
      // Free model, so that each of MCP, PIP and DIP is its own variable.
      await open('model=free');
      const cases = [['limit-mcp-min', 0, -5], ['limit-pip-min', 1, -70], ['limit-dip-max', 2, -10]];
      for (const [id, joint, d] of cases) {
        await set(id, d);
        // The link lists min, max of each joint in radians.
        const bound = id.endsWith('min') ? 2 * joint : 2 * joint + 1;
        const limits = (r) => (new URLSearchParams(r.search).get('lim') ?? '').split(',').map(Number);
        await until((r) => near(limits(r)[bound], deg(d), 1e-12), `${id} = ${d}° in the link's lim[${bound}]`);
        const s = await showLast();
        const slider = await tab.eval((j) => { const el = document.querySelector(`[data-testid="angle-${j}"]`); return [Number(el.min), Number(el.max)]; }, joint);
        assert.ok(near(id.endsWith('min') ? slider[0] : slider[1], d, 1e-9), `angle-${joint}'s range ${slider}`);
        const q = s.anglesRad;
        assert.ok(id.endsWith('min') ? q[joint] >= deg(d) - 1e-9 : q[joint] <= deg(d) + 1e-9, `joint ${joint} at ${q[joint]} within ${d}°`);
      }
      // The other joints' limits are the report's (MCP ±60°, PIP and DIP [−120°, 0]) except those set.
      const lim = new URLSearchParams((await lab()).search).get('lim').split(',').map(Number);
      const expected = [deg(-5), deg(60), deg(-70), 0, deg(-120), deg(-10)];
      lim.forEach((v, i) => assert.ok(near(v, expected[i], 1e-12), `lim[${i}] = ${v} vs ${expected[i]}`));
      noProblems();
    });

    test('the exact limit entries: −2π/3 typed as -120 or -2.0944rad is set exactly; a bad entry is refused and the kept value shown', async () => {
      await open('model=free');
      const entry = '[data-testid="limit-pip-min-entry"]';
      const value = () => tab.eval((sel) => document.querySelector(sel).value, entry);
      const lim = (r) => (new URLSearchParams(r.search).get('lim') ?? '').split(',').map(Number);
      const commit = async (text) => { await tab.type(entry, text); await tab.key('Tab'); };
      // Degrees first (off the slider's 1° grid), then radians with rad, then −120° = −2π/3.
      await commit('-90.5');
      await until((r) => near(lim(r)[2], deg(-90.5), 1e-12), 'PIP min = −90.5° in the link');
      await commit('-2.0944rad');
      let s = await until((r) => near(lim(r)[2], -2.0944, 1e-12), 'PIP min = −2.0944 rad in the link');
      assert.equal(await value(), ((-2.0944 * 180) / Math.PI).toFixed(4), 'the entry shows the limit in degrees, to 4 decimals');
      await commit('-120');
      s = await until((r) => near(lim(r)[2], -2 * Math.PI / 3, 1e-15), 'PIP min = −2π/3 in the link');
      assert.equal(await value(), '-120');
      assert.equal(await tab.eval(() => document.querySelector('[data-testid="limit-pip-min"]').value), '-120', 'the slider follows');
      assert.equal(await tab.eval(() => document.querySelector('[data-testid="angle-1"]').min), '-120.0', 'the θP slider spans the limit');
      // A bad entry: refused with a message naming the input, the rule and a hint; the limit is kept and shown again.
      await commit('-2π/3');
      s = await until((r) => (r.notice ?? '').includes('PIP min'), 'a notice for the bad entry');
      assert.match(s.notice, /PIP min "-2π\/3": is not an angle \(write degrees like -120, or radians with rad like -2\.0944rad\)/, s.notice);
      assert.ok(near(lim(s)[2], -2 * Math.PI / 3, 1e-15), `the limit kept: ${lim(s)[2]}`);
      await tab.waitFor((sel) => document.querySelector(sel).value === '-120', entry);
      // A reversed one (min above the max 0°): refused by the rule min ≤ max, the kept value shown again.
      await commit('10');
      s = await until((r) => /PIP min/.test(r.notice ?? '') && /min above max/.test(r.notice ?? ''), 'a notice for min above max');
      assert.ok(near(lim(s)[2], -2 * Math.PI / 3, 1e-15));
      await tab.waitFor((sel) => document.querySelector(sel).value === '-120', entry);
      noProblems();
    });

    test('the scrubber and the step buttons: the counter and the drawn finger follow, and no other iteration is drawn', async () => {
      const s0 = await open('');
      const n = s0.trace.length - 1;
      const poseOf = (s, k) => s.rows.find((r) => r.pass === k).q;
      const others = (s, k) => s.rows.filter((r) => r.pass !== k).map((r) => r.q);
      for (const k of [0, Math.floor(n / 2), n]) {
        const before = (await lab()).frame;
        await set('scrubber', k);
        const s = await until((r) => r.iteration === `iteration ${k} of ${n}`, `iteration ${k}`);
        await assertDrawn(poseOf(s, k), L, others(s, k), before);
      }
      // From the last: back one step, back again, forward one.
      for (const [button, k] of [['step-back', n - 1], ['step-back', n - 2], ['step-forward', n - 1]]) {
        const before = (await lab()).frame;
        await tab.click(`[data-testid="${button}"]`);
        const s = await until((r) => r.iteration === `iteration ${k} of ${n}`, `${button} → iteration ${k}`);
        await assertDrawn(poseOf(s, k), L, others(s, k), before);
      }
      noProblems();
    });

    test('play replays the iterations to the last, at the speed set', async () => {
      await open('');
      /** The intervals (ms) between the first `count` changes of the counter's text after play. */
      const intervals = async (speed, count) => {
        await set('scrubber', 0);
        await set('speed', speedAt(speed));
        await until((r) => r.iteration.startsWith('iteration 0 ') && r.search.length > 0, 'iteration 0');
        await tab.eval(() => {
          window.__ticks = [];
          const counter = document.querySelector('[data-testid="iteration"]');
          let text = counter.textContent;
          window.__observer?.disconnect();
          window.__observer = new MutationObserver(() => {
            if (counter.textContent !== text) { text = counter.textContent; window.__ticks.push(performance.now()); }
          });
          window.__observer.observe(counter, { childList: true, characterData: true, subtree: true });
        });
        await tab.click('[data-testid="play"]');
        const ticks = await tab.waitFor((c) => window.__ticks.length >= c && window.__ticks, count + 1, { timeout: 20000 });
        return ticks.slice(1, count + 1).map((t, i) => t - ticks[i]);
      };
      const fast = await intervals(10, 2);
      const s = await until((r) => !r.playing, 'the replay to end');
      assert.equal(s.iteration, `iteration ${s.trace.length - 1} of ${s.trace.length - 1}`);
      await assertDrawn(s.rows.at(-1).q, L, s.rows.slice(0, -1).map((r) => r.q), -1);
      // 0.5 it/s is a step every 2 s: never faster than 1.5 s (a busy machine only makes it
      // slower), and 10 it/s (100 ms a step) at least twice as fast even on a loaded machine.
      const slow = await intervals(0.5, 1);
      await tab.click('[data-testid="play"]');
      assert.ok(slow[0] >= 1500, `a step at 0.5 it/s took ${slow[0]} ms`);
      assert.ok(2 * Math.max(...fast) < slow[0], `0.5 it/s (${slow[0]} ms) vs 10 it/s (${fast} ms)`);
      noProblems();
    });

    test('a drag of the target on the canvas solves there; a click on the wall snaps onto it; the arrow keys nudge', async () => {
      await open('solid=0');
      const a = await pagePoint(tab, [12, -18]);
      const b = await pagePoint(tab, [40, -30]);
      await tab.pointer([{ type: 'move', x: a.x, y: a.y }, { type: 'down' }, { type: 'move', x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 }, { type: 'move', x: b.x, y: b.y }, { type: 'up' }]);
      let s = await until((r) => numbers(r.target)[0] > 30, 'the target to follow the drag');
      const [tx, ty] = numbers(s.target);
      assert.ok(near(tx, 40, 0.5) && near(ty, -30, 0.5), `dropped at ${tx}, ${ty}`);
      const last = s.trace.tips.at(-1);
      assert.ok(dist(last, [tx, ty]) < 0.01, 'the solve ends at the target');
      const w = await pagePoint(tab, [30, -18.3]);
      await tab.pointer([{ type: 'move', x: w.x, y: w.y }, { type: 'down' }, { type: 'up' }]);
      s = await until((r) => numbers(r.target)[1] === -18, 'the target on the wall');
      assert.ok(near(numbers(s.target)[0], 30, 0.5));
      await tab.eval(() => document.querySelector('[data-testid="canvas"]').focus());
      const x0 = numbers(s.target)[0];
      await tab.key('ArrowRight');
      s = await until((r) => numbers(r.target)[0] !== x0, 'the nudge');
      assert.ok(near(numbers(s.target)[0], x0 + 0.5, 1e-3), `${x0} + 0.5 mm`);
      noProblems();
    });

    test('the solid-wall switch: a target dragged into the wall stops on its surface, or goes in when off', async () => {
      // From (40, −5) above the wall, straight down to (40, −30) inside it.
      const drag = async () => {
        const a = await pagePoint(tab, [40, -5]);
        const b = await pagePoint(tab, [40, -30]);
        await tab.pointer([{ type: 'move', x: a.x, y: a.y }, { type: 'down' }, { type: 'move', x: a.x, y: (a.y + b.y) / 2 }, { type: 'move', x: b.x, y: b.y }, { type: 'up' }]);
        return until((r) => numbers(r.target)[1] < -10, 'the target to follow the drag');
      };
      await open('solid=1&target=40,-5');
      let s = await drag();
      assert.ok(near(numbers(s.target)[0], 40, 0.5) && numbers(s.target)[1] === -18, `solid: stopped on the wall line at ${s.target}`);
      await open('solid=1&target=40,-5');
      await tab.click('[data-testid="solid-wall"]');
      await until((r) => r.search.includes('solid=0'), 'solid=0 in the link');
      s = await drag();
      assert.ok(near(numbers(s.target)[1], -30, 0.5), `not solid: the target goes in, to ${s.target}`);
      noProblems();
    });

    test('the workspace and clean-workspace switches show and hide their fills', async () => {
      await open('');
      // The tip of (40°, −60°, −40°) is reachable with no joint inside the wall: in both regions,
      // away from the finger shown and the labels. The fills are translucent over white: the
      // reachable one 12 % of sky blue (86, 180, 233), the clean one 6 % of violet (105, 0, 255)
      // (src/render/). The median of the 5×5 pixels there (clear of the clean fill's hatching)
      // must be the nearest of the four blends to the one the switches ask for.
      const point = tip([deg(40), deg(-60), deg(-40)], L);
      const over = (under, colour, alpha) => under.map((u, i) => u + alpha * (colour[i] - u));
      const white = [255, 255, 255];
      const reachable = over(white, [86, 180, 233], 0.12);
      const blends = { none: white, reachable, clean: over(white, [105, 0, 255], 0.06), both: over(reachable, [105, 0, 255], 0.06) };
      const shown = async () => {
        const { pixels } = (await tab.eval(canvasPixelsAt, { points: [point], r: 2 }))[0];
        const median = [0, 1, 2].map((k) => pixels.map((p) => p[k]).sort((x, y) => x - y)[12]);
        const [name, far] = Object.entries(blends).map(([n, c]) => [n, Math.hypot(...c.map((v, i) => v - median[i]))]).sort((x, y) => x[1] - y[1])[0];
        return { name, far, median };
      };
      const expect = async (want, what) => {
        const got = await shown();
        assert.ok(got.name === want && got.far < 8, `${what}: the fill is ${JSON.stringify(got)}, not ${want} ${blends[want].map(Math.round)}`);
      };
      const toggle = async (id) => {
        const f = (await lab()).frame;
        await tab.click(`[data-testid="${id}"]`);
        await until((r) => r.frame > f, `a frame after ${id}`);
      };
      await expect('both', 'both switches on');
      await toggle('workspace-toggle');
      await expect('clean', 'the clean workspace only');
      await toggle('show-clean');
      await expect('none', 'both off');
      await toggle('workspace-toggle');
      await expect('reachable', 'the reachable workspace only');
      noProblems();
    });

    test('the zoom buttons halve and double the view about its centre; fit restores it; the finger stays where it is drawn', async () => {
      const s0 = await open('');
      const side = (v) => v[1] - v[0];
      const centre = (v) => [(v[0] + v[1]) / 2, (v[2] + v[3]) / 2];
      await tab.click('[data-testid="zoom-in"]');
      const s1 = await until((r) => r.viewport[0] !== s0.viewport[0], 'zoom in');
      assert.ok(near(side(s1.viewport), side(s0.viewport) / 2, 1e-9 * side(s0.viewport)), `side ${side(s1.viewport)}`);
      assert.ok(dist(centre(s1.viewport), centre(s0.viewport)) < 1e-9 * side(s0.viewport));
      await assertDrawn(s1.anglesRad, L, [], s0.frame);
      await tab.click('[data-testid="zoom-out"]');
      const s2 = await until((r) => side(r.viewport) > side(s1.viewport) * 1.5, 'zoom out');
      assert.ok(near(side(s2.viewport), side(s0.viewport), 1e-9 * side(s0.viewport)), `back to ${side(s2.viewport)}`);
      await tab.click('[data-testid="zoom-in"]');
      await tab.click('[data-testid="zoom-in"]');
      await until((r) => side(r.viewport) < side(s0.viewport) / 3, 'zoom in twice');
      await tab.click('[data-testid="zoom-fit"]');
      const s3 = await until((r) => near(side(r.viewport), side(s0.viewport), 1e-9 * side(s0.viewport)), 'fit');
      s3.viewport.slice(0, 4).forEach((v, i) => assert.ok(near(v, s0.viewport[i], 1e-9 * side(s0.viewport))));
      noProblems();
    });

    test('the wall sequence: waypoints leave the wall by the report\'s 0.028597 mm; sliding stays on it to 10⁻⁹ mm', async () => {
      await open('');
      await set('wall-sequence-mode', 'waypoints', 'change');
      await tab.click('[data-testid="wall-sequence"]');
      let s = await until((r) => r.search.includes('seq='), 'the wall sequence');
      const off = (tips) => Math.max(...tips.map(([, y]) => Math.abs(y + 18)));
      const xs = (tips) => tips.map(([x]) => x);
      assert.ok(near(off(s.trace.tips), 0.028597, 5e-7), `waypoints leave the wall by ${off(s.trace.tips)} mm`);
      assert.ok(Math.min(...xs(s.trace.tips)) < 12.01 && Math.max(...xs(s.trace.tips)) > 17.99, 'x from 12 to 18');
      await set('wall-sequence-mode', 'cartesian', 'change');
      await tab.click('[data-testid="wall-sequence"]');
      s = await until((r) => r.search.includes('seq=cartesian'), 'the sliding sequence');
      assert.ok(off(s.trace.tips) < 1e-9, `sliding leaves the wall by ${off(s.trace.tips)} mm`);
      noProblems();
    });

    test('reset returns to the report\'s scene; help opens and closes; a lesson sets its scene and closes', async () => {
      await open('finger=ring&model=free&target=30,10');
      await tab.click('[data-testid="reset-scene"]');
      let s = await until((r) => r.search.includes('finger=index') && r.search.includes('target=12,-18'), 'the report\'s scene');
      assert.match(s.status, /^converged after 5 iterations/);
      await tab.click('[data-testid="help-open"]');
      assert.equal(await tab.waitFor(() => document.querySelector('[data-testid="help"]')?.checkVisibility?.() ?? (document.querySelector('[data-testid="help"]').offsetParent !== null)), true);
      await tab.click('[data-testid="help-close"]');
      await tab.waitFor(() => !(document.querySelector('[data-testid="help"]')?.checkVisibility?.() ?? (document.querySelector('[data-testid="help"]').offsetParent !== null)));
      await tab.click('[data-testid="lesson-run2"]');
      s = await until((r) => r.search.includes('target=7,-6'), 'run (2)');
      assert.match(s.status, /^not found after 10 000 iterations/);
      assert.ok(await tab.eval(() => !!document.querySelector('[data-testid="lesson-card"]')), 'the card is open');
      await tab.click('[data-testid="lesson-close"]');
      await tab.waitFor(() => !document.querySelector('[data-testid="lesson-card"]'));
      noProblems();
    });

    test('undo brings back the scene reset replaced, by its button and by Ctrl+Z; redo resets again', async () => {
      const undoText = () => tab.eval(() => document.querySelector('[data-testid="undo"]').textContent.trim());
      await open('finger=ring&model=free&target=30,10');
      const ring = (r) => r.search.includes('finger=ring') && r.search.includes('model=free') && r.search.includes('target=30,10');
      const index = (r) => r.search.includes('finger=index') && r.search.includes('target=12,-18');
      await tab.click('[data-testid="reset-scene"]');
      await until(index, 'the report\'s scene');
      assert.equal(await undoText(), '↶ undo reset');
      await tab.click('[data-testid="undo"]');
      await until(ring, 'the ring finger\'s scene again, by the button');
      assert.deepEqual(await tab.eval(() => ['finger-select', 'model-select'].map((id) => document.querySelector(`[data-testid="${id}"]`).value)), ['ring', 'free']);
      await tab.click('[data-testid="redo"]');
      await until(index, 'the reset again, by redo');
      await tab.key('Control+z');
      await until(ring, 'the ring finger\'s scene again, by Ctrl+Z');
      noProblems();
    });

    test('the exports: CSV and JSON carry every pass with the table\'s angles; the scene file opens the scene again', async () => {
      const s = await open('');
      await tab.eval(captureDownloads);
      for (const id of ['export-csv', 'export-json', 'export-scene', 'export-png']) await tab.click(`[data-testid="${id}"]`);
      const files = await tab.waitFor(async () => window.__downloads.length === 4 && Promise.all(window.__downloads));
      const file = (re) => files.find((f) => re.test(f.download))?.body ?? assert.fail(`no file ${re} in ${files.map((f) => f.download)}`);
      // CSV: a header, then pass, the joint angles (rad), tip and error; the angles match the table's.
      const csv = file(/trace.*\.csv$/).trim().split('\n');
      assert.equal(csv.length, 1 + s.trace.length, 'a header and one row per pass');
      const json = JSON.parse(file(/trace.*\.json$/));
      assert.equal(json.trace.length, s.trace.length);
      s.rows.forEach((row) => {
        const cells = csv[1 + row.pass].split(',').map(Number);
        const fromJson = json.trace[row.pass].q_rad;
        row.q.forEach((a, i) => {
          assert.ok(near(cells[1 + i], a, 5e-7), `CSV pass ${row.pass}, angle ${i}: ${cells[1 + i]} vs ${a}`);
          assert.ok(near(fromJson[i], a, 5e-7), `JSON pass ${row.pass}, angle ${i}: ${fromJson[i]} vs ${a}`);
        });
        // Each row's tip is forward kinematics of its angles.
        const e = tip(fromJson, L);
        assert.ok(dist(e, json.trace[row.pass].tip_mm) < 1e-9, `pass ${row.pass}: tip ${json.trace[row.pass].tip_mm} vs ${e}`);
      });
      assert.match(file(/\.png$/), /^data:image\/png;base64,.{1000}/, 'a PNG');
      // Open the scene file after changing the scene: the scene comes back.
      await set('finger-select', 'little', 'change');
      await until((r) => r.search.includes('finger=little'), 'the little finger');
      await tab.eval((text) => {
        const input = document.querySelector('[data-testid="import-scene"]');
        const transfer = new DataTransfer();
        transfer.items.add(new File([text], 'scene.json', { type: 'application/json' }));
        input.files = transfer.files;
        input.dispatchEvent(new Event('change', { bubbles: true }));
      }, file(/scene.*\.json$/));
      const back = await until((r) => r.search.includes('finger=index'), 'the scene file read');
      assert.deepEqual(back.trace.tips, s.trace.tips);
      noProblems();
    });

    test('copy link shows the scene\'s address, and it opens the same scene', async () => {
      const s = await open('finger=middle&target=30,-18&solver=robust');
      await tab.click('[data-testid="copy-link"]');
      const link = await tab.waitFor(() => document.querySelector('[data-testid="share-link"]')?.value || document.querySelector('[data-testid="share-link"]')?.textContent);
      assert.ok(link.includes('finger=middle') && link.includes('target=30,-18') && link.includes('solver=robust'), link);
      await tab.goto(link);
      const again = await lab();
      assert.deepEqual(again.trace.tips, s.trace.tips);
      noProblems();
    });

    test('cancel stops a long run; re-solve with the robust solver rescues a stuck one', async () => {
      // An unreachable target with a cap of 10⁹ passes: the run goes on over many frames.
      await tab.goto(`${server.url}?finger=index&iter=1000000000&target=-30,-85`);
      await tab.waitFor(() => !!document.querySelector('[data-testid="cancel"]'));
      await tab.click('[data-testid="cancel"]');
      const s = await until((r) => /^cancelled after [\d ]+ of 1 000 000 000 passes/.test(r.status), 'the cancelled status');
      assert.equal(await tab.eval(() => document.querySelector('[data-testid="cancel"]')), null, 'no Cancel without a run');
      const last = s.rows.find((r) => r.pass === s.trace.length - 1) ?? (await showLast()).rows.at(-1);
      assert.ok(dist(tip(last.q, L), [-30, -85]) > 1, 'the kept pose is the run\'s last, far from the unreachable target');
      // From the straight start the report's solver is stuck at θP = 0 for (50, −10), which is reachable.
      await open('target=50,-10');
      await tab.waitFor(() => !!document.querySelector('[data-testid="resolve-with"]'));
      await tab.click('[data-testid="resolve-with"]');
      await until((x) => x.search.includes('solver=robust'), 'the robust solver');
      const r = await showLast();
      assert.ok(dist(tip(r.rows.at(-1).q, L), [50, -10]) < 0.01 + 1e-4, 'converged');
      noProblems();
    });

    test('the keyboard shortcuts on the page: Home, End, ←, →, +, −, 0, space and ?', async () => {
      const s0 = await open('');
      const n = s0.trace.length - 1;
      await tab.eval(() => document.activeElement?.blur());
      const side = (r) => r.viewport[1] - r.viewport[0];
      const steps = [
        ['Home', (r) => r.iteration === `iteration 0 of ${n}`],
        ['ArrowRight', (r) => r.iteration === `iteration 1 of ${n}`],
        ['End', (r) => r.iteration === `iteration ${n} of ${n}`],
        ['ArrowLeft', (r) => r.iteration === `iteration ${n - 1} of ${n}`],
        ['+', (r) => near(side(r), side(s0) / 2, 1e-9 * side(s0))],
        ['-', (r) => near(side(r), side(s0), 1e-9 * side(s0))],
        ['-', (r) => side(r) > 1.5 * side(s0)],
        ['0', (r) => near(side(r), side(s0), 1e-9 * side(s0))],
      ];
      for (const [key, holds] of steps) {
        await tab.key(key);
        await until(holds, `the key ${key}`);
      }
      await tab.key(' ');
      await until((r) => r.playing, 'space plays');
      await tab.key(' ');
      await until((r) => !r.playing, 'space pauses');
      await tab.key('?');
      await tab.waitFor(() => document.querySelector('[data-testid="help"]')?.open || document.querySelector('[data-testid="help"]')?.getClientRects().length > 0);
      await tab.click('[data-testid="help-close"]');
      noProblems();
    });

    test('the wheel zooms about the cursor: the point under it stays under it, and the page does not scroll', async () => {
      const s0 = await open('');
      const p = [30, 20];
      // Where p is drawn on the canvas (device px from the canvas's corner), through a data-viewport.
      const drawnAt = ([x0, x1, y0, y1, left, top, width, height]) => [left + ((p[0] - x0) / (x1 - x0)) * width, top + ((y1 - p[1]) / (y1 - y0)) * height];
      await tab.eval(() => {
        window.__wheels = [];
        addEventListener('wheel', (e) => window.__wheels.push(e.defaultPrevented), { passive: false });
      });
      const at = await pagePoint(tab, p);
      await tab.wheel(at.x, at.y, -100);
      const s1 = await until((r) => r.viewport[1] - r.viewport[0] < s0.viewport[1] - s0.viewport[0], 'the wheel zoom');
      const dpr = await tab.eval(() => { const c = document.querySelector('[data-testid="canvas"]'); return c.width / c.clientWidth; });
      assert.ok(dist(drawnAt(s1.viewport), drawnAt(s0.viewport)) < 0.75 * dpr, `(30, 20) mm drawn at ${drawnAt(s0.viewport)} px, then ${drawnAt(s1.viewport)} px`);
      // The page took the wheel: it cancelled the event's default, the page scroll. (WebKitGTK's
      // WebDriver scrolls the viewport by the wheel's delta even so, which a user's wheel does not.)
      assert.deepEqual(await tab.eval(() => window.__wheels), [true]);
      noProblems();
    });

    test('hovering a reachable point draws the orientation fan there', async () => {
      // The free model: at (40, −30) the distal phalanx can take a range of directions.
      await open('model=free');
      const FAN = [117, 63, 176];
      const p = [40, -30];
      const fanPixels = async () => {
        const { pixels } = (await tab.eval(canvasPixelsAt, { points: [p], r: 12 }))[0];
        return pixels.filter((q) => q.every((v, i) => Math.abs(v - FAN[i]) <= 12)).length;
      };
      assert.equal(await fanPixels(), 0, 'no fan before hovering');
      const at = await pagePoint(tab, p);
      const f = (await lab()).frame;
      await tab.pointer([{ type: 'move', x: at.x - 3, y: at.y }, { type: 'move', x: at.x, y: at.y }]);
      await until((r) => r.frame > f, 'a frame after the hover');
      const n = await fanPixels();
      assert.ok(n > 5, `${n} fan pixels about the hovered point`);
      noProblems();
    });

    test('a link it cannot read in full lists each bad field, and OK dismisses the list', async () => {
      await tab.goto(`${server.url}?finger=index&tol=NaN&k=1e999`);
      const text = await tab.waitFor(() => document.querySelector('[data-testid="read-notices"]')?.textContent);
      assert.match(text, /tol/);
      assert.match(text, /\bk\b|coupling/);
      await tab.click('[data-testid="read-notices-close"]');
      await tab.waitFor(() => !document.querySelector('[data-testid="read-notices"]'));
      // The bad fields took the report's values: run (1) converges in 5 iterations.
      assert.match((await lab()).status, /^converged after 5 iterations/);
      tab.problems.length = 0;
    });
  });
}
