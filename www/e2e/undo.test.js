// Nothing lost: undo and redo (the buttons and Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y) bring back a reset
// scene; a corrupt scene file keeps the scene and says why; the wall sequence on the thumb says
// it switched to the index finger, and its button brings the thumb back. What the page shows is
// read from its controls and its link, not from the history's own words.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFile, mkdtemp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { serveDist, launch, openPage, Lab, screenshot } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

/** The scene as the controls and readouts show it (the last iteration shown). */
async function sceneOf(page) {
  await new Lab(page).showLast();
  const value = (id) => page.inputValue(`[data-testid="${id}"]`);
  return {
    finger: await value('finger-select'), model: await value('model-select'), solver: await value('solver-select'),
    target: await page.textContent('[data-testid="target"]'),
    limits: await page.$$eval('input[type=range][data-testid^="limit-"]', (els) => els.map((e) => e.value)),
    status: await page.textContent('[data-testid="status"]'),
  };
}

/** The page's link without `shown`: once it equals `expected` (it follows the scene a moment
 * after the last change), or after that moment. */
async function linkOf(page, expected) {
  const read = () => page.evaluate(() => location.search.replace(/^\?/, '').split('&')
    .filter((p) => !p.startsWith('shown=')).join('&'));
  for (let i = 0; i < 25; i += 1) {
    await page.waitForTimeout(200);
    const link = await read();
    if (expected === undefined ? i >= 3 : link === expected) return link;
  }
  return read();
}

const undoButton = (page) => page.$eval('[data-testid="undo"]', (b) => ({ text: b.textContent.trim(), disabled: b.disabled }));

/** A scene of its own: the ring finger, PIP min at −100°, the target clicked at (30, −25) mm. */
async function ringScene(page) {
  const lab = new Lab(page);
  await lab.select('finger-select', 'ring');
  await lab.setInput('limit-pip-min', -100);
  await lab.clickAt([30, -25]);
  return sceneOf(page);
}

test('undo brings back a reset scene, by the button and by Ctrl+Z; redo resets again', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  assert.deepEqual(await undoButton(page), { text: '↶ undo', disabled: true }, 'nothing to undo on a fresh page');
  const ring = await ringScene(page);
  assert.equal(ring.finger, 'ring');
  assert.ok(ring.limits.includes('-100'), ring.limits.join());
  const ringLink = await linkOf(page);
  assert.match(ringLink, /finger=ring/);

  await lab.click('reset-scene');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index');
  assert.deepEqual(await undoButton(page), { text: '↶ undo reset', disabled: false });
  await screenshot(page, 'undo-reset');
  await lab.click('undo');
  assert.deepEqual(await sceneOf(page), ring, 'the button brings back finger, limits, target');
  assert.equal(await linkOf(page, ringLink), ringLink, 'and the link of that scene');

  await lab.click('redo');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index');
  await page.keyboard.press('Control+z');
  assert.deepEqual(await sceneOf(page), ring, 'Ctrl+Z undoes the reset');
  await page.keyboard.press('Control+Shift+z');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index', 'Ctrl+Shift+Z redoes it');
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+y');
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index', 'Ctrl+Y redoes it');
  await page.keyboard.press('Control+z');
  // Back through the three steps of ringScene to the page as it opened.
  for (let i = 0; i < 3; i += 1) await lab.click('undo');
  assert.deepEqual(await undoButton(page), { text: '↶ undo', disabled: true });
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index');
  assert.match(await lab.status(), /^converged after 5 iterations/);
  assert.deepEqual(problems, []);
});

test('a corrupt scene file keeps the scene and says why', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const ring = await ringScene(page);
  const link = await linkOf(page);
  const dir = await mkdtemp(join(tmpdir(), 'finger-ik-undo-'));
  const files = [
    ['notes.json', 'these are my lesson notes, not a scene', /scene file: not a JSON object: expected '\{' at byte 0/],
    ['broken.json', '{"finger":"index","tol":-1}', /tol "-1": must be a distance above 0 mm \(the report uses 0\.01\)/],
    ['other.json', '{"colour":"red"}', /has none of a scene's fields/],
  ];
  for (const [name, text, why] of files) {
    await writeFile(join(dir, name), text);
    await page.setInputFiles('[data-testid="import-scene"]', join(dir, name));
    await page.waitForSelector('[data-testid="read-notices"]');
    const notice = await page.textContent('[data-testid="read-notices"]');
    assert.ok(notice.includes(`“${name}” was not opened: your scene is kept as it was.`), notice);
    assert.match(notice, why);
    assert.doesNotMatch(notice, /default/, notice);
    assert.deepEqual(await sceneOf(page), ring, `${name} leaves the scene as it was`);
    if (name === 'broken.json') await screenshot(page, 'undo-corrupt-file');
    await page.click('[data-testid="read-notices-close"]');
  }
  assert.equal(await linkOf(page), link, 'and its link');
  assert.deepEqual(problems, []);
});

test('the wall sequence on the thumb says it switched, and its button brings the thumb back', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.select('finger-select', 'thumb');
  await lab.clickAt([30, -10]);
  const thumb = await sceneOf(page);
  const link = await linkOf(page);
  assert.equal(await page.isVisible('[data-testid="switch-notice"]'), false, 'no notice before a switch');
  await lab.click('wall-sequence');
  await page.waitForSelector('[data-testid="switch-notice"]', { state: 'visible' });
  assert.match(await page.textContent('[data-testid="switch-notice"]'),
    /^switched to the index finger, coupled model, for the wall sequence/);
  assert.equal(await page.inputValue('[data-testid="finger-select"]'), 'index');
  assert.equal(await page.inputValue('[data-testid="model-select"]'), 'coupled');
  await screenshot(page, 'undo-switch-notice');
  await lab.click('switch-back');
  assert.equal(await page.isVisible('[data-testid="switch-notice"]'), false, 'the notice goes with the switch');
  assert.deepEqual(await sceneOf(page), thumb, 'the thumb scene is back');
  assert.equal(await linkOf(page, link), link);
  // Back to a four-joint finger: the model it had on leaving (coupled), not free.
  await lab.select('finger-select', 'index');
  assert.equal(await page.inputValue('[data-testid="model-select"]'), 'coupled');
  assert.deepEqual(problems, []);
});
