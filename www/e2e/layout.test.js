// The page at the projector's 1280×720, 1366×768, a large 1920×1080 screen, a phone's 390×844
// and the projector at 150 % browser zoom: the canvas, the status line, the playback row and a
// refused input's notice in view without scrolling; the notice also beside its control; a long
// lesson card that scrolls by itself; a drawing that grows with the window and with browser zoom;
// no sideways scrolling, touch targets big enough; screenshots for people (and the README).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { serveDist, launch, openPage, screenshot, shownAngles, Lab } from './harness.js';
import { canvasPixelsAt, checkPoseDrawn, joints, LENGTHS } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

/** The four view sizes of the issue, and each screen at 150 % browser zoom: a window of W×H
 * screen pixels is W/1.5 × H/1.5 CSS px at 1.5 device pixels each. */
const SIZES = {
  'projector-1280x720': { width: 1280, height: 720, deviceScaleFactor: 1 },
  'laptop-1366x768': { width: 1366, height: 768, deviceScaleFactor: 1 },
  'large-1920x1080': { width: 1920, height: 1080, deviceScaleFactor: 1 },
  'phone-390x844': { width: 390, height: 844, deviceScaleFactor: 3 },
  'projector-zoom-150': { width: 853, height: 480, deviceScaleFactor: 1.5 },
  'laptop-zoom-150': { width: 911, height: 512, deviceScaleFactor: 1.5 },
  'large-zoom-150': { width: 1280, height: 720, deviceScaleFactor: 1.5 },
};

/** The client box of the first element matching `selector`. */
const box = (page, selector) => page.$eval(selector, (el) => {
  const r = el.getBoundingClientRect();
  return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height };
});

/** Types a PIP minimum above its maximum: the state refuses it and says why. */
async function reversePipLimit(page) {
  await new Lab(page).setInput('limit-pip-min', 170);
  await page.waitForFunction(() => document.querySelector('[data-testid="notice"]').textContent.includes('PIP min'));
}

/** The drawn distance M–P in device (screen) pixels of the pose shown, from forward kinematics
 * written in geometry.js and the canvas's mapping; the drawing is checked to show that pose. */
async function drawnProximal(page) {
  const q = await shownAngles(page);
  assert.deepEqual(await checkPoseDrawn((f, a) => page.evaluate(f, a), q, LENGTHS.index), [], 'the pose shown is drawn');
  const [m, p] = (await page.evaluate(canvasPixelsAt, { points: joints(q, LENGTHS.index).slice(0, 2), r: 0 })).map((s) => s.at);
  return Math.hypot(p[0] - m[0], p[1] - m[1]);
}

const measured = {};
for (const [name, size] of Object.entries(SIZES)) {
  test(`at ${name} the canvas, status, playback row and a refused input's notice are in view`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, size);
    const { width, height, deviceScaleFactor: scale } = size;
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
    assert.ok(overflow <= 0, `the page is ${overflow} px wider than the window`);
    await reversePipLimit(page);
    for (const [what, selector] of [['canvas', '[data-testid="canvas"]'], ['status line', '[data-testid="status"]'],
      ['playback row', '.playback'], ['notice', '[data-testid="notice"]']]) {
      const b = await box(page, selector);
      assert.ok(b.width > 0 && b.height > 0, `${what} is shown`);
      assert.ok(b.left >= 0 && b.top >= 0 && b.right <= width && b.bottom <= height,
        `${what} spans ${b.left}..${b.right} × ${b.top}..${b.bottom}, outside the ${width}×${height} window`);
    }
    // Nothing was scrolled to get there.
    assert.equal(await page.evaluate(() => window.scrollY + document.querySelector('.stage').scrollTop), 0);
    const canvas = await page.$eval('[data-testid="canvas"]', (c) => ({ width: c.getBoundingClientRect().width, backing: c.width, backingH: c.height, cssH: c.clientHeight }));
    assert.ok(Math.abs(canvas.backing - (canvas.width - 2) * scale) <= 1, `sharp: backing store ${canvas.backing} px = CSS content box × devicePixelRatio`);
    assert.equal(canvas.backingH, Math.round(canvas.cssH * scale), 'the backing store follows the box the layout gives it');
    // Touch targets of the playback buttons are at least 44 × 44 CSS px.
    const small = await page.$$eval('.playback button, [data-testid="lessons-jump"]', (bs) => bs.map((b) => b.getBoundingClientRect())
      .filter((r) => r.width > 0 && (r.width < 44 || r.height < 44)).length);
    assert.equal(small, 0, 'every playback button is at least 44 px square');
    measured[name] = { canvasWidth: canvas.width, proximal: await drawnProximal(page) };
    await page.screenshot({ path: join(import.meta.dirname, 'screenshots', `layout-${name}.png`) });
    await screenshot(page, name);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('the canvas grows with the window: wider at 1920×1080 than at 1280×720, the finger drawn larger', () => {
  const [small, large] = [measured['projector-1280x720'], measured['large-1920x1080']];
  assert.ok(small && large, 'both sizes were measured');
  assert.ok(large.canvasWidth > small.canvasWidth * 1.35, `canvas ${large.canvasWidth} px at 1920, ${small.canvasWidth} px at 1280`);
  // The window is 1.5× as tall; at 1280×720 the fit view is already drawn at its floor of 4 CSS px
  // per mm (src/view.rs, FIT_MIN_PX_PER_MM), at 1920×1080 the whole reach fills the height.
  assert.ok(large.proximal > small.proximal * 1.25, `M–P drawn ${large.proximal.toFixed(1)} px at 1920, ${small.proximal.toFixed(1)} px at 1280`);
});

for (const [screen, plainName, zoomedName] of [['1280×720', 'projector-1280x720', 'projector-zoom-150'],
  ['1366×768', 'laptop-1366x768', 'laptop-zoom-150'], ['1920×1080', 'large-1920x1080', 'large-zoom-150']]) {
  test(`browser zoom at 150 % draws the finger larger on a ${screen} screen than at 100 %`, () => {
    const [plain, zoomed] = [measured[plainName], measured[zoomedName]];
    assert.ok(plain && zoomed, 'both were measured');
    // Both in screen pixels: device pixels of the backing store (1 per CSS px at 100 %, 1.5 at 150 %).
    assert.ok(zoomed.proximal > plain.proximal * 1.05, `M–P drawn ${zoomed.proximal.toFixed(1)} screen px at 150 %, ${plain.proximal.toFixed(1)} at 100 %`);
  });
}

for (const name of ['projector-1280x720', 'large-1920x1080', 'phone-390x844']) {
  test(`at ${name} a refused limit's notice stands right under its slider, as well as in the status area`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, SIZES[name]);
    await reversePipLimit(page);
    const shown = await page.$$eval('[data-testid="notice-here"]', (ps) => ps.filter((p) => p.getClientRects().length > 0).map((p) => p.textContent));
    const status = await page.textContent('[data-testid="notice"]');
    assert.equal(shown.length, 1, `one notice beside a control, not ${shown.length}`);
    assert.equal(`PIP min: ${shown[0]}`, status, 'the same message as the status area, which names the input');
    assert.match(shown[0], /min above max/);
    const slider = await page.$eval('[data-testid="limit-pip-min"]', (el) => { const r = el.closest('label').getBoundingClientRect(); return { left: r.left, right: r.right, bottom: r.bottom }; });
    const here = await page.$eval('[data-testid="notice-here"]:not(:empty)', (el) => { const r = el.getBoundingClientRect(); return { left: r.left, right: r.right, top: r.top }; });
    assert.ok(here.top >= slider.bottom - 1 && here.top <= slider.bottom + 12, `the notice starts ${here.top - slider.bottom} px below its slider`);
    assert.ok(here.left < slider.right && here.right > slider.left, 'and in the slider\'s column');
    // The next accepted input clears both.
    await new Lab(page).setInput('limit-pip-min', -100);
    await page.waitForFunction(() => document.querySelector('[data-testid="notice"]').textContent === '');
    assert.equal(await page.$$eval('[data-testid="notice-here"]', (ps) => ps.filter((p) => p.textContent !== '').length), 0);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

for (const name of ['projector-1280x720', 'laptop-1366x768', 'large-1920x1080', 'phone-390x844']) {
  test(`at ${name} a long lesson card scrolls inside itself and the canvas stays where it is`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, SIZES[name]);
    await page.click('[data-testid="lesson-wall"]');
    await page.waitForSelector('[data-testid="lesson-card"] .claims li:nth-child(4)');
    const card = await page.$eval('[data-testid="lesson-card"]', (c) => ({ scroll: c.scrollHeight, client: c.clientHeight, bottom: c.getBoundingClientRect().bottom }));
    assert.ok(card.scroll > card.client + 20, `the card is ${card.client} px tall and holds ${card.scroll} px: it scrolls`);
    assert.ok(card.bottom <= SIZES[name].height, `the card ends at ${card.bottom} px, inside the window`);
    const before = await box(page, '[data-testid="canvas"]');
    // Read claim 4: the card scrolls to it.
    await page.$eval('[data-testid="lesson-card"] .claims li:nth-child(4)', (li) => {
      const card = li.closest('[data-testid="lesson-card"]');
      card.scrollTop += li.getBoundingClientRect().top - card.getBoundingClientRect().top;
    });
    const claim = await box(page, '[data-testid="lesson-card"] .claims li:nth-child(4)');
    const cardBox = await box(page, '[data-testid="lesson-card"]');
    assert.ok(claim.top >= cardBox.top - 1 && claim.top < cardBox.bottom, 'claim 4 is in the card\'s view');
    assert.deepEqual(await box(page, '[data-testid="canvas"]'), before, 'the canvas did not move');
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('on the phone the lessons are one tap away, and the status and playback sit right under the canvas', async () => {
  const { page, problems, context } = await openPage(browser, server.url, SIZES['phone-390x844']);
  const canvas = await box(page, '[data-testid="canvas"]');
  const playback = await box(page, '.playback');
  const status = await box(page, '[data-testid="status"]');
  assert.ok(playback.top >= canvas.bottom && playback.top - canvas.bottom <= 12, `playback ${playback.top - canvas.bottom} px under the canvas`);
  assert.ok(status.top >= playback.bottom && status.top - playback.bottom <= 12, `status ${status.top - playback.bottom} px under the playback row`);
  const jump = await box(page, '[data-testid="lessons-jump"]');
  assert.ok(jump.bottom <= 120, `the lessons button is near the top (ends at ${jump.bottom} px)`);
  const lessonsAt = await box(page, '#lessons');
  assert.ok(lessonsAt.top > 844, `the lessons start below the first screen (${lessonsAt.top} px)`);
  await page.click('[data-testid="lessons-jump"]');
  await page.waitForFunction(() => { const r = document.getElementById('lessons').getBoundingClientRect(); return r.top >= 0 && r.top < innerHeight / 2; });
  assert.equal(await page.evaluate(() => document.activeElement?.dataset.testid), 'lesson-fk', 'the first lesson has the focus');
  // The lesson opens with one more tap, its card in view.
  await page.keyboard.press('Enter');
  await page.waitForSelector('[data-testid="lesson-card"]');
  const card = await box(page, '[data-testid="lesson-card"]');
  assert.ok(card.top < 844, `the card starts at ${card.top} px`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('on the projector the lessons button is not needed: the lessons are beside the canvas', async () => {
  const { page, problems, context } = await openPage(browser, server.url, SIZES['projector-1280x720']);
  assert.equal(await page.$eval('[data-testid="lessons-jump"]', (b) => b.getClientRects().length), 0);
  const lessons = await box(page, '#lessons');
  assert.ok(lessons.top >= 0 && lessons.bottom <= 720, 'the lesson list is in view');
  assert.deepEqual(problems, []);
  await context.close();
});
