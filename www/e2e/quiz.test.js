// Predict, then reveal: a lesson card hides each computed value until the student predicts it,
// refuses a bad prediction with its message, reveals the value with how far off the prediction
// was (computed here in the test from the geometry), and copies the class summary as CSV.
// And every lesson card's words: no raw code words, no ASCII hyphen for a minus sign.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveDist, launch, openPage, screenshot, Lab } from './harness.js';

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

const LESSONS = ['fk', 'wall', 'reach', 'coupled', 'run1', 'run2', 'sliding'];
const inClaim = (id, testid) => `[data-testid="claim-${id}"] [data-testid="${testid}"]`;

/** The fields of CSV text with every field quoted or plain (RFC 4180's doubled quotes). */
function parseCsv(text) {
  const rows = [];
  let row = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; i++; } else if (c === '"') quoted = false; else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; } else if (c === '\n') { row.push(field); rows.push(row); row = []; field = ''; } else field += c;
  }
  if (field || row.length) { row.push(field); rows.push(row); }
  return rows;
}

/** The distance a result line reports, "off by 0.009981 mm: …", in mm. */
const offBy = (text) => Number(text.match(/off by ([\d.]+) mm/)[1]);

test('predict, then reveal: hidden, refused, revealed with its distance, and copied as CSV', async () => {
  const { page, problems, context } = await openPage(browser, server.url);
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: server.url.replace(/\/$/, '') });
  const lab = new Lab(page);
  await lab.click('lesson-fk');
  await page.waitForSelector('[data-testid="lesson-card"]');
  // Off: the values are shown.
  assert.equal(await page.getAttribute('[data-testid="quiz-toggle"]', 'aria-pressed'), 'false');
  assert.ok(await page.$(inClaim('fk.start_tip', 'claim-exact')), 'the value is shown with the quiz off');
  await lab.click('quiz-toggle');
  assert.equal(await page.getAttribute('[data-testid="quiz-toggle"]', 'aria-pressed'), 'true');
  // On: no claim shows its computed value or its verdict, and the tip's digits are nowhere on the card.
  assert.equal(await page.$$eval('[data-testid="lesson-card"] [data-testid="claim-exact"]', (els) => els.length), 0);
  assert.equal(await page.$$eval('[data-testid="lesson-card"] [data-testid="claim-verdict"]', (els) => els.length), 0);
  assert.ok(!(await page.textContent('[data-testid="lesson-card"]')).includes('67.5499'), 'the tip is hidden');

  // A bad answer: refused with the input, the rule and a hint; nothing revealed, the text kept.
  await page.fill(inClaim('fk.start_tip', 'quiz-answer'), '67.54');
  await page.click(inClaim('fk.start_tip', 'quiz-reveal'));
  const error = await page.textContent(inClaim('fk.start_tip', 'quiz-error'));
  assert.match(error, /^your prediction "67\.54": needs two numbers separated by a comma, got 1 \(type a point x,y in mm, like 67\.5,-39\)$/);
  assert.equal(await page.$(inClaim('fk.start_tip', 'claim-exact')), null, 'nothing revealed');
  assert.equal(await page.inputValue(inClaim('fk.start_tip', 'quiz-answer')), '67.54', 'nothing lost');

  // A good answer: the value and the distance from the tip computed here, 78·(cos π/6, −sin π/6).
  await page.fill(inClaim('fk.start_tip', 'quiz-answer'), '(67.54, −39)');
  await page.click(inClaim('fk.start_tip', 'quiz-reveal'));
  await page.waitForSelector(inClaim('fk.start_tip', 'claim-exact'));
  const [x, y] = [78 * Math.cos(Math.PI / 6), -78 * Math.sin(Math.PI / 6)];
  const expected = Math.hypot(67.54 - x, -39 - y);
  const exact = await page.textContent(inClaim('fk.start_tip', 'claim-exact'));
  assert.match(exact, /^\(67\.54998, −39\.00\) mm$/);
  const result = await page.textContent(inClaim('fk.start_tip', 'quiz-result'));
  assert.ok(Math.abs(offBy(result) - expected) < 1e-5, `${result} vs ${expected} mm`);
  assert.match(result, /right within 0\.01 mm/);
  assert.ok(await page.$(inClaim('fk.start_tip', 'claim-verdict')), 'the verdict shows with the value');

  // A verdict-only claim: a pick among the verdicts.
  await page.selectOption(inClaim('fk.transform_rotation', 'quiz-answer'), 'right');
  await page.click(inClaim('fk.transform_rotation', 'quiz-reveal'));
  await page.waitForSelector(inClaim('fk.transform_rotation', 'quiz-result'));
  assert.match(await page.textContent(inClaim('fk.transform_rotation', 'quiz-result')), /you picked right, the verdict is wrong/);

  // Another card keeps the quiz on; run (1)'s tip predicted at the target (12, −18): off by its
  // distance from the tip the report prints (reproduced here to 10⁻⁸ mm).
  await lab.click('lesson-run1');
  await page.waitForSelector(inClaim('ik.run_1', 'quiz-answer'));
  await page.fill(inClaim('ik.run_1', 'quiz-answer'), '12,-18');
  await page.press(inClaim('ik.run_1', 'quiz-answer'), 'Enter');
  await page.waitForSelector(inClaim('ik.run_1', 'quiz-result'));
  const run1 = Math.hypot(12 - 11.9951411, -18 + 17.99765616);
  const run1Result = await page.textContent(inClaim('ik.run_1', 'quiz-result'));
  assert.ok(Math.abs(offBy(run1Result) - run1) < 1e-6, `${run1Result} vs ${run1}`);
  await page.$eval(inClaim('ik.run_1', 'quiz-result'), (el) => el.scrollIntoView({ block: 'center' }));
  await screenshot(page, 'quiz-revealed');

  // The class summary, copied and read back.
  await lab.click('quiz-copy');
  await page.waitForFunction(() => document.querySelector('[data-testid="quiz-message"]')?.textContent.startsWith('class summary copied'));
  const rows = parseCsv(await page.evaluate(() => navigator.clipboard.readText()));
  assert.deepEqual(rows[0], ['claim', 'prediction', 'value', 'how far off', 'right']);
  assert.equal(rows.length, 4, JSON.stringify(rows));
  const [tip, rotation, run] = rows.slice(1);
  assert.deepEqual([tip[1], tip[2], tip[4]], ['(67.54, −39)', exact, 'yes']);
  assert.ok(Math.abs(offBy(tip[3]) - expected) < 1e-5, tip[3]);
  assert.deepEqual([rotation[1], rotation[4]], ['right', 'no']);
  assert.equal(run[1], '12,-18');
  assert.ok(Math.abs(offBy(run[3]) - run1) < 1e-6, run[3]);
  assert.deepEqual(problems, []);
});

test('no lesson card shows a raw code word or an ASCII hyphen as a minus sign', async () => {
  const { page, problems } = await openPage(browser, server.url);
  const lab = new Lab(page);
  for (const name of LESSONS) {
    await lab.click(`lesson-${name}`);
    await page.waitForSelector('[data-testid="lesson-card"]');
    const text = await page.$eval('[data-testid="lesson-card"]', (el) => el.innerText);
    const allowed = new Set(['r_min', 'r_max', 'x_E', 'y_E', 'y_min', 'x_max']);
    const codeWords = (text.match(/\b\w+_\w+\b/g) ?? []).filter((w) => !allowed.has(w));
    assert.deepEqual(codeWords, [], `${name}: code words`);
    assert.deepEqual(text.match(/.{0,20}-\d.{0,10}/g) ?? [], [], `${name}: ASCII hyphens before digits`);
    assert.doesNotMatch(text, /Some\(|None\b|Ok\(|Err\(|::|NaN|\binf\b/, `${name}: Rust syntax`);
    assert.match(await page.textContent('[data-testid="lesson-why"]'), /^Why it matters: .+\.$/);
  }
  assert.deepEqual(problems, []);
});
