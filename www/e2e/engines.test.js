// The core of the page in each engine of engineNames() (Chromium, Firefox ESR, WebKitGTK; see
// engines.js): it loads served and from file:// with no problems, the input primitives act,
// link scenes give the very same trace (hashed) in every engine, and a real pointer drag puts
// the target where it was dropped, placed through the page's world↔pixel mapping.
import { test, describe, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { serveDist, distDir, screenshotDir } from './harness.js';
import { engineNames, startEngine, pagePoint, groupAlive } from './engines.js';

const names = engineNames();
const fileUrl = pathToFileURL(join(distDir, 'finger-ik.html')).href;
const shot = (tab, what) => tab.screenshot(join(screenshotDir, `engines-${tab.engine}-${what}.png`));

/** Link scenes (fields of src/share/mod.rs's KEYS) and what each must show. */
const SCENES = {
  'run 1': { query: 'finger=index&model=coupled&target=12,-18&solver=report&start=report', status: /^converged after 5 iterations/ },
  'run 2': {
    query: `finger=index&model=coupled&target=7,-6&solver=report&start=current&pose=${-Math.PI / 6},${-Math.PI / 4},0`,
    status: /^not found after 10 000 iterations/,
  },
  'free model, robust': { query: 'finger=middle&model=free&solver=robust&target=40,-10', status: /^converged after \d+ iterations/ },
  thumb: { query: 'finger=thumb&solver=robust&target=45,-15', status: /^converged after \d+ iterations/ },
  'solid wall, target inside it': { query: 'finger=index&solid=1&solver=robust&target=29,-40', status: /^the target \(29.00, -40.00\) mm is inside the object/ },
  'closed form, ring': { query: 'finger=ring&model=coupled&solver=closed&target=35,-10', status: /^closed form/ },
};

/** scene → engine → { hash, tips, json } */
const traces = new Map(Object.keys(SCENES).map((s) => [s, new Map()]));
const timings = [];

const text = (tab, id) => tab.eval((id) => document.querySelector(`[data-testid="${id}"]`)?.textContent ?? null, id);
const numbers = async (tab, id) => ((await text(tab, id)).match(/-?\d+(\.\d+)?/g) ?? []).map(Number);

/** Waits for the solve to settle, then hashes the trace-json text. */
async function traceOf(tab) {
  await tab.waitFor(() => {
    const status = document.querySelector('[data-testid="status"]')?.textContent ?? '';
    const json = document.querySelector('[data-testid="trace-json"]')?.textContent ?? '';
    return status !== '' && !status.startsWith('solving') && json.startsWith('{');
  }, null, { timeout: 20000 });
  const json = await tab.eval(() => document.querySelector('[data-testid="trace-json"]').textContent);
  const hash = createHash('sha256').update(json).digest('hex');
  return { hash, json, status: await text(tab, 'status') };
}

/** Opens every scene in `tab`, checks its status and records its trace. */
async function recordScenes(tab, server) {
  for (const [scene, { query, status }] of Object.entries(SCENES)) {
    await fresh(tab, `${server.url}?${query}`);
    const t = await traceOf(tab);
    assert.match(t.status, status, `${tab.engine}, ${scene}`);
    traces.get(scene).set(tab.engine, t);
  }
  await shot(tab, 'last-scene');
  assert.deepEqual(tab.problems, []);
}

/** One tab serves all of an engine's tests (a WebKit tab takes seconds to open): each test
 * starts from an empty storage (the page would restore the last scene) and no problems. The
 * old page may still save its scene a moment after its last change: it can no longer. */
async function fresh(tab, url) {
  await tab.eval(() => {
    try { localStorage.clear(); Storage.prototype.setItem = () => {}; } catch { /* about:blank has none */ }
  });
  tab.problems.length = 0;
  await tab.goto(url);
}

let server;
before(async () => { server = await serveDist(); });
after(async () => {
  await server?.close();
  for (const t of timings) console.log(`# ${t}`);
});

for (const name of names) {
  describe(`${name}`, () => {
    let engine;
    let tab;
    let started;
    before(async () => { started = Date.now(); engine = await startEngine(name); tab = await engine.open(null); });
    after(async () => {
      const pids = engine?.pids ?? [];
      await engine?.close();
      timings.push(`${name}: ${((Date.now() - started) / 1000).toFixed(1)} s for this file's tests`);
      const left = pids.filter((pid) => pid && groupAlive(pid));
      assert.deepEqual(left, [], `${name} left processes behind`);
    });

    test(`${name}: tab.problems sees console errors, exceptions, rejections and CSP violations`, async () => {
      await fresh(tab, server.url);
      await tab.eval(() => {
        console.error('deliberate console error');
        setTimeout(() => { throw new Error('deliberate exception'); });
        Promise.reject(new Error('deliberate rejection'));
        const img = new Image();
        img.src = 'http://127.0.0.2:9/deliberately-blocked.png';
        document.body.append(img);
      });
      const all = () => tab.problems.join('\n');
      const until = Date.now() + 5000;
      const wanted = [/deliberate console error/, /deliberate exception/, /deliberate rejection/, /CSP violation: img-src/];
      while (!wanted.every((w) => w.test(all())) && Date.now() < until) await tab.eval(() => new Promise((r) => setTimeout(r, 50)));
      console.log(`# ${name} problems seen: ${JSON.stringify(tab.problems)}`);
      for (const w of wanted) assert.match(all(), w);
      if (engine.consoleErrors) {
        const seen = await engine.consoleErrors('data:text/html,<script>console.error("deliberate load error")</script>', { ms: 20000, until: /deliberate load error/ });
        assert.match(seen.join('\n'), /CONSOLE ERROR deliberate load error/, "MiniBrowser's console reaches consoleErrors");
      }
    });

    test(`${name}: the served page and the single file from file:// load with no problems`, async () => {
      const urls = [['served', server.url], ['file', fileUrl]];
      // WebKit: problems during the load itself, which no listener of a WebDriver session can
      // see, from MiniBrowser run directly (both at once, while the tab does its checks).
      const consoles = engine.consoleErrors && Promise.all(urls.map(([, url]) => engine.consoleErrors(url)));
      for (const [what, url] of urls) {
        await fresh(tab, url);
        assert.match(await text(tab, 'status'), /^converged after 5 iterations/, what);
        assert.match(await tab.eval(() => location.protocol), what === 'file' ? /^file:$/ : /^http:$/);
        assert.deepEqual(await tab.eval(() => [innerWidth, innerHeight]), [1280, 800], 'the viewport asked for');
        const frames = await tab.waitFor(() => Number(document.querySelector('[data-testid="canvas"]').dataset.frame) > 0 && document.querySelector('[data-testid="canvas"]').dataset.frame);
        assert.ok(Number(frames) > 0, `${what}: frames drawn ${frames}`);
        await shot(tab, what);
        assert.deepEqual(await tab.problemsNow(), [], what);
      }
      if (consoles) assert.deepEqual(await consoles, [[], []], "MiniBrowser's console, served and file://");
    });

    test(`${name}: click, key, wheel and type act on the page`, async () => {
      await fresh(tab, server.url);
      const width = async () => { const [x0, x1] = (await tab.eval(() => document.querySelector('[data-testid="canvas"]').dataset.viewport)).split(',').map(Number); return x1 - x0; };
      const fit = await width();
      await tab.click('[data-testid="zoom-in"]');
      assert.ok(await width() < fit * 0.95, 'zoom-in clicked');
      await tab.key('0');
      assert.ok(Math.abs(await width() - fit) < 1e-9, 'the 0 key fits the view');
      const centre = await pagePoint(tab, [20, -20]);
      await tab.wheel(centre.x, centre.y, -200);
      await tab.waitFor((w) => { const [x0, x1] = document.querySelector('[data-testid="canvas"]').dataset.viewport.split(',').map(Number); return x1 - x0 < w * 0.95; }, fit);
      await tab.type('[data-testid="tolerance"]', '0.0001');
      await tab.key('Enter');
      await tab.waitFor(() => document.querySelector('[data-testid="tolerance"]').value === '0.0001' && /^converged after \d+ iterations/.test(document.querySelector('[data-testid="status"]').textContent));
      const { json, status } = await traceOf(tab);
      const [x, y] = JSON.parse(json).tips.at(-1);
      assert.ok(Math.hypot(x - 12, y + 18) < 0.0001, `solved to the tolerance typed: tip ${x}, ${y}`);
      assert.ok(Number(status.match(/after (\d+) iterations/)[1]) > 5, status);
      // The page's shortcuts act outside inputs only.
      await tab.eval(() => document.activeElement?.blur());
      await tab.eval(() => {
        window.__keys = [];
        addEventListener('keydown', (e) => window.__keys.push(`${e.shiftKey ? 'Shift+' : ''}${e.key}`), true);
      });
      const zoomed = await width();
      await tab.key('+');
      await tab.key('Shift+ArrowUp');
      await tab.key('Escape');
      assert.deepEqual(await tab.eval(() => window.__keys.filter((k) => !/(^|\+)Shift$/.test(k))), ['+', 'Shift+ArrowUp', 'Escape']);
      assert.ok(await width() < zoomed * 0.95, 'the + key zooms in');
      await tab.key('Home');
      await tab.waitFor(() => /^iteration 0 of/.test(document.querySelector('[data-testid="iteration"]').textContent));
      await tab.key('ArrowRight');
      await tab.waitFor(() => /^iteration 1 of/.test(document.querySelector('[data-testid="iteration"]').textContent));
      assert.deepEqual(tab.problems, []);
    });

    test(`${name}: a real pointer drag puts the target where it was dropped (within 0.5 mm)`, async () => {
      await fresh(tab, server.url);
      assert.deepEqual(await numbers(tab, 'target'), [12, -18]);
      const frame = () => tab.eval(() => Number(document.querySelector('[data-testid="canvas"]').dataset.frame));
      const before = await frame();
      const from = [12, -18];
      const to = [31, -6];
      const steps = [{ type: 'move', ...(await pagePoint(tab, from)) }, { type: 'down' }];
      for (let i = 1; i <= 8; i++) {
        const p = await pagePoint(tab, [from[0] + ((to[0] - from[0]) * i) / 8, from[1] + ((to[1] - from[1]) * i) / 8]);
        steps.push({ type: 'move', ...p }, { type: 'pause', ms: 20 });
      }
      steps.push({ type: 'up' });
      await tab.pointer(steps);
      const target = await tab.waitFor(() => {
        const t = document.querySelector('[data-testid="target"]').textContent.match(/-?\d+(\.\d+)?/g)?.map(Number);
        return t && (t[0] !== 12 || t[1] !== -18) ? t : null;
      });
      assert.ok(Math.hypot(target[0] - to[0], target[1] - to[1]) <= 0.5, `${name}: dropped at ${to}, target ${target}`);
      assert.ok(await frame() > before, 'the canvas was drawn again');
      await traceOf(tab);
      await shot(tab, 'dragged');
      assert.deepEqual(tab.problems, []);
    });

    test(`${name}: the link scenes load and solve`, () => recordScenes(tab, server));
  });
}

test('the link scenes hash alike in every engine (at least two, Chromium always among them)', async () => {
  // Chromium is the reference; with ENGINES=chromium alone, Firefox is the second.
  const engines = [...new Set(['chromium', ...names])];
  if (engines.length < 2) engines.push('firefox');
  for (const extra of engines.filter((e) => !names.includes(e))) {
    const engine = await startEngine(extra);
    try { await recordScenes(await engine.open(null), server); } finally { await engine.close(); }
  }
  const differ = [];
  for (const [scene, byEngine] of traces) {
    for (const e of engines) assert.ok(byEngine.has(e), `${scene}: no trace from ${e} (its scene test failed)`);
    const reference = byEngine.get('chromium');
    for (const e of engines) {
      const t = byEngine.get(e);
      if (t.hash !== reference.hash) {
        const [a, b] = [reference.json, t.json];
        let i = 0;
        while (a[i] === b[i]) i++;
        differ.push(`${scene}: ${e} differs from chromium at character ${i}: …${a.slice(Math.max(0, i - 40), i + 40)}… vs …${b.slice(Math.max(0, i - 40), i + 40)}…`);
      }
    }
  }
  assert.deepEqual(differ, []);
  console.log(`# ${traces.size} scenes hash alike in ${engines.join(', ')}: ${[...traces].map(([s, m]) => `${s} ${m.get('chromium').hash.slice(0, 12)}`).join('; ')}`);
});
