// Works anywhere a classroom is: dist/ served from a sub-path, the single file opened from disk
// (file://, no server at all), no request beyond the page's own files, and a Content-Security-Policy
// that refuses injected script and foreign connections.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { spawn } from 'node:child_process';
import { mkdtemp, readFile, rm, symlink } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { serveDist, launch, openPage, screenshot, distDir, Lab, run1Failures } from './harness.js';

const singleFile = join(distDir, 'finger-ik.html');
const fileUrl = pathToFileURL(singleFile).href;
// The page's own files, in the order a load asks for them (the favicon comes last, after load).
const ownFiles = ['', 'style.css', 'main.js', 'pkg/finger_ik.js', 'pkg/finger_ik_bg.wasm', 'favicon.svg'];
// The served page's policy, directive by directive.
const servedPolicy = {
  'default-src': ["'none'"],
  'script-src': ["'self'", "'wasm-unsafe-eval'"],
  'style-src': ["'self'"],
  'img-src': ["'self'", 'data:', 'blob:'],
  'connect-src': ["'self'"],
  'base-uri': ["'none'"],
  'form-action': ["'none'"],
};

let root;
let sub;
let browser;
before(async () => {
  root = await serveDist();
  sub = await serveDist({ prefix: '/finger-ik/' });
  browser = await launch();
});
after(async () => { await browser?.close(); await root?.close(); await sub?.close(); });

const close = (a, b, tol) => Math.abs(a - b) <= tol;

/** SHA-256 of the canvas pixels (computed in the page), to compare two renderings exactly. */
function canvasDigest(page) {
  return page.$eval('[data-testid="canvas"]', async (canvas) => {
    const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
    const digest = new Uint8Array(await crypto.subtle.digest('SHA-256', data));
    return `${canvas.width}x${canvas.height} ${Array.from(digest, (b) => b.toString(16).padStart(2, '0')).join('')}`;
  });
}

/** Waits until the browser has asked for the favicon (the last of the page's files: it comes
 * after the load) and the network has been idle for 500 ms. */
async function settle(page, requests) {
  const favicon = (u) => u.endsWith('/favicon.svg');
  // Listen first, then look at what was already asked for: no request slips between the two.
  const asked = page.waitForRequest((r) => favicon(r.url()), { timeout: 10000 });
  if (requests.some(favicon)) asked.catch(() => {}); else await asked;
  await page.waitForLoadState('networkidle');
}

/** The Content-Security-Policy meta of the loaded page, as { directive: [sources] }. */
async function policyOf(page) {
  const metas = await page.$$eval('meta[http-equiv="Content-Security-Policy"]', (ms) => ms.map((m) => m.content));
  assert.equal(metas.length, 1, 'one CSP meta');
  return Object.fromEntries(metas[0].split(';').map((d) => d.trim().split(/\s+/)).map(([k, ...v]) => [k, v]));
}

/**
 * The main checks, on any page: run (1) converged at the report's tip, its final pose drawn where
 * forward kinematics puts it, and a drag that solves as it moves with the tip readout on the target.
 * Returns the canvas digest of the first drawing.
 */
async function mainChecks(page) {
  assert.equal(await page.isVisible('[data-testid="boot-hint"]'), false, 'the start-up hint has gone');
  // Run (1)'s pose has D inside the object, and the status says so.
  assert.equal(await page.textContent('[data-testid="status"]'), "converged after 5 iterations (tip 0.0054 mm from the target); D is 6.1 mm inside the wall");
  assert.equal(await page.textContent('[data-testid="tip"]'), 'x = 11.995 mm, y = -17.998 mm');
  // The canvas draws the report's final pose of run (1), each phalanx in its colour where forward
  // kinematics puts it, and not the other iterations' poses.
  assert.deepEqual(await run1Failures(page), []);
  const digest = await canvasDigest(page);
  const lab = new Lab(page);
  // Into the object, where the report's solver converges from its start: the solid wall, which
  // would stop the target on the wall line (see solid.test.js), is turned off.
  await page.uncheck('[data-testid="solid-wall"]');
  await lab.drag([20, 0], [40, -30], { hold: true });
  const [tx, ty] = await lab.target();
  assert.ok(close(tx, 40, 0.5) && close(ty, -30, 0.5), `target ${tx}, ${ty}`);
  const [ex, ey] = await lab.tip();
  assert.ok(close(ex, tx, 0.01) && close(ey, ty, 0.01), `tip ${ex}, ${ey} vs target ${tx}, ${ty}`);
  assert.match(await lab.status(), /^converged after \d+ iterations/);
  await page.mouse.up();
  assert.match(await lab.iteration(), /^iteration 0 of \d+$/);
  return digest;
}

test('a page load requests exactly the page\'s own files, each once, from its own origin', async () => {
  const { page, problems, context, requests } = await openPage(browser, root.url);
  await settle(page, requests);
  assert.deepEqual(requests, ownFiles.map((f) => root.url + f));
  // The browser's own record of subresources agrees (it leaves out the document).
  const resources = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
  assert.deepEqual(resources.sort(), ownFiles.slice(1).map((f) => root.url + f).sort());
  // No web font is used: every face the page knows is a local one.
  assert.equal(await page.evaluate(() => [...document.fonts].length), 0);
  assert.deepEqual(await policyOf(page), servedPolicy);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the harness reports every request outside the page\'s origin, another port of 127.0.0.1 too', async () => {
  const { page, problems, context, requests } = await openPage(browser, root.url);
  assert.deepEqual(problems, []);
  await page.goto(sub.url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  await settle(page, requests);
  assert.deepEqual(problems, ownFiles.map((f) => `foreign request: ${sub.url}${f}`));
  await context.close();
});

test('dist/ served under /finger-ik/ works: relative paths only, the main checks pass', async () => {
  // The sub-path server refuses the root, so an absolute path in the page would fail this test.
  assert.equal((await fetch(new URL('/main.js', sub.url))).status, 404);
  assert.equal((await fetch(new URL('/finger-ik/main.js', sub.url))).status, 200);
  const { page, problems, context, requests } = await openPage(browser, sub.url);
  const served = await mainChecks(page);
  await settle(page, requests);
  assert.deepEqual(requests, ownFiles.map((f) => sub.url + f));
  assert.ok(sub.url.endsWith('/finger-ik/'));
  // The sub-path draws exactly what the root draws.
  const other = await openPage(browser, root.url);
  assert.equal(await canvasDigest(other.page), served);
  await screenshot(page, 'offline-subpath');
  assert.deepEqual(other.problems, []);
  assert.deepEqual(problems, []);
  await other.context.close();
  await context.close();
});

test('a real static host, python3 -m http.server, serves dist/ under /finger-ik/ and the page works', async () => {
  const top = await mkdtemp(join(tmpdir(), 'finger-ik-host-'));
  await symlink(distDir, join(top, 'finger-ik'));
  const python = spawn('python3', ['-u', '-m', 'http.server', '0', '--bind', '127.0.0.1', '--directory', top]);
  try {
    const port = await new Promise((ok, fail) => {
      python.stdout.on('data', (d) => { const m = /port (\d+)/.exec(String(d)); if (m) ok(Number(m[1])); });
      python.on('exit', (code) => fail(new Error(`http.server exited with ${code}`)));
    });
    const url = `http://127.0.0.1:${port}/finger-ik/`;
    const { page, problems, context, requests } = await openPage(browser, url);
    await mainChecks(page);
    await settle(page, requests);
    assert.deepEqual(requests, ownFiles.map((f) => url + f));
    assert.deepEqual(problems, []);
    await context.close();
  } finally {
    python.kill();
    await rm(top, { recursive: true });
  }
});

test('the single file opened from disk (file://) works offline and requests nothing but itself', async () => {
  const { page, problems, context, requests } = await openPage(browser, fileUrl);
  assert.equal(await page.evaluate(() => `${location.protocol} ${origin}`), 'file: null');
  await screenshot(page, 'offline-file-loaded');
  const fromDisk = await mainChecks(page);
  // Loaded, used (the drag above) and idle: whatever the page loads has been asked for by now.
  await page.waitForLoadState('load');
  await page.waitForLoadState('networkidle');
  assert.deepEqual(requests, [fileUrl]);
  // The browser's own record of subresources agrees: none (the favicon is a data: URL).
  assert.deepEqual(await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name)), []);
  await screenshot(page, 'offline-file');
  // It draws pixel for pixel what the served page draws.
  const served = await openPage(browser, root.url);
  assert.equal(await canvasDigest(served.page), fromDisk);
  assert.deepEqual(served.problems, []);
  await served.context.close();
  assert.deepEqual(problems, []);
  await context.close();
});

test('the single file also starts where Uint8Array.fromBase64 is missing (it decodes with atob there)', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(() => { delete Uint8Array.fromBase64; });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (msg) => { if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`); });
  page.on('pageerror', (err) => problems.push(`uncaught: ${err.message}`));
  await page.goto(fileUrl);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  assert.equal(await page.evaluate(() => typeof Uint8Array.fromBase64), 'undefined');
  // Run (1)'s pose has D inside the object, and the status says so.
  assert.equal(await page.textContent('[data-testid="status"]'), "converged after 5 iterations (tip 0.0054 mm from the target); D is 6.1 mm inside the wall");
  assert.deepEqual(problems, []);
  await context.close();
});

test('dist/index.html opened from disk cannot start and says to open the single file; served, the hint goes', async () => {
  const { page, problems, context } = await openPage(browser, root.url);
  assert.equal(await page.isVisible('[data-testid="boot-hint"]'), false, 'hidden once the lab has drawn');
  assert.deepEqual(problems, []);
  const disk = await context.newPage();
  // Chromium refuses the module script from the null origin (CORS), as ../shared/TOOLCHAIN.md
  // says: once it has said so, the module, the only code that could start the lab, never will.
  const refused = disk.waitForEvent('console', { predicate: (m) => m.type() === 'error' && /main\.js' from origin 'null' has been blocked by CORS policy/.test(m.text()), timeout: 10000 });
  await disk.goto(pathToFileURL(join(distDir, 'index.html')).href);
  await refused;
  await disk.waitForLoadState('load');
  assert.equal(await disk.evaluate(() => document.body.dataset.ready), undefined);
  assert.match(await disk.textContent('[data-testid="boot-hint"]'), /use finger-ik\.html, the single-file version/);
  assert.ok(await disk.isVisible('[data-testid="boot-hint"]'));
  await context.close();
});

test('the single file references no URL but data: ones, and its CSP hashes are those of its inline code', async () => {
  const html = await readFile(singleFile, 'utf8');
  const refs = [...html.matchAll(/\b(?:src|href)\s*=\s*"([^"]*)"/g)].map((m) => m[1]);
  assert.equal(refs.length, 1, `references: ${refs.map((r) => r.slice(0, 40))}`);
  assert.ok(refs[0].startsWith('data:image/svg+xml;base64,'), 'the favicon is a data: URL');
  const { page, problems, context } = await openPage(browser, fileUrl);
  const policy = await policyOf(page);
  // The hashes, computed here from the page's inline module script and <style>.
  const hash = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;
  const script = await page.$eval('script[type="module"]', (s) => s.textContent);
  const style = await page.$eval('style', (s) => s.textContent);
  assert.ok(script.includes('__wbg_init') && script.length > 30000, 'the module holds the glue');
  assert.deepEqual(policy, {
    'default-src': ["'none'"],
    'script-src': [hash(script), "'wasm-unsafe-eval'"],
    'style-src': [hash(style)],
    'img-src': ['data:', 'blob:'],
    'base-uri': ["'none'"],
    'form-action': ["'none'"],
  });
  const executable = await page.$$eval('script', (all) => all.filter((s) => ['', 'module', 'text/javascript'].includes(s.type)).length);
  assert.equal(executable, 1, 'one executable script: the hashed module');
  assert.equal(await page.$$eval('script#finger-ik-wasm', (s) => s.map((x) => x.type)).then((t) => t.join()), 'application/octet-stream');
  const wasmBytes = await page.$eval('#finger-ik-wasm', (s) => atob(s.textContent.trim()).length);
  assert.equal(wasmBytes, (await readFile(join(distDir, 'pkg', 'finger_ik_bg.wasm'))).length);
  assert.deepEqual(problems, []);
  await context.close();
});

/** Injects an inline event handler and an inline script, then fetches another origin (which a
 * route would answer, CORS allowed, if the request were ever made). Returns what happened, once
 * it has all happened: the image's error event has fired (after its inline handler, registered
 * first, has run or been refused) and the page has seen `violations` CSP violations. */
async function attack(page, context, violations) {
  let routed = 0;
  await context.route('http://elsewhere.test/**', (route) => {
    routed++;
    return route.fulfill({ status: 200, body: 'reachable', headers: { 'access-control-allow-origin': '*' } });
  });
  const result = await page.evaluate(async (expected) => {
    window.__pwned = 0;
    const seen = [];
    document.addEventListener('securitypolicyviolation', (e) => seen.push(e.effectiveDirective));
    document.body.insertAdjacentHTML('beforeend', '<img alt="" src="data:," onerror="window.__pwned++">');
    const img = document.body.lastElementChild;
    const failed = new Promise((ok) => img.addEventListener('error', ok, { once: true }));
    const script = document.createElement('script');
    script.textContent = 'window.__pwned++';
    document.body.append(script);
    let fetched;
    try {
      fetched = await (await fetch('http://elsewhere.test/data.json')).text();
    } catch (error) {
      fetched = error.name;
    }
    await failed;
    while (seen.length < expected) await new Promise((ok) => requestAnimationFrame(ok));
    return { pwned: window.__pwned, fetched, seen: seen.sort() };
  }, violations);
  return { ...result, routed };
}

for (const [where, url] of [['the served page', () => root.url], ['the single file', () => fileUrl]]) {
  test(`${where}: the CSP blocks an injected inline handler and script, and a fetch to another origin`, async () => {
    const { page, problems, context } = await openPage(browser, url());
    const { pwned, fetched, routed, seen } = await attack(page, context, 3);
    assert.deepEqual(seen, ['connect-src', 'script-src-attr', 'script-src-elem'], 'the page saw the three refusals');
    assert.equal(pwned, 0, 'no injected code ran');
    assert.equal(fetched, 'TypeError', 'the fetch was refused');
    assert.equal(routed, 0, 'the foreign request never left the page');
    // Exactly the three refusals, each reported by the browser; nothing else went wrong.
    const violations = problems.filter((p) => p.startsWith('CSP violation:')).sort();
    assert.deepEqual(violations, [
      'CSP violation: connect-src blocked http://elsewhere.test/data.json',
      'CSP violation: script-src-attr blocked inline',
      'CSP violation: script-src-elem blocked inline',
    ]);
    // Chromium logs each refusal (and the refused fetch once more) as a console error.
    const refusal = /^console error: (.* violates the following Content Security Policy directive.*The action has been blocked\.|Fetch API cannot load http:\/\/elsewhere\.test\/data\.json\. Refused to connect because it violates the document's Content Security Policy\.)$/;
    const rest = problems.filter((p) => !p.startsWith('CSP violation:') && !refusal.test(p));
    assert.deepEqual(rest, []);
    assert.equal(problems.length - violations.length, 4, `the console messages of the refusals: ${problems}`);
    // The page itself still works.
    assert.match(await page.textContent('[data-testid="status"]'), /^converged/);
    await context.close();

    // Control: the same page with its CSP bypassed runs both injections and gets the answer,
    // so it is the policy that refused them above.
    const open = await browser.newContext({ bypassCSP: true });
    const bare = await open.newPage();
    await bare.goto(url());
    await bare.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
    assert.deepEqual(await attack(bare, open, 0), { pwned: 2, fetched: 'reachable', routed: 1, seen: [] });
    await open.close();
  });
}

test('the CSP reports no violation while the lab is used: drag, click, keys, playback', async () => {
  for (const url of [sub.url, fileUrl]) {
    const { page, problems, context } = await openPage(browser, url);
    const lab = new Lab(page);
    await lab.drag([20, 0], [45, -25]);
    await lab.clickAt([30, -18.3]);
    await page.focus('[data-testid="canvas"]');
    await page.keyboard.press('ArrowLeft');
    await lab.click('play');
    // Play replays the iterations: the counter moves on by itself.
    const [at] = (await lab.iteration()).match(/\d+/).map(Number);
    await page.waitForFunction((n) => Number(document.querySelector('[data-testid="iteration"]').textContent.match(/\d+/)[0]) > n, at, { timeout: 10000 });
    await lab.showLast();
    assert.match(await lab.status(), /^converged/);
    const fonts = await page.evaluate(() => document.fonts.size);
    assert.equal(fonts, 0, 'no web font');
    assert.deepEqual(problems, [], url);
    await context.close();
  }
});

test('styles: the page uses no style attribute, which the CSP would refuse; CSSOM styles (Leptos style:) apply', async () => {
  for (const url of [root.url, fileUrl]) {
    const { page, problems, context } = await openPage(browser, url);
    await new Lab(page).drag([20, 0], [40, -30]);
    assert.equal(await page.$$eval('[style]', (els) => els.length), 0, 'no element carries a style attribute');
    const [attribute, cssom] = await page.evaluate(async () => {
      const a = document.createElement('p');
      a.setAttribute('style', 'color: rgb(1, 2, 3)');
      const b = document.createElement('p');
      b.style.setProperty('color', 'rgb(4, 5, 6)');
      // The refusal of the attribute is reported as an event: wait for it.
      const refused = new Promise((ok) => document.addEventListener('securitypolicyviolation', ok, { once: true }));
      document.body.append(a, b);
      await refused;
      return [getComputedStyle(a).color, getComputedStyle(b).color];
    });
    assert.equal(cssom, 'rgb(4, 5, 6)', 'a CSSOM style applies');
    assert.notEqual(attribute, 'rgb(1, 2, 3)', 'a style attribute is refused');
    assert.deepEqual(problems.filter((p) => p.startsWith('CSP violation:')), ['CSP violation: style-src-attr blocked inline']);
    assert.equal(problems.length, 2, `the violation and its console message: ${problems}`);
    assert.match(problems.find((p) => !p.startsWith('CSP violation:')), /^console error: Applying inline style violates the following Content Security Policy directive/);
    await context.close();
  }
});
