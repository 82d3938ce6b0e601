// Presentation mode (its button, the p key, Esc, present=1 in a link): the canvas fills the window,
// its text is 1.75× larger, the status and the lesson's claim lie over it. The dark scheme and
// more contrast, each checked with axe-core; and the distal phalanx stays visible with the pad on
// the wall, in every palette. Expected values come from the viewport, the canvas's own
// data-viewport mapping and forward kinematics written out here (geometry.js).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { serveDist, launch, openPage, screenshot, pageHadItsChance } from './harness.js';
import { joints, LENGTHS, canvasPixelsAt } from './geometry.js';

const require = createRequire(import.meta.url);
const axeSource = readFile(require.resolve('axe-core/axe.min.js'), 'utf8');
const PROJECTOR = { width: 1280, height: 720, deviceScaleFactor: 1 };

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

/** Records the font of every text drawn on the finger canvas (and its static layer) from now on. */
const recordFonts = (page) => page.evaluate(() => {
  const fill = CanvasRenderingContext2D.prototype.fillText;
  window.__fonts = [];
  CanvasRenderingContext2D.prototype.fillText = function (text, ...rest) {
    if (this.canvas.dataset.testid === 'canvas' || this.canvas.dataset.layer === 'static') {
      window.__fonts.push({ text: String(text), size: Number((this.font.match(/([\d.]+)px/) ?? [])[1]) });
    }
    return fill.call(this, text, ...rest);
  };
});

/** Waits for the canvas to draw a new frame after `act`, and returns the fonts drawn in it. */
async function fontsAfter(page, act) {
  const frame = await page.getAttribute('[data-testid="canvas"]', 'data-frame');
  await page.evaluate(() => { window.__fonts = []; });
  await act();
  await page.waitForFunction((f) => document.querySelector('[data-testid="canvas"]').dataset.frame !== f, frame);
  await pageHadItsChance(page);
  return page.evaluate(() => window.__fonts);
}

/** The font size (px) of the joint letter M as last drawn. */
const letterM = (fonts) => fonts.filter((f) => f.text === 'M').at(-1)?.size;

const box = (page, testid) => page.$eval(`[data-testid="${testid}"]`, (el) => {
  const r = el.getBoundingClientRect();
  return { x: r.x, y: r.y, width: r.width, height: r.height, shown: r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden' };
});
const presenting = (page) => page.evaluate(() => document.body.classList.contains('presenting'));

/** Checks that the page is in presentation mode: the canvas fills the window, the controls are
 * gone, the status (and the claim, when `claim`) lie over the canvas and are on top there. */
async function assertPresenting(page, { claim = false } = {}) {
  const { width, height } = page.viewportSize();
  assert.ok(await presenting(page), 'the body is in presentation mode');
  const canvas = await box(page, 'canvas');
  assert.ok(Math.abs(canvas.x) <= 1 && Math.abs(canvas.y) <= 1 && Math.abs(canvas.width - width) <= 2 && Math.abs(canvas.height - height) <= 2,
    `the canvas ${JSON.stringify(canvas)} fills the ${width}×${height} window`);
  assert.equal((await box(page, 'play')).shown, false, 'the playback controls are hidden');
  assert.equal(await page.getAttribute('[data-testid="canvas"]', 'data-look'), 'presentation');
  const over = ['present-status', ...(claim ? ['present-claim'] : [])];
  for (const testid of over) {
    const b = await box(page, testid);
    assert.ok(b.shown && b.x >= canvas.x && b.y >= canvas.y && b.x + b.width <= canvas.x + canvas.width + 1 && b.y + b.height <= canvas.y + canvas.height + 1,
      `${testid} ${JSON.stringify(b)} lies within the canvas ${JSON.stringify(canvas)}`);
    // On top there: the element under the middle of its box is it (or inside it), not the canvas.
    const onTop = await page.evaluate(([id, x, y]) => document.elementFromPoint(x, y)?.closest(`[data-testid="${id}"], [data-testid="present-overlay"]`) !== null,
      [testid, b.x + b.width / 2, b.y + b.height / 2]);
    assert.ok(onTop, `${testid} is drawn over the canvas`);
  }
  assert.equal(await page.textContent('[data-testid="present-status"]'), await page.textContent('[data-testid="status"]'));
}

test('the button and the p key enter presentation mode, 1.75× larger; Esc and the button leave it', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  await recordFonts(page);
  // The letters as drawn on the page, redrawn by a resize of one pixel.
  const normal = letterM(await fontsAfter(page, () => page.setViewportSize({ width: 1281, height: 720 })));
  await page.setViewportSize({ width: 1280, height: 720 });
  assert.equal(normal, 20, 'the joint letters are 20 px on the page');
  const normalBox = await box(page, 'canvas');
  assert.ok(normalBox.width < 1000 && normalBox.height < 660, `the page's canvas ${JSON.stringify(normalBox)} leaves room for the controls`);

  const big = letterM(await fontsAfter(page, () => page.click('[data-testid="presentation-toggle"]')));
  await assertPresenting(page);
  assert.ok(Math.abs(big / normal - 1.75) < 0.01, `the joint letters are ${big} px in presentation mode, ${normal} px on the page`);
  assert.equal(await page.getAttribute('[data-testid="presentation-toggle"]', 'aria-pressed'), 'true');
  await screenshot(page, 'presentation-1280x720');

  // Esc leaves; the canvas is back in the page at its size and its letters at theirs.
  const back = letterM(await fontsAfter(page, () => page.keyboard.press('Escape')));
  assert.equal(await presenting(page), false);
  assert.equal(back, normal);
  const again = await box(page, 'canvas');
  assert.ok(Math.abs(again.width - normalBox.width) <= 1 && Math.abs(again.height - normalBox.height) <= 1, `${JSON.stringify(again)} vs ${JSON.stringify(normalBox)}`);
  assert.equal(await page.getAttribute('[data-testid="canvas"]', 'data-look'), 'default');

  // The p key enters (from the page, nothing focused), the button leaves.
  await page.evaluate(() => document.activeElement?.blur());
  await page.keyboard.press('p');
  await assertPresenting(page);
  await page.click('[data-testid="presentation-toggle"]');
  assert.equal(await presenting(page), false);
  // Esc outside presentation mode changes nothing.
  await page.keyboard.press('Escape');
  assert.equal(await presenting(page), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the open lesson\'s first claim and the status line are over the canvas', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  const lesson = await page.$eval('[data-testid^="lesson-"]', (b) => b.dataset.testid);
  await page.click(`[data-testid="${lesson}"]`);
  await page.waitForSelector('[data-testid="lesson-card"] .statement');
  const statement = await page.textContent('[data-testid="lesson-card"] .statement');
  const title = await page.textContent('#lesson-title');
  await page.click('[data-testid="presentation-toggle"]');
  await assertPresenting(page, { claim: true });
  const claim = await page.textContent('[data-testid="present-claim"]');
  assert.ok(claim.startsWith(`${title}: ${statement}`), `the claim over the canvas: ${claim}`);
  await screenshot(page, 'presentation-lesson-1280x720');
  assert.deepEqual(problems, []);
  await context.close();
});

test('present=1 in a link opens in presentation mode, and the copied link carries it', async () => {
  const { page, problems, context } = await openPage(browser, `${server.url}?finger=middle&present=1`, PROJECTOR);
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: server.url.replace(/\/$/, '') });
  await assertPresenting(page);
  assert.equal(await page.$$eval('[data-testid="read-notices"]', (n) => n.length), 0, 'the link reads without a notice');
  // copy link is hidden in presentation mode: pressed through the DOM, as a keyboard user leaving it would find it.
  await page.$eval('[data-testid="copy-link"]', (b) => b.click());
  await page.waitForFunction(() => document.querySelector('[data-testid="share-link"]').value !== '');
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  const query = new URL(copied).searchParams;
  assert.equal(query.get('present'), '1', copied);
  assert.equal(query.get('finger'), 'middle', copied);
  // Leaving drops it from the page's own address (a moment later) and from the next copy.
  await page.keyboard.press('Escape');
  assert.equal(await presenting(page), false);
  await page.$eval('[data-testid="copy-link"]', (b) => b.click());
  let after = copied;
  for (let i = 0; i < 50 && after === copied; i += 1) {
    await pageHadItsChance(page, { ms: 20 });
    after = await page.evaluate(() => navigator.clipboard.readText());
  }
  assert.equal(new URL(after).searchParams.get('present'), null, after);
  await page.waitForFunction(() => !location.search.includes('present='), null, { timeout: 5000 });
  // A fresh page without a link (the scene kept in the browser) opens on the page.
  const fresh = await context.newPage();
  await fresh.goto(server.url);
  await fresh.waitForSelector('body[data-ready="true"]');
  assert.equal(await presenting(fresh), false);
  assert.deepEqual(problems, []);
  await context.close();
});

/** Runs axe-core in the page and returns its serious and critical violations. */
async function seriousAxe(page) {
  await page.evaluate(await axeSource);
  return page.evaluate(async () => {
    const result = await window.axe.run(document, { resultTypes: ['violations'] });
    return result.violations.filter((v) => ['serious', 'critical'].includes(v.impact))
      .map((v) => ({ id: v.id, impact: v.impact, targets: v.nodes.slice(0, 4).map((n) => `${n.target.join(' ')}: ${n.failureSummary}`) }));
  });
}

/** The relative luminance (WCAG) of a CSS rgb() colour. */
function luminance(css) {
  const [r, g, b] = css.match(/[\d.]+/g).slice(0, 3).map((v) => {
    const x = Number(v) / 255;
    return x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

for (const [name, media] of [['the dark scheme', { colorScheme: 'dark' }], ['more contrast', { contrast: 'more' }], ['dark and more contrast', { colorScheme: 'dark', contrast: 'more' }]]) {
  test(`axe-core finds no serious or critical violation under ${name}, the help open or not`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
    await page.emulateMedia(media);
    await pageHadItsChance(page, { ms: 50 });
    const dark = media.colorScheme === 'dark';
    const background = await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
    if (dark) {
      assert.ok(luminance(background) < 0.03, `the page's background ${background} is dark`);
      assert.equal(await page.getAttribute('[data-testid="canvas"]', 'data-look'), 'dark');
      // The canvas's own pixels: its top-left corner (margin, no mark) is the dark palette's background.
      const corner = await page.$eval('[data-testid="canvas"]', (c) => [...c.getContext('2d').getImageData(2, 2, 1, 1).data].slice(0, 3));
      assert.ok(corner.every((v) => v < 40), `the canvas's corner ${corner} is dark`);
    } else {
      assert.ok(luminance(background) > 0.9, `the page's background ${background} is light`);
    }
    if (dark && !media.contrast) await screenshot(page, 'dark-1280x720');
    for (const state of ['page', 'help open']) {
      if (state === 'help open') await page.click('[data-testid="help-open"]');
      const bad = await seriousAxe(page);
      assert.deepEqual(bad, [], `${name}, ${state}: ${JSON.stringify(bad, null, 1)}`);
    }
    assert.deepEqual(problems, []);
    await context.close();
  });
}

// The index finger with its pad on the wall: the distal phalanx D–E lies along y = −18 mm,
// pointing away from the palm. The DIP joint may extend to 0.8 rad here (the link's limits),
// so θD = −(θM + θP) brings the distal phalanx level. θM = −0.1 rad; θP puts D on the wall
// (1 µm above it, so that no joint is inside): L1 sin θM + L2 sin(θM + θP) = −18.
const [L1, L2] = LENGTHS.index;
const thetaM = -0.1;
const thetaP = Math.asin((-18 + 1e-3 - L1 * Math.sin(thetaM)) / L2) - thetaM;
const padPose = [thetaM, thetaP, -(thetaM + thetaP)];
const padLink = `finger=index&model=free&lim=-1.0471975511965976,1.0471975511965976,-2.0943951023931953,0,-2.0943951023931953,0.8&wall=-18&solid=1&fk=1&pose=${padPose.join(',')}`;

for (const [look, distal, media, present] of [
  ['default', [0, 158, 115], {}, false],
  ['presentation', [0xDD, 0xAA, 0x33], {}, true],
  ['dark', [75, 195, 165], { colorScheme: 'dark' }, false],
]) {
  test(`the distal phalanx stays visible, in its own colour, with the pad on the wall (${look} palette)`, async () => {
    const { page, problems, context } = await openPage(browser, `${server.url}?${padLink}${present ? '&present=1' : ''}`, PROJECTOR);
    await page.emulateMedia(media);
    await pageHadItsChance(page, { ms: 50 });
    assert.equal(await page.getAttribute('[data-testid="canvas"]', 'data-look'), look);
    const [, , D, E] = joints(padPose, LENGTHS.index);
    assert.ok(Math.abs(D[1] + 18) < 0.01 && Math.abs(E[1] + 18) < 0.01 && E[0] > D[0], `D ${D} and E ${E} lie on the wall`);
    assert.ok(padPose[1] < 0 && padPose[2] > 0 && padPose[2] < 0.8, `the pose ${padPose} is inside the link's limits`);
    assert.match(await page.textContent('[data-testid="status"]'), /forward kinematics/);
    assert.doesNotMatch(await page.textContent('[data-testid="status"]'), /inside the wall/);
    // Five points along the middle of D–E (clear of the joints' dots): each carries the distal colour.
    const along = [0.3, 0.4, 0.5, 0.6, 0.7].map((t) => [D[0] + t * (E[0] - D[0]), D[1] + t * (E[1] - D[1])]);
    const samples = await page.evaluate(canvasPixelsAt, { points: along, r: 0 });
    await screenshot(page, `pad-on-wall-${look}`);
    const off = samples.filter((s) => !s.pixels?.[0]?.every((v, k) => Math.abs(v - distal[k]) <= 12));
    assert.deepEqual(off.map((s) => ({ at: s.at, rgb: s.pixels?.[0] })), [], `the distal phalanx ${distal} along the wall`);
    assert.deepEqual(problems, []);
    await context.close();
  });
}
