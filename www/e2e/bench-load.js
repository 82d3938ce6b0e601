// Page-load benchmark (not a test): page load → first drawn frame on localhost in headless
// Chromium, over RUNS fresh browser contexts (empty cache each time). "First drawn frame" is
// the first time the canvas's data-frame attribute is set (the app sets it after each redraw),
// measured from navigation start; also the wasm's arrival (its resource timing) for context.
// Prints median and p95. Run after `bash .ci/build`:  node www/e2e/bench-load.js
import { serveDist, launch } from './harness.js';

const RUNS = Number(process.env.RUNS ?? 10);
const server = await serveDist();
const browser = await launch();
const firsts = [];
const wasms = [];
try {
  for (let run = 0; run < RUNS; run++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    // Before any of the page's scripts: note when a data-frame attribute first appears.
    await context.addInitScript(() => {
      new MutationObserver((_, observer) => {
        if (window.__firstFrame === undefined && document.querySelector('canvas[data-frame]')) {
          window.__firstFrame = performance.now();
          observer.disconnect();
        }
      }).observe(document, { subtree: true, attributes: true, childList: true, attributeFilter: ['data-frame'] });
    });
    const page = await context.newPage();
    await page.goto(server.url);
    await page.waitForFunction(() => window.__firstFrame !== undefined, null, { timeout: 20000 });
    const { first, wasm } = await page.evaluate(() => ({
      first: window.__firstFrame,
      wasm: performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm'))?.responseEnd ?? NaN,
    }));
    firsts.push(first);
    wasms.push(wasm);
    await context.close();
  }
} finally {
  await browser.close();
  await server.close();
}
const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const at = (q) => s[Math.min(s.length - 1, Math.floor(q * s.length))];
  return `median ${at(0.5).toFixed(1)} ms, p95 ${at(0.95).toFixed(1)} ms`;
};
console.log(`page load → first drawn frame over ${RUNS} fresh loads: ${stats(firsts)} (wasm received: ${stats(wasms)})`);
