// One small driver API over three browser engines, so that a test runs unchanged in each:
// Chromium (Debian's, through playwright-core), Firefox ESR (puppeteer-core over WebDriver BiDi)
// and WebKitGTK (MiniBrowser under WebKitWebDriver and Xvfb, through selenium-webdriver).
// Every process an engine starts is ended by its PID (its process group) on close(), when the
// test process exits, and on SIGINT/SIGTERM. See shared/TOOLCHAIN.md, "Firefox and WebKit".
import { spawn } from 'node:child_process';
import { rmSync } from 'node:fs';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { canvasPoint } from './geometry.js';

export const ENGINE_NAMES = ['chromium', 'firefox', 'webkit'];

/** The engines to run: process.env.ENGINES ('chromium,firefox') or all three. */
export function engineNames() {
  const wanted = (process.env.ENGINES ?? '').split(',').map((s) => s.trim().toLowerCase()).filter(Boolean);
  if (wanted.length === 0) return [...ENGINE_NAMES];
  const unknown = wanted.filter((n) => !ENGINE_NAMES.includes(n));
  if (unknown.length > 0) throw new Error(`ENGINES names ${unknown.join(', ')}: the engines are ${ENGINE_NAMES.join(', ')}`);
  return ENGINE_NAMES.filter((n) => wanted.includes(n));
}

export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
export const FIREFOX = process.env.FIREFOX ?? '/usr/bin/firefox-esr';
export const MINIBROWSER = process.env.MINIBROWSER ?? '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
const READY = 30000;

// ---- processes -------------------------------------------------------------------------------

/** Process groups (= the PIDs of the leaders this module spawned detached) still to be ended. */
const groups = new Set();
/** Temporary folders still to be removed. */
const folders = new Set();
const alive = (pgid) => { try { process.kill(-pgid, 0); return true; } catch { return false; } };
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

/** Ends process group `pgid`: SIGTERM, then SIGKILL after `grace` ms; resolves once it is empty. */
async function endGroup(pgid, grace = 3000) {
  if (!pgid) return;
  try { process.kill(-pgid, 'SIGTERM'); } catch { /* already gone */ }
  const until = Date.now() + grace;
  while (alive(pgid) && Date.now() < until) await sleep(50);
  if (alive(pgid)) try { process.kill(-pgid, 'SIGKILL'); } catch { /* gone meanwhile */ }
  while (alive(pgid) && Date.now() < until + 2000) await sleep(50);
  groups.delete(pgid);
}

let hooked = false;
/** Kills every group left (the test failed hard, or was interrupted); synchronous, as 'exit' needs. */
function hookExit() {
  if (hooked) return;
  hooked = true;
  const killAll = () => {
    for (const g of groups) try { process.kill(-g, 'SIGKILL'); } catch { /* gone */ }
    for (const f of folders) rmSync(f, { recursive: true, force: true });
  };
  process.on('exit', killAll);
  for (const [signal, code] of [['SIGINT', 130], ['SIGTERM', 143]]) {
    process.once(signal, () => { killAll(); process.exit(code); });
  }
}

/** Spawns `cmd` as the leader of a new process group, remembered until endGroup. */
function spawnGroup(cmd, args, options = {}) {
  hookExit();
  const child = spawn(cmd, args, { detached: true, stdio: ['ignore', 'ignore', 'pipe'], ...options });
  groups.add(child.pid);
  child.on('error', () => {});
  return child;
}

/** A TCP port free on 127.0.0.1 just now. */
async function freePort() {
  const server = createServer();
  await new Promise((ok, fail) => server.once('error', fail).listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  await new Promise((ok) => server.close(ok));
  return port;
}

// ---- page-side snippets ----------------------------------------------------------------------

/** The in-page problem collector (pushes strings into window.__engineProblems), as source text. */
function collector() {
  if (window.__engineProblems) return;
  const problems = [];
  window.__engineProblems = problems;
  const text = (v) => (v instanceof Error ? v.message : String(v));
  document.addEventListener('securitypolicyviolation', (e) => problems.push(`CSP violation: ${e.effectiveDirective} blocked ${e.blockedURI || 'inline'}`));
  window.addEventListener('error', (e) => { if (e instanceof ErrorEvent) problems.push(`uncaught: ${e.message}`); });
  window.addEventListener('unhandledrejection', (e) => problems.push(`unhandled rejection: ${text(e.reason)}`));
  const error = console.error.bind(console);
  console.error = (...args) => { problems.push(`console error: ${args.map(text).join(' ')}`); error(...args); };
}

/** Where playwright and puppeteer see console errors themselves: only CSP violations, reported as
 * a console error with this prefix (so that they arrive before the page's scripts ran, too). */
function cspToConsole() {
  document.addEventListener('securitypolicyviolation', (e) => console.error(`CSP violation: ${e.effectiveDirective} blocked ${e.blockedURI || 'inline'}`));
}

const source = (fn) => {
  if (typeof fn !== 'function') throw new TypeError(`expected a function, got ${typeof fn}`);
  return fn.toString();
};
/** A short name of `fn` for messages: its name, or the start of its source. */
const nameOf = (fn) => fn.name || source(fn).replace(/\s+/g, ' ').slice(0, 160);

/** `arg` as a JavaScript literal (JSON, or undefined). */
const literal = (arg) => (arg === undefined ? 'undefined' : JSON.stringify(arg));

/** The expression that runs fn(arg) and gives { v: result, p: problems collected since } as JSON. */
const evalExpression = (fn, arg) => `(async () => {
  const v = await (${source(fn)})(${literal(arg)});
  return JSON.stringify({ v, p: (window.__engineProblems || []).splice(0) });
})()`;

/** The expression that polls fn(arg) for up to `ms` ms: { v } when truthy, else { e: last error }. */
const pollExpression = (fn, arg, ms) => `(async () => {
  const fn = (${source(fn)}); const arg = ${literal(arg)};
  const end = performance.now() + ${ms}; let e = null;
  for (;;) {
    try { const v = await fn(arg); e = null; if (v) return JSON.stringify({ v, p: (window.__engineProblems || []).splice(0) }); }
    catch (err) { e = String(err && err.message || err); }
    if (performance.now() >= end) return JSON.stringify({ e, p: (window.__engineProblems || []).splice(0) });
    await new Promise((r) => setTimeout(r, 16));
  }
})()`;

// ---- the Tab -----------------------------------------------------------------------------------

const MODIFIERS = ['Shift', 'Control', 'Alt', 'Meta'];
/** 'Shift+ArrowUp' → { modifiers: ['Shift'], key: 'ArrowUp' }; '+' and 'Shift++' work too. */
export function parseKey(combo) {
  const modifiers = [];
  let rest = combo;
  for (;;) {
    const m = MODIFIERS.find((mod) => rest.startsWith(`${mod}+`) && rest.length > mod.length + 1);
    if (!m) break;
    modifiers.push(m);
    rest = rest.slice(m.length + 1);
  }
  return { modifiers, key: rest };
}

/**
 * A Tab over one driver: `d` gives the primitives (evaluate an expression string, navigate,
 * pointer and key input, screenshot, close); the rest is the same for every engine.
 */
class Tab {
  constructor(engine, d) {
    this.engine = engine;
    this.problems = [];
    this.d = d;
  }

  async #run(expression, what) {
    let out;
    try {
      out = await this.d.evaluate(expression);
    } catch (e) {
      throw new Error(`${this.engine}: ${what}: ${e.message}`);
    }
    const r = out === undefined || out === null ? {} : JSON.parse(out);
    this.problems.push(...(r.p ?? []));
    return r;
  }

  /** Navigates to `url` and waits (≤ 30 s) for body[data-ready="true"] of the new document. */
  async goto(url) {
    // A mark on the old window: should a driver return before the new document exists, the old
    // document's data-ready must not pass for the new one's.
    try { await this.d.evaluate('(async () => { window.__engineLeft = true; })()'); } catch { /* no page yet */ }
    await this.d.navigate(url);
    await this.waitFor(() => !window.__engineLeft && document.readyState !== 'loading', null, { timeout: READY });
    await this.d.loaded?.();
    await this.waitFor(() => document.body?.dataset.ready === 'true', null, { timeout: READY });
  }

  /** Runs fn(arg) in the page (fn sent as its source text; arg and result JSON-able; awaited). */
  async eval(fn, arg) {
    return (await this.#run(evalExpression(fn, arg), `tab.eval(${nameOf(fn)})`)).v;
  }

  /** Polls fn(arg) in the page until truthy and returns that value; throws naming fn on timeout. */
  async waitFor(fn, arg, { timeout = 10000 } = {}) {
    const end = Date.now() + timeout;
    let last = null;
    for (;;) {
      const left = end - Date.now();
      try {
        const r = await this.#run(pollExpression(fn, arg, Math.max(0, Math.min(left, 2000))), `tab.waitFor(${nameOf(fn)})`);
        if ('v' in r) return r.v;
        last = r.e;
      } catch (e) {
        last = e.message; // e.g. the page navigated meanwhile: poll again
        await sleep(50);
      }
      if (Date.now() >= end) {
        throw new Error(`${this.engine}: tab.waitFor timed out after ${timeout} ms waiting for ${nameOf(fn)}${arg == null ? '' : ` with ${JSON.stringify(arg)}`}${last ? ` (last error: ${last})` : ''}`);
      }
    }
  }

  /** Real mouse input (left button) in CSS px client coordinates. */
  async pointer(steps) {
    for (const s of steps) {
      if (!['move', 'down', 'up', 'pause'].includes(s.type)) throw new Error(`tab.pointer: unknown step ${JSON.stringify(s)}`);
      if (s.type === 'move' && !(Number.isFinite(s.x) && Number.isFinite(s.y))) throw new Error(`tab.pointer: move needs finite x, y: ${JSON.stringify(s)}`);
    }
    await this.d.pointer(steps);
  }

  /** A real wheel event at client (x, y). */
  wheel(x, y, deltaY) { return this.d.wheel(x, y, deltaY); }

  /** Presses a key (with modifiers, 'Shift+ArrowUp') on the focused element. */
  key(combo) { return this.d.key(parseKey(combo)); }

  /** A real click at the centre of the element matching `selector`, scrolled into view first. */
  async click(selector) {
    const at = await this.#centre(selector);
    await this.pointer([{ type: 'move', ...at }, { type: 'down' }, { type: 'up' }]);
  }

  /** Focuses an input, selects all its text and types `text` with real key events (no Enter). */
  async type(selector, text) {
    await this.#centre(selector);
    await this.eval((sel) => { const el = document.querySelector(sel); el.focus(); el.select?.(); }, selector);
    // select() does nothing on some engines' number inputs: select all by the keyboard too.
    await this.key('Control+a');
    await this.d.type(String(text));
  }

  /** tab.problems once what the page's own listeners collected is read in (WebKit collects in
   * the page and reads at each eval, waitFor and goto: await this after input with no eval). */
  async problemsNow() {
    await this.#run(evalExpression(() => null), 'tab.problemsNow');
    return this.problems;
  }

  /** A PNG of the viewport. */
  async screenshot(path) {
    await mkdir(dirname(path), { recursive: true });
    await this.d.screenshot(path);
  }

  async close() {
    if (this.closed) return;
    this.closed = true;
    try { await this.problemsNow(); } catch { /* the page is gone */ }
    await this.d.close();
  }

  /** Waits for the element, scrolls it into view and gives its centre in client px. */
  async #centre(selector) {
    return this.waitFor((sel) => {
      const el = document.querySelector(sel);
      if (!el) return null;
      el.scrollIntoView({ block: 'center', inline: 'center' });
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 ? { x: r.left + r.width / 2, y: r.top + r.height / 2 } : null;
    }, selector, { timeout: 5000 });
  }
}

/** The client coordinates (CSS px) of a point in mm on the chain canvas, engine-neutral (place
 * pointer input through it: Firefox's scrollbar narrows the canvas, so fixed pixels land elsewhere). */
export function pagePoint(tab, [x, y]) {
  return tab.eval(canvasPoint, [x, y]);
}

/** Pointer steps through playwright's or puppeteer's page.mouse (the same calls in both). */
async function mouseSteps(page, steps) {
  for (const s of steps) {
    if (s.type === 'move') await page.mouse.move(s.x, s.y);
    else if (s.type === 'down') await page.mouse.down();
    else if (s.type === 'up') await page.mouse.up();
    else await sleep(s.ms);
  }
}

/** A console message of playwright or puppeteer into `problems` (errors only; see cspToConsole). */
function consoleProblem(problems, m) {
  if (m.type() === 'error') problems.push(m.text().startsWith('CSP violation: ') ? m.text() : `console error: ${m.text()}`);
}

// ---- Chromium: playwright-core ----------------------------------------------------------------

const CHROMIUM_ARGS = [
  '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

async function startChromium() {
  const { chromium } = await import('playwright-core');
  // launchServer, not launch: it tells the browser's PID (playwright starts it in its own group).
  const server = await chromium.launchServer({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  const pid = server.process().pid;
  groups.add(pid);
  hookExit();
  let browser;
  try {
    browser = await chromium.connect(server.wsEndpoint());
  } catch (e) {
    await server.close().catch(() => {});
    await endGroup(pid);
    throw e;
  }
  return {
    pids: [pid],
    async open({ width, height }) {
      const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
      // Problems: playwright's own events, and CSP violations from a listener that runs before the page's scripts.
      await context.addInitScript(cspToConsole);
      const page = await context.newPage();
      let tab;
      page.on('console', (m) => consoleProblem(tab.problems, m));
      page.on('pageerror', (e) => tab.problems.push(`uncaught: ${e.message}`));
      tab = new Tab('chromium', {
        evaluate: (expr) => page.evaluate(expr),
        navigate: (url) => page.goto(url, { timeout: READY }),
        pointer: (steps) => mouseSteps(page, steps),
        wheel: async (x, y, deltaY) => { await page.mouse.move(x, y); await page.mouse.wheel(0, deltaY); },
        key: ({ modifiers, key }) => page.keyboard.press([...modifiers, key].join('+')),
        type: (text) => page.keyboard.type(text),
        screenshot: (path) => page.screenshot({ path }),
        close: () => context.close(),
      });
      return tab;
    },
    async close() {
      await browser.close().catch(() => {});
      await server.close().catch(() => {});
      await endGroup(pid);
    },
  };
}

// ---- Firefox: puppeteer-core over WebDriver BiDi ----------------------------------------------

async function startFirefox() {
  const { default: puppeteer } = await import('puppeteer-core');
  const browser = await puppeteer.launch({
    browser: 'firefox', executablePath: FIREFOX, headless: true,
    // No update checks, telemetry or other calls into the closed network.
    extraPrefsFirefox: { 'app.update.enabled': false, 'datareporting.policy.dataSubmissionEnabled': false },
  });
  const pid = browser.process()?.pid; // puppeteer starts Firefox detached: the PID leads its group
  if (pid) { groups.add(pid); hookExit(); }
  return {
    pids: [pid],
    async open({ width, height }) {
      const context = await browser.createBrowserContext();
      const page = await context.newPage();
      await page.setViewport({ width, height, deviceScaleFactor: 1 });
      // Problems: puppeteer's own events, and CSP violations from a listener that runs before the page's scripts.
      await page.evaluateOnNewDocument(cspToConsole);
      const tab = new Tab('firefox', {
        evaluate: (expr) => page.evaluate(expr),
        navigate: (url) => page.goto(url, { timeout: READY }),
        pointer: (steps) => mouseSteps(page, steps),
        wheel: async (x, y, deltaY) => { await page.mouse.move(x, y); await page.mouse.wheel({ deltaY }); },
        key: async ({ modifiers, key }) => {
          for (const m of modifiers) await page.keyboard.down(m);
          await page.keyboard.press(key);
          for (const m of [...modifiers].reverse()) await page.keyboard.up(m);
        },
        type: (text) => page.keyboard.type(text),
        screenshot: (path) => page.screenshot({ path }),
        close: () => context.close(),
      });
      page.on('console', (m) => consoleProblem(tab.problems, m));
      // Firefox reports uncaught exceptions, unhandled rejections and its own CSP messages here.
      page.on('pageerror', (e) => {
        const message = String(e.message ?? e);
        tab.problems.push(message.startsWith('Content-Security-Policy: ') ? `CSP violation (Firefox's message): ${message}` : `uncaught: ${message}`);
      });
      return tab;
    },
    async close() {
      await browser.close().catch(() => {});
      await endGroup(pid);
    },
  };
}

// ---- WebKit: MiniBrowser under WebKitWebDriver and Xvfb, through selenium-webdriver ------------

/** Starts Xvfb on a display it picks itself (-displayfd: no clash with parallel runs). */
async function startXvfb() {
  const x = spawnGroup('Xvfb', ['-displayfd', '3', '-screen', '0', '2560x1600x24', '-nolisten', 'tcp'], { stdio: ['ignore', 'ignore', 'pipe', 'pipe'] });
  let err = '';
  x.stderr.on('data', (b) => { err += b; });
  try {
    const display = await new Promise((ok, fail) => {
      let got = '';
      const timer = setTimeout(() => fail(new Error(`Xvfb did not start in 10 s: ${err}`)), 10000);
      x.stdio[3].on('data', (b) => { got += b; if (got.includes('\n')) { clearTimeout(timer); ok(`:${got.trim()}`); } });
      x.on('exit', (code) => { clearTimeout(timer); fail(new Error(`Xvfb exited (${code}): ${err}`)); });
    });
    return { pid: x.pid, display };
  } catch (e) {
    await endGroup(x.pid);
    throw e;
  }
}

/** Starts a WebKitWebDriver on a free port of 127.0.0.1; resolves once it answers /status. */
async function startWebKitDriver(display) {
  for (let attempt = 0; ; attempt++) {
    const port = await freePort();
    const d = spawnGroup('WebKitWebDriver', [`--port=${port}`, '--host=127.0.0.1'], { env: { ...process.env, DISPLAY: display } });
    let exited = false;
    d.on('exit', () => { exited = true; });
    const url = `http://127.0.0.1:${port}`;
    const until = Date.now() + 10000;
    while (!exited && Date.now() < until) {
      try {
        if ((await fetch(`${url}/status`)).ok) return { pid: d.pid, url };
      } catch { /* not listening yet */ }
      await sleep(50);
    }
    await endGroup(d.pid);
    if (attempt >= 2) throw new Error(`WebKitWebDriver did not start on ${url}`);
  }
}

const SELENIUM_KEYS = {
  ArrowLeft: 'ARROW_LEFT', ArrowRight: 'ARROW_RIGHT', ArrowUp: 'ARROW_UP', ArrowDown: 'ARROW_DOWN',
  Enter: 'ENTER', Escape: 'ESCAPE', Tab: 'TAB', Backspace: 'BACK_SPACE', Delete: 'DELETE',
  Home: 'HOME', End: 'END', PageUp: 'PAGE_UP', PageDown: 'PAGE_DOWN', Space: 'SPACE',
  Shift: 'SHIFT', Control: 'CONTROL', Alt: 'ALT', Meta: 'META',
};

async function startWebKit() {
  const { Builder, Key, Origin, Button } = await import('selenium-webdriver');
  const xvfb = await startXvfb();
  const pids = [xvfb.pid];
  const keyOf = (k) => {
    if (SELENIUM_KEYS[k]) return Key[SELENIUM_KEYS[k]];
    if ([...k].length === 1) return k;
    throw new Error(`webkit: no WebDriver key for ${JSON.stringify(k)}`);
  };
  return {
    pids,
    display: xvfb.display,
    async open({ width, height }) {
      // One WebKitWebDriver (and so one MiniBrowser) per tab: its processes end with the tab.
      const server = await startWebKitDriver(xvfb.display);
      pids.push(server.pid);
      let driver;
      try {
        driver = await new Builder().usingServer(server.url).withCapabilities({
          browserName: 'MiniBrowser',
          'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
        }).build();
        await driver.manage().setTimeouts({ script: 60000, pageLoad: READY });
        // The window's size includes MiniBrowser's toolbar: correct by the viewport it gives.
        // Without a window manager the resize lands asynchronously: measure until it has, a few times.
        await driver.manage().window().setRect({ x: 0, y: 0, width, height });
        let [w2, h2] = [0, 0];
        for (let tries = 0; tries < 20 && (w2 !== width || h2 !== height); tries++) {
          const [w, h] = await driver.executeScript('return [innerWidth, innerHeight]');
          if (w === width && h === height) [w2, h2] = [w, h];
          else {
            const rect = await driver.manage().window().getRect();
            await driver.manage().window().setRect({ width: rect.width + width - w, height: rect.height + height - h });
            await sleep(150);
            [w2, h2] = await driver.executeScript('return [innerWidth, innerHeight]');
          }
        }
        if (w2 !== width || h2 !== height) {
          // MiniBrowser's toolbar keeps its window from getting narrower than a ~447 px viewport.
          throw new Error(`webkit: asked for a ${width}×${height} viewport, MiniBrowser gives ${w2}×${h2}`);
        }
      } catch (e) {
        await driver?.quit().catch(() => {});
        await endGroup(server.pid);
        throw e;
      }
      const actions = () => driver.actions({ async: true });
      const at = (v) => Math.round(v); // classic WebDriver pointer positions are whole CSS px
      return new Tab('webkit', {
        // No console events reach WebDriver (no BiDi) and no script runs before the page's own:
        // problems are collected by in-page listeners installed right after each load.
        evaluate: (expr) => driver.executeAsyncScript(`const done = arguments[arguments.length - 1];
          (${expr}).then(done, (e) => done(JSON.stringify({ e: String(e && e.message || e), thrown: true })));`)
          .then((out) => {
            const r = out && JSON.parse(out);
            if (r?.thrown) throw new Error(r.e);
            return out;
          }),
        navigate: (url) => driver.get(url),
        // No script runs before the page's own under classic WebDriver: the collector starts here.
        loaded: () => driver.executeScript(`(${collector})()`),
        pointer: async (steps) => {
          let a = actions();
          for (const s of steps) {
            if (s.type === 'move') a = a.move({ x: at(s.x), y: at(s.y), origin: Origin.VIEWPORT, duration: 0 });
            else if (s.type === 'down') a = a.press(Button.LEFT);
            else if (s.type === 'up') a = a.release(Button.LEFT);
            else a = a.pause(s.ms, a.mouse()); // the mouse's only: see wheel
          }
          await a.perform();
        },
        // WebKit keeps a wheel source's scroll after its chain and, when the source next takes
        // part in a chain (a pause for all devices will do), scrolls it back: a -200 wheel becomes a
        // +200 wheel in the next drag. Releasing the input state after each wheel prevents it.
        wheel: async (x, y, deltaY) => {
          await actions().scroll(at(x), at(y), 0, Math.round(deltaY), Origin.VIEWPORT).perform();
          await actions().clear();
        },
        key: async ({ modifiers, key }) => {
          let a = actions();
          for (const m of modifiers) a = a.keyDown(keyOf(m));
          a = a.keyDown(keyOf(key)).keyUp(keyOf(key));
          for (const m of [...modifiers].reverse()) a = a.keyUp(keyOf(m));
          await a.perform();
        },
        type: (text) => actions().sendKeys(text).perform(),
        screenshot: async (path) => writeFile(path, Buffer.from(await driver.takeScreenshot(), 'base64')),
        close: async () => {
          await driver.quit().catch(() => {});
          await endGroup(server.pid);
        },
      });
    },
    /**
     * WebKit only: the console errors of loading `url`, seen by running MiniBrowser directly with
     * its console written to stdout (under WebDriver the console reaches no one), for `ms` ms or
     * until a line matches `until`. Best effort: a fixed window from MiniBrowser's start, which
     * takes 1–4 s here on a busy machine; what a page logs after it goes unseen. (--private would
     * be cleaner, but with it nothing reaches stdout.)
     */
    async consoleErrors(url, { ms = 8000, until = null } = {}) {
      const home = await mkdtemp(join(tmpdir(), 'finger-ik-minibrowser-'));
      folders.add(home);
      const b = spawnGroup(MINIBROWSER, ['--enable-write-console-messages-to-stdout=true', url], {
        stdio: ['ignore', 'pipe', 'pipe'],
        env: { ...process.env, DISPLAY: xvfb.display, HOME: home, XDG_DATA_HOME: join(home, 'data'), XDG_CACHE_HOME: join(home, 'cache'), XDG_CONFIG_HOME: join(home, 'config') },
      });
      let out = '';
      await new Promise((ok) => {
        const timer = setTimeout(ok, ms);
        const seen = (d) => {
          out += d;
          if (until && until.test(out)) { clearTimeout(timer); ok(); }
        };
        b.stdout.on('data', seen);
        b.stderr.on('data', seen);
      });
      await endGroup(b.pid);
      await rm(home, { recursive: true, force: true });
      folders.delete(home);
      return out.split('\n').filter((l) => /CONSOLE .*ERROR/.test(l));
    },
    async close() {
      await endGroup(xvfb.pid);
    },
  };
}

// ---- the engine --------------------------------------------------------------------------------

const starters = { chromium: startChromium, firefox: startFirefox, webkit: startWebKit };

/** Starts one engine; resolves to { name, open(url, { width, height }) → Tab, close() }.
 * close() ends every process it started (Xvfb, WebKitWebDriver, browsers), by PID. */
export async function startEngine(name) {
  const start = starters[name];
  if (!start) throw new Error(`no engine ${JSON.stringify(name)}: the engines are ${ENGINE_NAMES.join(', ')}`);
  const e = await start();
  const tabs = new Set();
  const engine = {
    name,
    /** The PIDs of the processes (group leaders) this engine started, for a leak check. */
    pids: e.pids,
    async open(url, { width = 1280, height = 800 } = {}) {
      const tab = await e.open({ width, height });
      tabs.add(tab);
      const close = tab.close.bind(tab);
      tab.close = async () => { tabs.delete(tab); await close(); };
      if (url) {
        try {
          await tab.goto(url);
        } catch (err) {
          await tab.close();
          throw err;
        }
      }
      return tab;
    },
    async close() {
      for (const tab of [...tabs]) await tab.close().catch(() => {});
      await e.close();
      for (const pid of e.pids) if (pid) await endGroup(pid);
    },
  };
  if (e.consoleErrors) engine.consoleErrors = e.consoleErrors;
  return engine;
}

/** True while a process group this module started still has a live process (for leak checks). */
export const groupAlive = alive;
