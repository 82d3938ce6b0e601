// The page at a projector's 1280×720 and a phone's 390×844: everything fits, nothing scrolls
// sideways, touch targets are big enough; screenshots for people to look at (and the README).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

for (const [name, width, height, scale] of [['projector-1280x720', 1280, 720, 1], ['phone-390x844', 390, 844, 3]]) {
  test(`at ${name} the lab fits without sideways scrolling`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, { width, height, deviceScaleFactor: scale });
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 0, `the page is ${overflow} px wider than the window`);
    const canvas = await page.$eval('[data-testid="canvas"]', (c) => {
      const r = c.getBoundingClientRect();
      return { left: r.left, right: r.right, top: r.top, width: r.width, backing: c.width };
    });
    assert.ok(canvas.left >= 0 && canvas.right <= width, `canvas spans ${canvas.left}..${canvas.right}`);
    assert.ok(canvas.width >= Math.min(width - 40, 600), `canvas only ${canvas.width} px wide`);
    assert.equal(canvas.backing, Math.round(canvas.width * scale) - 2 * scale, 'sharp: backing store = CSS content box × devicePixelRatio');
    // Touch targets of the playback buttons are at least 44 × 44 CSS px.
    const small = await page.$$eval('.playback button', (bs) => bs.map((b) => b.getBoundingClientRect()).filter((r) => r.width < 44 || r.height < 44).length);
    assert.equal(small, 0, 'every playback button is at least 44 px square');
    if (width >= 1000) {
      // On a projector the canvas and the status line are visible without scrolling.
      const status = await page.$eval('[data-testid="status"]', (s) => s.getBoundingClientRect().bottom);
      assert.ok(status <= height, `the status line ends at ${status} px, below the ${height} px window`);
    }
    await screenshot(page, name);
    assert.deepEqual(problems, []);
    await context.close();
  });
}
