// Exports a teacher can use: the PNG at 2× and 3× with its caption strip, the run's iterations as
// a WebM video (or an animated GIF where MediaRecorder is missing) at the playback speed, Cancel,
// and "copy link" from a file:// page. The files are decoded here (PNG IHDR, WebM's EBML blocks,
// GIF's blocks) and checked against the page's own readouts and the speed the test sets.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { serveDist, launch, openPage, distDir, screenshot } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

async function download(page, testid, timeout = 60000) {
  const [file] = await Promise.all([page.waitForEvent('download', { timeout }), page.click(`[data-testid="${testid}"]`)]);
  return { name: file.suggestedFilename(), bytes: await readFile(await file.path()) };
}

const text = (page, testid) => page.textContent(`[data-testid="${testid}"]`);

/** Sets the playback speed through its slider, at the position nearest to `rate` iterations per
 * second (logarithmic over 0.5–200 it/s in 100 steps), and returns the rate the page plays at. */
async function setSpeed(page, rate) {
  const position = Math.round((100 * Math.log(rate / 0.5)) / Math.log(200 / 0.5));
  await page.$eval('[data-testid="speed"]', (e, v) => { e.value = v; e.dispatchEvent(new Event('input', { bubbles: true })); }, String(position));
  const played = Number(await page.getAttribute('[data-testid="speed-rate"]', 'data-rate'));
  assert.ok(Math.abs(played / (0.5 * 400 ** (position / 100)) - 1) < 1e-9, `the slider at ${position} plays ${played} it/s`);
  return played;
}

/** The canvas's CSS size. */
const cssSize = (page) => page.$eval('[data-testid="canvas"]', (c) => [c.clientWidth, c.clientHeight]);

/** Dark pixels (all channels < 100) in rows [top, bottom) of a PNG, counted by the page's own decoder. */
async function darkPixels(page, png, top, bottom) {
  return page.evaluate(async ([b64, top, bottom]) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    [c.width, c.height] = [img.width, img.height];
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, top, img.width, bottom - top).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 100 && d[i + 1] < 100 && d[i + 2] < 100) n += 1;
    return n;
  }, [png.toString('base64'), top, bottom]);
}

test('the PNG is 2× (default) or 3× the canvas\'s CSS size plus a caption strip that names the scene', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const [cw, ch] = await cssSize(page);
  // The caption's words, written from the page's own readouts.
  const [tx, ty] = (await text(page, 'target')).match(/-?\d+\.\d+/g);
  const minus = (v) => v.replace('-', '\u2212');
  const facts = `index finger · coupled model · solver: report (Newton + pinv) · target x = ${minus(tx)} mm, y = ${minus(ty)} mm · ${await text(page, 'iteration')}`;
  const status = `status: ${await text(page, 'status')}`;
  const strips = {};
  for (const scale of [2, 3]) {
    if (scale !== 2) await page.selectOption('[data-testid="export-scale"]', String(scale));
    const png = await download(page, 'export-png');
    assert.equal(png.name, `finger-ik-index-coupled-canvas-${scale}x.png`);
    assert.deepEqual([...png.bytes.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'the PNG signature');
    assert.equal(png.bytes.subarray(12, 16).toString('latin1'), 'IHDR');
    const [w, h] = [png.bytes.readUInt32BE(16), png.bytes.readUInt32BE(20)];
    assert.equal(w, scale * cw, `width ${w} = ${scale} × ${cw} CSS px`);
    const strip = h - scale * ch;
    assert.ok(strip >= scale * 30 && strip <= scale * 120, `a caption strip of ${strip} px below ${scale} × ${ch} px`);
    strips[scale] = strip / scale;
    assert.equal(await page.getAttribute('[data-testid="export-png"]', 'data-size'), `${w}x${h}`);
    assert.equal(await page.getAttribute('[data-testid="export-png"]', 'data-caption'), `${facts}\n${status}`);
    // The strip carries text (dark pixels) and the drawing above it is drawn, not blank.
    const inStrip = await darkPixels(page, png.bytes, scale * ch + 2 * scale, h);
    assert.ok(inStrip > 200 * scale, `${inStrip} dark caption pixels`);
    assert.ok(await darkPixels(page, png.bytes, 0, scale * ch) > 1000 * scale, 'the drawing has its axes and labels');
    assert.match(await text(page, 'share-message'), new RegExp(`^saved finger-ik-index-coupled-canvas-${scale}x\\.png \\(${w} × ${h} px, with its caption\\)$`));
  }
  // The strip scales with the picture (the same caption lines at both scales, ±1 px of rounding).
  assert.ok(Math.abs(strips[2] - strips[3]) <= 1, `strips ${strips[2]} and ${strips[3]} CSS px`);
  assert.deepEqual(problems, []);
});

/** The frames of a WebM file: the times (ms) of its SimpleBlocks and Blocks, from its EBML elements. */
function webmFrames(buf) {
  const vint = (pos, keepMarker) => {
    const first = buf[pos];
    let len = 1;
    while (len <= 8 && !(first & (0x100 >> len))) len += 1;
    let value = keepMarker ? first : first & ((0x100 >> len) - 1);
    let ones = value === (0x100 >> len) - 1;
    for (let i = 1; i < len; i += 1) { value = value * 256 + buf[pos + i]; if (buf[pos + i] !== 0xff) ones = false; }
    return { len, value, unknown: ones };
  };
  const masters = new Set([0x18538067, 0x1f43b675, 0xa0]);
  const times = [];
  let cluster = 0;
  const walk = (start, end) => {
    let pos = start;
    while (pos < end) {
      const id = vint(pos, true);
      const size = vint(pos + id.len, false);
      const data = pos + id.len + size.len;
      const stop = size.unknown ? end : Math.min(end, data + size.value);
      if (masters.has(id.value)) walk(data, stop);
      else if (id.value === 0xe7) cluster = buf.readUIntBE(data, size.value);
      else if (id.value === 0xa3 || id.value === 0xa1) {
        const track = vint(data, false);
        times.push(cluster + buf.readInt16BE(data + track.len));
      }
      pos = stop;
    }
  };
  walk(0, buf.length);
  return times;
}

test('the animation is a WebM video with a frame per iteration at the playback speed, and the page keeps its scene', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const rate = await setSpeed(page, 2);
  await page.$eval('[data-testid="scrubber"]', (e) => { e.value = '2'; e.dispatchEvent(new Event('input', { bubbles: true })); });
  const shown = await text(page, 'iteration');
  const last = Number(shown.match(/of (\d+)/)[1]);
  assert.equal(shown, `iteration 2 of ${last}`);
  assert.equal(await page.getAttribute('[data-testid="export-video"]', 'data-kind'), 'WebM');
  const started = Date.now();
  const [file] = await Promise.all([
    page.waitForEvent('download', { timeout: 60000 }),
    (async () => {
      await page.click('[data-testid="export-video"]');
      // While it records: a progress bar out of the frames, and Cancel.
      const seen = await page.waitForFunction(() => {
        const bar = document.querySelector('[data-testid="export-progress"]');
        return bar && { max: bar.max, cancel: !!document.querySelector('[data-testid="export-cancel"]') };
      });
      assert.deepEqual(await seen.jsonValue(), { max: last + 1, cancel: true });
    })(),
  ]);
  const took = Date.now() - started;
  const bytes = await readFile(await file.path());
  assert.equal(file.suggestedFilename(), 'finger-ik-index-coupled-iterations.webm');
  assert.deepEqual([...bytes.subarray(0, 4)], [0x1a, 0x45, 0xdf, 0xa3], 'the EBML magic');
  const times = webmFrames(bytes);
  // A frame per iteration (0 … last), and the last one pushed again so that it lasts too.
  assert.ok(times.length >= last + 1, `${times.length} frames for ${last + 1} iterations`);
  // The last iteration comes `last` holds of 1/rate s after the first (its own hold may lose its
  // closing frame to a busy encoder): 5 % for the frame clock's jitter.
  const duration = times[times.length - 1] - times[0];
  assert.ok(duration >= 0.95 * (1000 * last) / rate, `${duration} ms for ${last + 1} iterations at ${rate} it/s`);
  assert.ok(took >= (1000 * last) / rate, `recorded in real time: ${took} ms`);
  assert.match(await text(page, 'share-message'), new RegExp(`^saved finger-ik-index-coupled-iterations\\.webm \\(${last + 1} iterations, `));
  // The page's scene is as it was: the same iteration shown, no progress left.
  assert.equal(await text(page, 'iteration'), shown);
  assert.equal(await page.$('[data-testid="export-progress"]'), null);
  assert.deepEqual(problems, []);
});

test('Cancel stops the recording at once and saves nothing', async () => {
  const { page, problems } = await openPage(browser, server.url);
  await setSpeed(page, 2);
  const downloads = [];
  page.on('download', (d) => downloads.push(d.suggestedFilename()));
  await page.click('[data-testid="export-video"]');
  await page.waitForSelector('[data-testid="export-progress"]');
  assert.equal(await page.isDisabled('[data-testid="export-video"]'), true, 'one recording at a time');
  await page.click('[data-testid="export-cancel"]');
  await page.waitForSelector('[data-testid="export-progress"]', { state: 'detached', timeout: 2000 });
  assert.equal(await text(page, 'share-message'), 'animation cancelled: nothing was saved');
  // Longer than the whole run would take at 2 it/s: still no file.
  await page.waitForTimeout(3500);
  assert.deepEqual(downloads, []);
  assert.equal(await page.isDisabled('[data-testid="export-video"]'), false);
  assert.deepEqual(problems, []);
});

/** The frames of a GIF: its image descriptors and their delays (hundredths of a second). */
function gifFrames(buf) {
  let pos = 13;
  if (buf[10] & 0x80) pos += 3 * (2 << (buf[10] & 7));
  const subBlocks = () => { while (buf[pos] !== 0) pos += buf[pos] + 1; pos += 1; };
  const delays = [];
  let delay = null;
  let images = 0;
  while (pos < buf.length && buf[pos] !== 0x3b) {
    if (buf[pos] === 0x21) {
      if (buf[pos + 1] === 0xf9) delay = buf.readUInt16LE(pos + 4);
      pos += 2;
      subBlocks();
    } else if (buf[pos] === 0x2c) {
      const flags = buf[pos + 9];
      pos += 10;
      if (flags & 0x80) pos += 3 * (2 << (flags & 7));
      pos += 1;
      subBlocks();
      images += 1;
      delays.push(delay);
    } else throw new Error(`unexpected GIF block 0x${buf[pos].toString(16)} at ${pos}`);
  }
  assert.equal(buf[pos], 0x3b, 'the GIF trailer');
  return { images, delays };
}

test('without MediaRecorder the animation is an animated GIF, a frame per iteration at the playback speed', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(() => { delete window.MediaRecorder; });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (msg) => { if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`); });
  page.on('pageerror', (err) => problems.push(`uncaught: ${err.message}`));
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  assert.equal(await page.evaluate(() => typeof window.MediaRecorder), 'undefined');
  assert.equal(await page.getAttribute('[data-testid="export-video"]', 'data-kind'), 'GIF');
  assert.equal(await text(page, 'export-video'), 'animation (GIF)');
  const rate = await setSpeed(page, 4);
  const shown = await text(page, 'iteration');
  const last = Number(shown.match(/of (\d+)/)[1]);
  const gif = await download(page, 'export-video');
  assert.equal(gif.name, 'finger-ik-index-coupled-iterations.gif');
  assert.equal(gif.bytes.subarray(0, 6).toString('latin1'), 'GIF89a');
  const [cw, ch] = await cssSize(page);
  assert.equal(gif.bytes.readUInt16LE(6), cw, 'the GIF is at the canvas\'s CSS width');
  assert.ok(gif.bytes.readUInt16LE(8) > ch, 'with the caption strip below');
  const { images, delays } = gifFrames(gif.bytes);
  assert.equal(images, last + 1, 'a frame per iteration');
  assert.deepEqual(delays, Array(last + 1).fill(Math.round(100 / rate)), `each held 1/${rate} s, in hundredths`);
  assert.equal(await text(page, 'iteration'), shown);
  assert.deepEqual(problems, []);
  await context.close();
});

test('copy link from a file:// page says it works only on this computer and offers the scene file', async () => {
  const fileUrl = pathToFileURL(join(distDir, 'finger-ik.html')).href;
  const { page, problems, context } = await openPage(browser, fileUrl);
  await page.click('[data-testid="copy-link"]');
  assert.match(await text(page, 'share-message'), /^This link works only on this computer: the page is opened from a file \(file:\/\/\)/);
  assert.ok(await page.isVisible('[data-testid="share-save-scene"]'));
  await screenshot(page, 'exports-file-link');
  const scene = await download(page, 'share-save-scene');
  assert.equal(scene.name, 'finger-ik-index-coupled-scene.json');
  const data = JSON.parse(scene.bytes.toString('utf8'));
  assert.equal(data.finger, 'index');
  assert.match(await text(page, 'share-message'), /^saved finger-ik-index-coupled-scene\.json$/);
  assert.equal(await page.$('[data-testid="share-save-scene"]'), null, 'the offer goes with its message');
  assert.deepEqual(problems, []);
  await context.close();

  // Served over http, the link is copied (or shown to copy) as before, with no such offer.
  const served = await openPage(browser, server.url);
  await served.page.click('[data-testid="copy-link"]');
  await served.page.waitForFunction(() => document.querySelector('[data-testid="share-message"]').textContent !== '');
  assert.match(await text(served.page, 'share-message'), /^(link copied: opening it shows this very scene|the browser did not allow copying)/);
  assert.equal(await served.page.$('[data-testid="share-save-scene"]'), null);
  assert.match(await served.page.inputValue('[data-testid="share-link"]'), /^http:\/\/127\.0\.0\.1:\d+\/\?/);
  assert.deepEqual(served.problems, []);
  await served.context.close();
});
