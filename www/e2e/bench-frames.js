// Frame-time benchmark (not a test): a scripted 200-step drag of the target in headless
// Chromium; for each pointer move, the time from the event to the end of the redraw it caused
// (the canvas's data-frame attribute changes when a frame is drawn). Prints median and p95.
// Also the time from navigation to the first drawn frame.
// Run after `bash .ci/build`:  node www/e2e/bench-frames.js
import { serveDist, launch, pagePoint } from './harness.js';

const STEPS = 200;
const server = await serveDist();
const browser = await launch();
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const t0 = Date.now();
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready="true"]');
  const firstFrame = await page.evaluate(() => performance.now());
  const wall = Date.now() - t0;
  await page.evaluate(() => {
    const canvas = document.querySelector('[data-testid="canvas"]');
    window.__frameTimes = [];
    let pending = null;
    canvas.addEventListener('pointermove', (e) => { pending = e.timeStamp; }, { capture: true });
    new MutationObserver(() => {
      if (pending !== null) { window.__frameTimes.push(performance.now() - pending); pending = null; }
    }).observe(canvas, { attributes: true, attributeFilter: ['data-frame'] });
  });
  if (process.env.NO_OVERLAY) await page.click('[data-testid="workspace-toggle"]');
  // Drag from above the wall on a circle through the workspace, one move per frame.
  const start = await pagePoint(page, [40, 10]);
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  for (let i = 1; i <= STEPS; i++) {
    const a = (i / STEPS) * 2 * Math.PI;
    const p = await pagePoint(page, [40 + 20 * Math.cos(a) - 20, 10 + 25 * Math.sin(a) - 20]);
    await page.mouse.move(p.x, p.y);
    await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok())));
  }
  await page.mouse.up();
  const times = (await page.evaluate(() => window.__frameTimes)).sort((a, b) => a - b);
  const at = (q) => times[Math.min(times.length - 1, Math.floor(q * times.length))];
  console.log(`pointer move → redrawn frame over a ${STEPS}-step drag: ${times.length} frames, ` +
    `median ${at(0.5).toFixed(2)} ms, p95 ${at(0.95).toFixed(2)} ms, max ${times[times.length - 1].toFixed(2)} ms`);
  console.log(`page load → first drawn frame: ${firstFrame.toFixed(0)} ms after navigation start (${wall} ms wall clock)`);
  await context.close();
} finally {
  await browser.close();
  await server.close();
}
