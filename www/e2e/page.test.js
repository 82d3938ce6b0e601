// The page loads the wasm, solves the report's run (1) and draws the index finger with plotters.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, run1Failures } from './harness.js';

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

test('plotters draws run (1)\'s final pose, not its other iterations, at devicePixelRatio 1 and 2 (backing store doubled)', async () => {
  for (const deviceScaleFactor of [1, 2]) {
    const { page, problems, context } = await openPage(browser, server.url, { deviceScaleFactor });
    const size = await page.$eval('[data-testid="canvas"]', (c) => [c.width, c.height, c.clientWidth, c.clientHeight]);
    assert.deepEqual(size.slice(0, 2), [deviceScaleFactor * size[2], deviceScaleFactor * size[3]], `dpr ${deviceScaleFactor}: backing store × ${deviceScaleFactor}`);
    // Each phalanx of the report's final pose in its colour (proximal blue, intermediate
    // vermilion, distal green, Okabe–Ito) where forward kinematics puts it; the other
    // iterations' phalanges are not drawn in those colours.
    assert.deepEqual(await run1Failures(page), [], `dpr ${deviceScaleFactor}`);
    await screenshot(page, deviceScaleFactor === 2 ? 'page-dpr2' : 'page-dpr1');
    assert.deepEqual(problems, []);
    await context.close();
  }
});
