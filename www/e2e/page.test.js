// The page loads the wasm, solves the report's run (1) and draws the index finger with plotters.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, countColour } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

test('the page shows run (1): converged after 5 iterations at the report\'s tip', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  // Run (1)'s pose has D inside the object, and the status says so.
  assert.equal(await page.textContent('[data-testid="status"]'), "converged after 5 iterations (tip 0.0054 mm from the target); D is 6.1 mm inside the wall");
  assert.equal(await page.textContent('[data-testid="tip"]'), 'x = 11.995 mm, y = -17.998 mm');
  await screenshot(page, 'page-1280x800');
  assert.deepEqual(problems, []);
  await context.close();
});

test('plotters drew the three phalanges in their colours, sharp at devicePixelRatio 2', async () => {
  const { page, problems, context } = await openPage(browser, server.url, { deviceScaleFactor: 2 });
  const size = await page.$eval('[data-testid="canvas"]', (c) => [c.width, c.height, c.clientWidth]);
  assert.equal(size[0], 2 * size[2], 'canvas backing store is twice its CSS width');
  // Proximal blue, intermediate vermilion, distal green (Okabe–Ito): each a thick stroke.
  for (const colour of [[0, 114, 178], [213, 94, 0], [0, 158, 115]]) {
    const n = await countColour(page, colour);
    assert.ok(n > 500, `colour ${colour} covers ${n} pixels`);
  }
  await screenshot(page, 'page-dpr2');
  assert.deepEqual(problems, []);
  await context.close();
});
