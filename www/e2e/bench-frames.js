// Frame-time benchmark (not a test): a scripted 200-step drag of the target in headless
// Chromium. For each pointer move it records
//   - the input delay: the event's timestamp → its handler starting. Chromium holds pointer
//     moves back to the start of the next display frame (rAF-aligned input), so this is up to
//     one 16.7 ms frame, whatever the page does;
//   - the redraw time: the handler starting → the redraw it caused finished and rasterised
//     (the canvas's data-frame attribute changes when a frame is drawn; reading a pixel then
//     flushes the drawing): the app's own work per move, solving and drawing, the number the
//     ≤ 8 ms target is about;
//   - the total: the event's timestamp → the redraw finished.
// Prints median and p95 of each, and as a control the input delay of a blank page. Also the time from navigation to the first drawn frame.
// Run after `bash .ci/build`:  node www/e2e/bench-frames.js   (NO_OVERLAY=1 hides the workspace;
// SOLVER=robust or SOLVER=closed drags with that solver instead of the report's; the solid wall
// is on, as by default, unless SOLID=0; WIDTH=1920 HEIGHT=1080 sizes the window, 1280×800 by default;
// JOINTSPACE=1 opens the joint-space panel, and a frame then counts as drawn when both canvases are)
import { serveDist, launch, pagePoint } from './harness.js';

const STEPS = 200;
const server = await serveDist();
const browser = await launch();
try {
  const context = await browser.newContext({ viewport: { width: Number(process.env.WIDTH ?? 1280), height: Number(process.env.HEIGHT ?? 800) } });
  const page = await context.newPage();
  const t0 = Date.now();
  const joint = process.env.JOINTSPACE === '1';
  await page.goto(joint ? `${server.url}?jointspace=1` : server.url);
  await page.waitForSelector('body[data-ready="true"]');
  if (joint) await page.waitForSelector('[data-testid="joint-space"][data-frame]');
  const firstFrame = await page.evaluate(() => performance.now());
  const wall = Date.now() - t0;
  await page.evaluate((joint) => {
    const canvas = document.querySelector('[data-testid="canvas"]');
    const panel = joint ? document.querySelector('[data-testid="joint-space"]') : null;
    window.__frames = [];
    let pending = null;
    canvas.addEventListener('pointermove', (e) => {
      pending = { event: e.timeStamp, handler: performance.now(), waiting: new Set(panel ? [canvas, panel] : [canvas]) };
    }, { capture: true });
    new MutationObserver((records) => {
      if (pending !== null) {
        for (const r of records) pending.waiting.delete(r.target);
        if (pending.waiting.size > 0) return;
        panel?.getContext('2d').getImageData(0, 0, 1, 1);
        // Reading a pixel makes Chromium rasterise the drawing commands now, so the time
        // includes putting the pixels in the canvas, not only issuing the commands.
        canvas.getContext('2d').getImageData(0, 0, 1, 1);
        const drawn = performance.now();
        window.__frames.push({ delay: pending.handler - pending.event, redraw: drawn - pending.handler, total: drawn - pending.event });
        pending = null;
      }
    }).observe(canvas.parentElement, { attributes: true, attributeFilter: ['data-frame'], subtree: true });
  }, joint);
  if (process.env.NO_OVERLAY) await page.click('[data-testid="workspace-toggle"]');
  if (process.env.SOLVER) await page.selectOption('[data-testid="solver-select"]', process.env.SOLVER);
  if (process.env.SOLID === '0') await page.uncheck('[data-testid="solid-wall"]');
  console.log(`solver ${process.env.SOLVER ?? 'report'}, solid wall ${process.env.SOLID === '0' ? 'off' : 'on'}, joint-space panel ${joint ? 'open' : 'closed'}`);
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
  const frames = await page.evaluate(() => window.__frames);
  const summary = (key) => {
    const times = frames.map((f) => f[key]).sort((a, b) => a - b);
    const at = (q) => times[Math.min(times.length - 1, Math.floor(q * times.length))];
    return `median ${at(0.5).toFixed(2)} ms, p95 ${at(0.95).toFixed(2)} ms, max ${times[times.length - 1].toFixed(2)} ms`;
  };
  console.log(`pointer move → redrawn frame over a ${STEPS}-step drag, ${frames.length} frames:`);
  console.log(`  redraw (handler → frame drawn; target ≤ 8 ms median): ${summary('redraw')}`);
  console.log(`  input delay (event → handler, Chromium's frame-aligned input): ${summary('delay')}`);
  console.log(`  total (event → frame drawn): ${summary('total')}`);
  // The control: the same drag over a blank page, which does nothing on a move. Its input
  // delay is the browser's alone.
  const blank = await context.newPage();
  await blank.setContent('<div id="pad" style="width:800px;height:600px"></div>');
  await blank.evaluate(() => {
    window.__delays = [];
    document.getElementById('pad').addEventListener('pointermove', (e) => window.__delays.push(performance.now() - e.timeStamp));
  });
  await blank.mouse.move(100, 100);
  await blank.mouse.down();
  for (let i = 1; i <= STEPS; i++) {
    await blank.mouse.move(100 + 2 * i, 100 + i);
    await blank.evaluate(() => new Promise((ok) => requestAnimationFrame(() => ok())));
  }
  await blank.mouse.up();
  const delays = (await blank.evaluate(() => window.__delays)).sort((a, b) => a - b);
  console.log(`  control, a blank page's input delay over the same drag: median ${delays[delays.length >> 1].toFixed(2)} ms, ` +
    `p95 ${delays[Math.floor(0.95 * delays.length)].toFixed(2)} ms`);
  console.log(`page load → first drawn frame: ${firstFrame.toFixed(0)} ms after navigation start (${wall} ms wall clock)`);
  await context.close();
} finally {
  await browser.close();
  await server.close();
}
