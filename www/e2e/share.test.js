// Share and export: the iteration trace as CSV and JSON (the PNG and the video: exports.test.js). The files are read
// back and checked against the page's own readouts, against identities (error = target − tip)
// and against forward kinematics written in the test (geometry.js).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { serveDist, launch, openPage, numbersIn, Lab } from './harness.js';
import { LENGTHS, tip } from './geometry.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

async function download(page, testid) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid="${testid}"]`)]);
  return { name: file.suggestedFilename(), bytes: await readFile(await file.path()) };
}

test('the trace as CSV and JSON: one row per iteration, the last one the tip shown', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.clickAt([30, -30]);
  await lab.showLast();
  const [, last] = (await lab.iteration()).match(/of (\d+)/).map(Number);
  const [tx, ty] = await lab.tip();
  const [gx, gy] = await lab.target();

  const csv = await download(page, 'export-csv');
  assert.equal(csv.name, 'finger-ik-index-coupled-trace.csv');
  const [header, ...lines] = csv.bytes.toString('utf8').trim().split('\n');
  assert.equal(header, 'pass,MCP_rad,PIP_rad,DIP_rad,tip_x_mm,tip_y_mm,error_x_mm,error_y_mm,error_mm');
  const rows = lines.map((l) => l.split(',').map(Number));
  assert.equal(rows.length, last + 1, 'passes 0 … last');
  // error = target − tip on every row: tip + error is the same point, the target the readout shows (3 decimals).
  const [ex, ey] = [rows[0][4] + rows[0][6], rows[0][5] + rows[0][7]];
  assert.ok(Math.abs(ex - gx) < 5e-4 && Math.abs(ey - gy) < 5e-4, `target ${ex}, ${ey} vs the readout ${gx}, ${gy}`);
  rows.forEach((r, i) => {
    assert.equal(r[0], i);
    assert.ok(Math.abs(r[4] + r[6] - ex) < 1e-9 && Math.abs(r[5] + r[7] - ey) < 1e-9, `row ${i}: error = target − tip`);
    assert.ok(Math.abs(r[3] - (2 / 3) * r[2]) < 1e-12, `row ${i}: θD = 2/3 θP`);
    // The tip is the forward kinematics of the row's angles, computed here.
    const [fx, fy] = tip(r.slice(1, 4), LENGTHS.index);
    assert.ok(Math.abs(r[4] - fx) < 1e-9 && Math.abs(r[5] - fy) < 1e-9, `row ${i}: tip ${r[4]}, ${r[5]} vs FK ${fx}, ${fy}`);
  });
  const end = rows[rows.length - 1];
  assert.ok(Math.abs(end[4] - tx) < 5e-4 && Math.abs(end[5] - ty) < 5e-4, `last row ${end[4]}, ${end[5]} vs the readout ${tx}, ${ty}`);

  const json = await download(page, 'export-json');
  const data = JSON.parse(json.bytes.toString('utf8'));
  assert.equal(data.finger, 'index');
  assert.ok(Math.abs(data.target_mm[0] - ex) < 1e-9 && Math.abs(data.target_mm[1] - ey) < 1e-9);
  assert.equal(data.trace.length, rows.length);
  data.trace.forEach((it, i) => assert.deepEqual([it.pass, ...it.q_rad, ...it.tip_mm], rows[i].slice(0, 6)));
  assert.match(await page.textContent('[data-testid="share-message"]'), /^saved finger-ik-index-coupled-trace\.json$/);
  assert.deepEqual(problems, []);
});

test('trace exports are disabled, with nothing to save, in forward-kinematics mode', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  await lab.click('lesson-reach');
  assert.equal(await page.isDisabled('[data-testid="export-csv"]'), true);
  assert.equal(await page.isDisabled('[data-testid="export-json"]'), true);
  assert.equal(await page.isDisabled('[data-testid="export-png"]'), false);
  assert.deepEqual(problems, []);
});
