// Shared e2e harness: a static server for dist/ and a headless Chromium page that records
// console errors, uncaught exceptions, CSP violations and any request outside the page's own origin.
import { createServer } from 'node:http';
import { readFile, mkdir } from 'node:fs/promises';
import { extname, join, normalize, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { checkPoseDrawn, canvasPoint, LENGTHS } from './geometry.js';

const here = dirname(fileURLToPath(import.meta.url));
export const distDir = join(here, '..', '..', 'dist');
/** The e2e test build (`bash .ci/build --e2e-panic-trigger`): the page plus a trigger that panics on purpose. */
export const e2eDistDir = join(here, '..', '..', 'dist-e2e');
export const screenshotDir = join(here, 'screenshots');

const types = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
};

/** Serves dist/ (or `dir`) on 127.0.0.1 at a free port, under `prefix` (e.g. '/finger-ik/': anything outside
 * it is a 404, the prefix without its slash redirects, as static hosts do); resolves to { url, close }. */
export async function serveDist({ prefix = '/', dir = distDir } = {}) {
  const server = createServer(async (req, res) => {
    const pathname = new URL(req.url, 'http://x').pathname;
    if (`${pathname}/` === prefix) return res.writeHead(301, { location: prefix }).end();
    if (!pathname.startsWith(prefix)) return res.writeHead(404).end('not found');
    const path = normalize(decodeURIComponent(pathname.slice(prefix.length - 1))).replace(/^([/\\])+/, '');
    const file = join(dir, path === '' ? 'index.html' : path);
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' });
      res.end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}${prefix}`, close: () => new Promise((ok) => server.close(ok)) };
}

/** Launches Debian's Chromium headless with the flags this closed network needs
 * (playwright gives every launch a fresh, empty user-data-dir of its own). */
export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    args: [
      '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
    ],
  });
}

/** A new page that records problems into `problems` (console errors, exceptions, foreign requests,
 * Content-Security-Policy violations) and every URL it requests into `requests`. The page's CSP
 * refuses page.addScriptTag; code a test adds goes through page.evaluate (exempt from the CSP). */
export async function openPage(browser, url, { width = 1280, height = 800, deviceScaleFactor = 1 } = {}) {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor });
  const problems = [];
  const requests = [];
  await context.exposeBinding('__cspViolation', (_, v) => problems.push(`CSP violation: ${v}`));
  await context.addInitScript(() => document.addEventListener('securitypolicyviolation', (e) =>
    window.__cspViolation(`${e.effectiveDirective} blocked ${e.blockedURI || 'inline'}`)));
  const page = await context.newPage();
  page.on('console', (msg) => { if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`); });
  page.on('pageerror', (err) => problems.push(`uncaught: ${err.message}`));
  page.on('request', (req) => {
    requests.push(req.url());
    const u = new URL(req.url());
    if (u.origin !== new URL(url).origin && !['data:', 'blob:'].includes(u.protocol)) problems.push(`foreign request: ${req.url()}`);
  });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  return { page, problems, context, requests };
}

/** Saves a screenshot under www/e2e/screenshots/ (git-ignored) for a person to look at. */
export async function screenshot(page, name) {
  await mkdir(screenshotDir, { recursive: true });
  await page.screenshot({ path: join(screenshotDir, `${name}.png`), fullPage: true });
}

/** The joint angles (rad) of every row the iteration table renders, from each angle cell's title
 * ("-0.143901 rad"), by pass: { 0: [θM, θP, θD], … }. */
export async function tablePoses(page) {
  const rows = await page.$$eval('[data-testid^="iteration-row-"]', (trs) => trs.map((tr) => [
    Number(tr.dataset.testid.split('-').pop()),
    [...tr.querySelectorAll('td[title]')].map((td) => Number(td.title.match(/^(-?\d+\.\d{6}) rad$/)?.[1] ?? NaN)),
  ]));
  return Object.fromEntries(rows);
}

// Run (1) of the report (its section on the coupled index finger, θD = 2/3 θP): from
// (θM, θP) = (−π/6, 0) to the target (12, −18), "the final joint variables are:
// [-0.1439013 -2.03578803]" after 5 iterations.
const [RUN1_M, RUN1_P] = [-0.1439013, -2.03578803];
export const REPORT_RUN1 = { start: [-Math.PI / 6, 0, 0], end: [RUN1_M, RUN1_P, (2 / 3) * RUN1_P], last: 5 };

/**
 * Checks that the page shows run (1) as the report has it and draws its final pose: the table's
 * last row holds the report's final joint variables (to the table's 6 decimals and the report's
 * 7–8), its first row the report's start, and the canvas draws the report's final pose and none
 * of the other iterations' poses (geometry.js, forward kinematics written in the test). Returns
 * the failures in words: empty when all is right.
 */
export async function run1Failures(page) {
  const rows = await tablePoses(page);
  const failures = [];
  const { start, end, last } = REPORT_RUN1;
  const passes = Object.keys(rows).map(Number).sort((a, b) => a - b);
  if (passes.join() !== [0, 1, 2, 3, 4, 5].join()) failures.push(`table rows ${passes}, not passes 0 … ${last}`);
  for (const [pass, want] of [[0, start], [last, end]]) {
    const got = rows[pass] ?? [];
    if (got.length !== 3 || got.some((v, i) => !(Math.abs(v - want[i]) <= 5e-7 + 5e-8))) {
      failures.push(`row ${pass}: ${got} rad, the report's ${want.map((v) => v.toFixed(8))}`);
    }
  }
  const others = passes.filter((n) => n !== last).map((n) => rows[n]);
  failures.push(...await checkPoseDrawn((f, a) => page.evaluate(f, a), end, LENGTHS.index, others));
  return failures;
}

/**
 * Waits, on the page's own clock, until anything the page booked before now with a delay of up
 * to `ms` has had its chance, and `frames` animation frames have been drawn after that: a page
 * timer of `ms` booked now fires after every timer booked earlier with a delay ≤ `ms` (timers
 * fire in deadline order), and each frame after it runs the page's own frame callbacks. For
 * "nothing happens" checks: a slow machine makes this wait longer, never too short.
 */
export function pageHadItsChance(page, { ms = 0, frames = 2 } = {}) {
  return page.evaluate(([ms, frames]) => new Promise((done) => {
    setTimeout(() => {
      let n = 0;
      const frame = () => { n += 1; if (n >= frames) done(); else requestAnimationFrame(frame); };
      requestAnimationFrame(frame);
    }, ms);
  }), [ms, frames]);
}

/** The page coordinates (CSS px) of a point in mm on the chain canvas, from its data-viewport. */
export function pagePoint(page, point) {
  return page.evaluate(canvasPoint, point);
}

/** The shown pose's joint angles (rad, 6 decimals) from the angles readout's title. */
export async function shownAngles(page) {
  const title = await page.getAttribute('[data-testid="angles"]', 'title');
  return [...title.matchAll(/= (-?\d+\.\d+) rad/g)].map((m) => Number(m[1]));
}

/** The current solve from the page's `<script type="application/json" data-testid="trace-json">`:
 * {"length": n, "tips": [[x, y], …], "inside_wall": […], "solid_wall", "verdict", …}. */
export async function traceOf(page) {
  return JSON.parse(await page.textContent('[data-testid="trace-json"]'));
}

/** The numbers in a readout's text, e.g. "x = 12.000 mm, y = -18.000 mm" → [12, -18]. */
export async function numbersIn(page, testid) {
  const text = await page.textContent(`[data-testid="${testid}"]`);
  return (text.match(/-?\d+(\.\d+)?/g) ?? []).map(Number);
}

/** A page object for the lab: the actions a student takes and the readouts they see. */
export class Lab {
  constructor(page) { this.page = page; }
  text(testid) { return this.page.textContent(`[data-testid="${testid}"]`); }
  status() { return this.text('status'); }
  iteration() { return this.text('iteration'); }
  /** The tip readout, [x, y] in mm. */
  async tip() { return [Number(await this.text('tip-x')), Number(await this.text('tip-y'))]; }
  /** The target readout, [x, y] in mm. */
  target() { return numbersIn(this.page, 'target'); }
  /** Presses at `from` (mm), drags through `steps` moves to `to` (mm) and releases unless `hold`. */
  async drag(from, to, { steps = 8, hold = false } = {}) {
    const a = await pagePoint(this.page, from);
    const b = await pagePoint(this.page, to);
    await this.page.mouse.move(a.x, a.y);
    await this.page.mouse.down();
    await this.page.mouse.move(b.x, b.y, { steps });
    if (!hold) await this.page.mouse.up();
  }
  /** Clicks the canvas at a point in mm. */
  async clickAt(point) {
    const p = await pagePoint(this.page, point);
    await this.page.mouse.click(p.x, p.y);
  }
  select(testid, value) { return this.page.selectOption(`[data-testid="${testid}"]`, value); }
  /** Sets a range or number input and fires the event the app listens to. */
  setInput(testid, value, event = 'input') {
    return this.page.$eval(`[data-testid="${testid}"]`, (el, [v, e]) => {
      el.value = String(v);
      el.dispatchEvent(new Event(e, { bubbles: true }));
    }, [value, event]);
  }
  click(testid) { return this.page.click(`[data-testid="${testid}"]`); }
  /** Stops the replay and shows the last iteration (the scrubber clamps to the trace). */
  async showLast() {
    if ((await this.text('play')).includes('pause')) await this.click('play');
    await this.setInput('scrubber', 1e9);
  }
}

// Machado, Oliveira & Fernandes (2009) colour-vision-deficiency matrices (severity 1, linear RGB).
export const CVD = {
  protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
  deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]],
  tritanopia: [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]],
};
/** CIELAB of an sRGB colour as a viewer with the deficiency `matrix` (or none) sees it. */
export function seenAs(rgb, matrix) {
  const l = rgb.map((c) => { const v = c / 255; return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; });
  const [r, g, b] = matrix ? matrix.map((row) => Math.min(1, Math.max(0, row[0] * l[0] + row[1] * l[1] + row[2] * l[2]))) : l;
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116);
  const [x, y, z] = [(0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, 0.2126 * r + 0.7152 * g + 0.0722 * b, (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883];
  return [116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))];
}
/** CIELAB colour difference (ΔE*ab, CIE76). */
export const deltaE = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
