// Robustness of the page: a panic inside the wasm module shows a banner with working buttons
// instead of a dead page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, Lab } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

test('a panic shows the error banner; "reset scene" brings back a working page with the report\'s scene', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.select('finger-select', 'little');
  // The debug-only trigger: an event only code in the page (the console, a test) can send.
  await page.evaluate(() => window.dispatchEvent(new Event('finger-ik-debug-panic')));
  const banner = await page.waitForSelector('[data-testid="panic-banner"]', { timeout: 5000 });
  assert.match(await banner.textContent(), /internal error/);
  assert.match(await page.textContent('.panic-detail'), /debug panic requested by the page/);
  assert.equal(await page.evaluate(() => document.activeElement?.dataset.testid), 'panic-reset');
  // The panic itself is the only problem: its console message and the trap that ends the module.
  assert.ok(problems.length >= 1 && problems.every((p) => /debug panic requested|unreachable|RuntimeError/.test(p)), problems.join('\n'));
  problems.length = 0;
  await Promise.all([page.waitForNavigation(), page.click('[data-testid="panic-reset"]')]);
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.$('[data-testid="panic-banner"]'), null);
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index', 'reset: the report\'s scene');
  assert.match(await lab.status(), /^converged after 5 iterations/);
  // And it works: a click on the canvas solves.
  await lab.clickAt([30, -30]);
  assert.match(await lab.status(), /^converged after \d+ iterations/);
  assert.deepEqual(problems, []);
});
