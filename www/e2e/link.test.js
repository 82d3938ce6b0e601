// The scene in a link, in the browser's storage and in a scene file: each reproduces the scene
// exactly; malformed or hostile input names the bad fields, falls back for those only, and
// never replaces the last good scene.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { serveDist, launch, openPage, numbersIn, Lab, pageHadItsChance } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

/** Everything the page shows of a scene, as text. */
async function sceneOf(page) {
  const text = (id) => page.textContent(`[data-testid="${id}"]`);
  const value = (id) => page.inputValue(`[data-testid="${id}"]`);
  return {
    finger: await value('finger-select'), model: await value('model-select'), solver: await value('solver-select'),
    coupling: await value('coupling'), tolerance: await value('tolerance'), cap: await value('max-iterations'),
    status: await text('status'), iteration: await text('iteration'), tip: await text('tip'), target: await text('target'),
    angles: await text('angles'),
    limits: await page.$$eval('input[type=range][data-testid^="limit-"]', (els) => els.map((e) => e.value)),
    viewport: await page.getAttribute('[data-testid="canvas"]', 'data-viewport'),
  };
}

/** Waits until the page's URL carries the scene (it follows a moment after the last change). */
const settled = (page, part) => page.waitForFunction((p) => location.search.includes(p), part, { timeout: 5000 });

test('a link reproduces the scene exactly in a fresh browser', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.select('finger-select', 'ring');
  await lab.select('solver-select', 'robust');
  await lab.setInput('limit-pip-min', -100);
  await lab.clickAt([35, -25]);
  await lab.click('zoom-in');
  // Scrub once the solve has ended and its replay is paused: a replay still playing would go on
  // from iteration 2 and leave it.
  await page.waitForFunction(() => /converged/.test(document.querySelector('[data-testid="status"]').textContent));
  await lab.showLast();
  await lab.setInput('scrubber', 2);
  await settled(page, 'shown=2');
  const link = page.url();
  const scene = await sceneOf(page);
  assert.equal(scene.finger, 'ring');
  // A fresh browser context: no storage, only the link.
  const fresh = await openPage(browser, link);
  assert.deepEqual(await sceneOf(fresh.page), scene);
  assert.deepEqual(problems, []);
  assert.deepEqual(fresh.problems, []);
});

test('a malformed, hostile link names each bad field, keeps the good ones, and the last good scene is kept', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.select('finger-select', 'little');
  await settled(page, 'finger=little');
  const good = await page.evaluate(() => localStorage.getItem('finger-ik.scene'));
  assert.match(good, /finger=little/);
  const hostile = `${server.url}?finger=%3Cscript%3Ealert(1)%3C/script%3E&tol=NaN&k=1e999&target=a,b&lim=1,0&model=free&colour=red`;
  const second = await context.newPage();
  await second.goto(hostile);
  await second.waitForSelector('body[data-ready="true"]');
  const notices = await second.$$eval('[data-testid="read-notices"] li', (lis) => lis.map((li) => li.textContent));
  for (const field of ['finger', 'tol', 'k', 'target', 'lim', 'colour']) {
    assert.ok(notices.some((n) => n.includes(field)), `no notice names ${field}: ${notices.join(' | ')}`);
  }
  // The good field is used, the bad ones fall back to the report's defaults.
  assert.equal(await second.inputValue('[data-testid="model-select"]'), 'free');
  assert.equal(await second.inputValue('[data-testid="finger-select"]'), 'index');
  assert.equal(await second.inputValue('[data-testid="tolerance"]'), '0.01');
  // Nothing of it reached the DOM as HTML.
  assert.equal(await second.$$eval('script', (s) => s.filter((e) => e.textContent.includes('alert(1)')).length), 0);
  assert.ok(notices.some((n) => n.includes('<script>alert(1)</script>')), `the text is shown as text: ${notices.join(' | ')}`);
  // The browser still keeps the last good scene until the user changes something here. A save
  // booked on opening would land SAVE_DELAY (250 ms, src/app/share.rs) later: wait twice that on
  // the page's own clock, then two frames.
  await pageHadItsChance(second, { ms: 500 });
  assert.equal(await second.evaluate(() => localStorage.getItem('finger-ik.scene')), good);
  await second.click('[data-testid="read-notices-close"]');
  assert.equal(await second.$('[data-testid="read-notices"]'), null);
  // And this page does save: a change here replaces it.
  await new Lab(second).select('finger-select', 'middle');
  await second.waitForFunction(() => /(^|&)finger=middle(&|$)/.test(localStorage.getItem('finger-ik.scene')), null, { timeout: 5000 });
  assert.deepEqual(problems, []);
});

test('a reload restores the last scene; a corrupted saved scene is named and the page works; reset', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.select('finger-select', 'middle');
  await lab.clickAt([40, -20]);
  await lab.showLast();
  await settled(page, 'finger=middle');
  const scene = await sceneOf(page);
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready="true"]');
  assert.deepEqual(await sceneOf(page), scene, 'a reload restores the scene from storage');
  // A corrupted entry: the page opens with the defaults for what it cannot read, and says so.
  await page.evaluate(() => localStorage.setItem('finger-ik.scene', 'finger=middle&k=%%%&lim=x&&==&target=1e400,0&' + 'x'.repeat(20000)));
  await page.goto(server.url);
  await page.waitForSelector('body[data-ready="true"]');
  assert.match(await page.textContent('[data-testid="read-notices"]'), /saved scene could not be read/);
  assert.match(await lab.status(), /^converged after 5 iterations/);
  await lab.clickAt([30, -30]);
  assert.match(await lab.status(), /^converged/);
  // Reset: the report's scene, in the URL too.
  await lab.select('finger-select', 'ring');
  await lab.click('reset-scene');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index');
  assert.match(await lab.status(), /^converged after 5 iterations/);
  await settled(page, 'finger=index');
  assert.deepEqual(problems, []);
});

test('copy link puts the scene\'s link on the clipboard; the scene file saves and opens again', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: server.url.replace(/\/$/, '') });
  const lab = new Lab(page);
  await lab.select('finger-select', 'thumb');
  await lab.clickAt([30, -20]);
  await lab.showLast();
  await lab.click('copy-link');
  await page.waitForFunction(() => document.querySelector('[data-testid="share-message"]')?.textContent.startsWith('link copied'));
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(copied, await page.inputValue('[data-testid="share-link"]'));
  assert.match(copied, /[?&]finger=thumb(&|$)/);
  const scene = await sceneOf(page);
  // The scene file.
  const [file] = await Promise.all([page.waitForEvent('download'), lab.click('export-scene')]);
  assert.equal(file.suggestedFilename(), 'finger-ik-thumb-free-scene.json');
  const json = JSON.parse(await readFile(await file.path(), 'utf8'));
  assert.equal(json.format, 'finger-ik-scene/1');
  assert.equal(json.finger, 'thumb');
  await lab.click('reset-scene');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index');
  await page.setInputFiles('[data-testid="import-scene"]', await file.path());
  await page.waitForFunction(() => document.querySelector('[data-testid="finger-select"]').value === 'thumb');
  assert.deepEqual(await sceneOf(page), scene, 'the file gives the scene back');
  // A file that is not a scene: named, and nothing else changes.
  const dir = await mkdtemp(join(tmpdir(), 'finger-ik-'));
  await writeFile(join(dir, 'junk.json'), '{"finger": 12, "tol": "<b>x</b>", ');
  await page.setInputFiles('[data-testid="import-scene"]', join(dir, 'junk.json'));
  await page.waitForSelector('[data-testid="read-notices"]');
  assert.match(await page.textContent('[data-testid="read-notices"]'), /scene file could not be read/);
  assert.equal(await page.$$eval('b', (bs) => bs.filter((b) => b.textContent === 'x').length), 0, 'no file text reaches the DOM as HTML');
  assert.deepEqual(problems, []);
});
