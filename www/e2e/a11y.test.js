// Accessibility and devices: the keyboard alone (tab order, focus ring, no trap, shortcuts, the
// help overlay), accessible names, the live status line and the canvas's description, reduced
// motion, touch targets and layout at a projector's and a phone's size, and axe-core's check.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import { serveDist, launch, openPage, screenshot, Lab, numbersIn, CVD, seenAs, deltaE, pageHadItsChance } from './harness.js';

const require = createRequire(import.meta.url);
const axeSource = readFile(require.resolve('axe-core/axe.min.js'), 'utf8');

const PROJECTOR = { width: 1280, height: 720, deviceScaleFactor: 1 };
const PHONE = { width: 390, height: 844, deviceScaleFactor: 3 };

let server;
let browser;
before(async () => { server = await serveDist(); browser = await launch(); });
after(async () => { await browser?.close(); await server?.close(); });

/** Everything a Tab press can reach, in DOM order, each tagged with its index (data-a11y-index). */
const tagFocusables = (page) => page.evaluate(() => {
  const selector = 'a[href], button, input, select, textarea, [tabindex]';
  const list = [...document.querySelectorAll(selector)].filter((el) =>
    !el.disabled && el.tabIndex >= 0 && el.getClientRects().length > 0 && !el.closest('dialog:not([open])'));
  list.forEach((el, i) => el.setAttribute('data-a11y-index', String(i)));
  return list.map((el) => el.dataset.testid ?? el.tagName.toLowerCase());
});

/** The focused element: its tag index, test id, focus ring and whether it is inside the dialog. */
const focused = (page) => page.evaluate(() => {
  const el = document.activeElement;
  if (!el || el === document.body) return { index: null };
  const s = getComputedStyle(el);
  return {
    index: el.dataset.a11yIndex === undefined ? null : Number(el.dataset.a11yIndex),
    testid: el.dataset.testid ?? el.tagName.toLowerCase(),
    ring: { style: s.outlineStyle, width: parseFloat(s.outlineWidth), colour: s.outlineColor },
    visible: el.matches(':focus-visible'),
    inDialog: el.closest('dialog') !== null,
  };
});

/** WCAG contrast ratio of two CSS rgb() colours. */
function contrast(a, b) {
  const lum = (c) => {
    const [r, g, bl] = c.match(/\d+(\.\d+)?/g).slice(0, 3).map((v) => {
      const x = Number(v) / 255;
      return x <= 0.03928 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

const iteration = async (page) => numbersIn(page, 'iteration');
const blur = (page) => page.evaluate(() => document.activeElement?.blur());

test('the keyboard alone reaches every control in page order, each with a visible ring, and no trap', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  const order = await tagFocusables(page);
  assert.ok(order.length >= 25, `only ${order.length} focusable elements`);
  // The reading order of the lab: header → canvas and its tools → playback → runs → panels → controls.
  const landmarks = ['help-open', 'canvas', 'zoom-in', 'workspace-toggle', 'step-back', 'play', 'step-forward', 'scrubber',
    'speed', 'wall-sequence', 'iteration-rows', 'finger-select', 'model-select', 'solver-select', 'max-iterations'];
  const at = landmarks.map((id) => order.indexOf(id));
  assert.ok(at.every((i) => i >= 0), `missing from the tab order: ${landmarks.filter((_, k) => at[k] < 0)}`);
  assert.deepEqual([...at].sort((a, b) => a - b), at, `tab order ${order.join(' → ')}`);

  const background = await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
  const seen = [];
  for (let k = 0; k < order.length; k += 1) {
    await page.keyboard.press('Tab');
    const f = await focused(page);
    seen.push(f.index);
    assert.ok(f.visible, `${f.testid} is focused but not :focus-visible`);
    assert.equal(f.ring.style, 'solid', `${f.testid} has no focus ring`);
    assert.ok(f.ring.width >= 3, `${f.testid}: ring only ${f.ring.width} px`);
    assert.ok(contrast(f.ring.colour, background) >= 3, `${f.testid}: ring ${f.ring.colour} on ${background} has contrast < 3`);
  }
  assert.deepEqual(seen, order.map((_, i) => i), 'Tab visits every focusable once, in DOM order');
  // Past the last control the focus leaves the page, and the next Tab comes round to the first.
  await page.keyboard.press('Tab');
  assert.equal((await focused(page)).index, null);
  await page.keyboard.press('Tab');
  assert.equal((await focused(page)).index, 0);
  // Shift+Tab walks back the same way (the canvas, sliders and selects keep no one in).
  // Shift+Tab from the first control goes round to the last (through the browser, if it has one).
  await page.keyboard.press('Shift+Tab');
  if ((await focused(page)).index === null) await page.keyboard.press('Shift+Tab');
  const back = [];
  for (let k = 0; k < order.length; k += 1) {
    back.push((await focused(page)).index);
    await page.keyboard.press('Shift+Tab');
  }
  assert.deepEqual(back, order.map((_, i) => order.length - 1 - i));
  assert.deepEqual(problems, []);
  await context.close();
});

test('shortcuts: space plays, arrows step, Home/End, + − 0 zoom; not while typing, and the focused canvas nudges', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  const lab = new Lab(page);
  const [, last] = await iteration(page);
  assert.equal(last, 5, "the report's run (1): iterations 0 … 5");
  await blur(page);
  await page.keyboard.press('Home');
  assert.deepEqual(await iteration(page), [0, 5]);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await iteration(page), [2, 5]);
  await page.keyboard.press('ArrowLeft');
  assert.deepEqual(await iteration(page), [1, 5]);
  await page.keyboard.press('End');
  assert.deepEqual(await iteration(page), [5, 5]);
  // The page does not scroll on Space or End: the keys are the lab's.
  assert.equal(await page.evaluate(() => window.scrollY), 0);

  await page.keyboard.press(' ');
  assert.match(await lab.text('play'), /pause/);
  await page.waitForFunction(() => /iteration [2-5] of/.test(document.querySelector('[data-testid="iteration"]').textContent));
  await page.keyboard.press(' ');
  assert.match(await lab.text('play'), /play/);
  const paused = await iteration(page);
  // A tick booked before the pause would land within one period (1/speed s): wait two periods
  // on the page's own clock, and two frames more, and the counter has not moved.
  const period = 1000 / Number(await page.getAttribute('[data-testid="speed-rate"]', 'data-rate'));
  await pageHadItsChance(page, { ms: 2 * period });
  assert.deepEqual(await iteration(page), paused, 'Space paused the replay');

  // Zoom: + halves the view's width, − doubles it, 0 fits the reach again.
  const width = async () => page.$eval('[data-testid="canvas"]', (c) => { const v = c.dataset.viewport.split(',').map(Number); return v[1] - v[0]; });
  const fit = await width();
  await page.keyboard.press('+');
  assert.ok(Math.abs(await width() - fit / 2) < 1e-6 * fit, 'zoomed in 2×');
  await page.keyboard.press('+');
  await page.keyboard.press('-');
  assert.ok(Math.abs(await width() - fit / 2) < 1e-6 * fit, 'zoomed in 2× and out 2×');
  await page.keyboard.press('0');
  assert.ok(Math.abs(await width() - fit) < 1e-6 * fit, 'fitted');

  // Typing in a field: the keys are the field's.
  await page.keyboard.press('Home');
  await page.focus('[data-testid="tolerance"]');
  for (const key of ['End', 'ArrowRight', ' ', '+', '0']) await page.keyboard.press(key);
  assert.deepEqual(await iteration(page), [0, 5], 'keys in a number field do not step');
  await page.focus('[data-testid="scrubber"]');
  await page.keyboard.press('ArrowRight');
  assert.deepEqual(await iteration(page), [1, 5], "the scrubber's own arrow key moved it by one, not two");
  // A focused button: Space presses it (here "step ▶"), and is not also Play.
  await page.focus('[data-testid="step-forward"]');
  await page.keyboard.press(' ');
  assert.deepEqual(await iteration(page), [2, 5]);
  assert.match(await lab.text('play'), /play/);

  // The focused canvas: arrows nudge the target 0.5 mm (Shift: 5 mm) and do not step as well.
  await page.focus('[data-testid="canvas"]');
  const [x0, y0] = await lab.target();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Shift+ArrowUp');
  const [x1, y1] = await lab.target();
  assert.ok(Math.abs(x1 - (x0 - 0.5)) < 1e-9 && Math.abs(y1 - (y0 + 5)) < 1e-9, `target ${x0},${y0} → ${x1},${y1}`);
  const [shown, of] = await iteration(page);
  assert.equal(shown, of, 'the new solve shows its final iteration; ArrowLeft did not also step back');
  // Space and Home still work with the canvas focused.
  await page.keyboard.press('Home');
  assert.equal((await iteration(page))[0], 0);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the help overlay opens from its button and the ? key, holds the focus, lists the keys and closes with Esc', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  const open = () => page.$eval('[data-testid="help"]', (d) => d.open);
  assert.equal(await open(), false);
  await page.click('[data-testid="help-open"]');
  assert.equal(await open(), true);
  let f = await focused(page);
  assert.ok(f.inDialog && f.testid === 'help-close', `focus on ${f.testid}`);
  const text = await page.textContent('[data-testid="help"]');
  for (const words of ['Space', 'play or pause', '← / →', 'Home / End', '+ / −', 'fit', 'Esc', 'nudge the target by 0.5 mm',
    'Shift + arrows', 'drag the target', 'pinch', 'long-press', 'where the tip can touch the wall']) {
    assert.ok(text.includes(words), `the help does not mention ${words}`);
  }
  // Modal: the page behind is inert (its keys do nothing) and Tab stays in the dialog.
  await page.keyboard.press('End');
  await page.keyboard.press('Home');
  assert.deepEqual(await iteration(page), [5, 5]);
  for (let k = 0; k < 4; k += 1) {
    await page.keyboard.press('Tab');
    f = await focused(page);
    assert.ok(f.index === null || f.inDialog, `Tab left the dialog for ${f.testid}`);
  }
  await screenshot(page, 'a11y-help-projector');
  await page.keyboard.press('Escape');
  assert.equal(await open(), false);
  assert.equal((await focused(page)).testid, 'help-open', 'the focus went back to the button');

  // The ? key from the focused canvas; Esc brings the focus back to the canvas.
  await page.focus('[data-testid="canvas"]');
  await page.keyboard.press('?');
  assert.equal(await open(), true);
  await page.keyboard.press('Escape');
  assert.equal(await open(), false);
  assert.equal((await focused(page)).testid, 'canvas');
  // Its Close button closes it too.
  await blur(page);
  await page.keyboard.press('?');
  await page.click('[data-testid="help-close"]');
  assert.equal(await open(), false);
  assert.deepEqual(problems, []);
  await context.close();
});

test('every control has an accessible name of its own', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  const cdp = await context.newCDPSession(page);
  const { root } = await cdp.send('DOM.getDocument', { depth: -1 });
  const { nodeIds } = await cdp.send('DOM.querySelectorAll', { nodeId: root.nodeId, selector: 'button, input, select, textarea, [tabindex]' });
  const names = [];
  for (const nodeId of nodeIds) {
    const { attributes } = await cdp.send('DOM.getAttributes', { nodeId });
    const attr = Object.fromEntries(attributes.flatMap((v, i, a) => (i % 2 ? [] : [[v, a[i + 1]]])));
    const { nodes } = await cdp.send('Accessibility.getPartialAXTree', { nodeId, fetchRelatives: false });
    const node = nodes[0];
    if (node.ignored) continue; // hidden (the closed dialog's button)
    names.push({ testid: attr['data-testid'], role: node.role?.value, name: (node.name?.value ?? '').trim() });
  }
  assert.ok(names.length >= 25);
  const unnamed = names.filter((n) => n.name === '');
  assert.deepEqual(unnamed, [], 'controls without a name');
  assert.ok(names.every((n) => n.testid), 'every control has a data-testid');
  const seen = new Map();
  for (const n of names) seen.set(n.name, [...(seen.get(n.name) ?? []), n.testid]);
  const shared = [...seen].filter(([, ids]) => ids.length > 1);
  assert.deepEqual(shared, [], 'two controls with one name');
  const byId = Object.fromEntries(names.map((n) => [n.testid, n]));
  assert.equal(byId['help-open'].name, 'Keyboard shortcuts (?)');
  assert.equal(byId.play.name, 'play the iterations');
  assert.equal(byId.scrubber.role, 'slider');
  assert.equal(byId['limit-pip-min'].name, 'PIP min');
  assert.match(byId.canvas.name, /^The finger and its target/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the live status speaks settled results only; the canvas description follows the state', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  const lab = new Lab(page);
  const live = '[data-testid="status-live"]';
  assert.deepEqual(await page.$eval(live, (e) => [e.getAttribute('role'), e.getAttribute('aria-live'), e.getAttribute('aria-atomic')]),
    ['status', 'polite', 'true']);
  assert.equal(await page.textContent(live), await lab.status());
  assert.equal(await page.$eval('[data-testid="iteration"]', (e) => e.closest('[aria-live]')), null, 'the counter is not live');
  // Count every change of the live region from here on.
  await page.evaluate((sel) => {
    window.__liveChanges = [];
    new MutationObserver(() => window.__liveChanges.push(document.querySelector(sel).textContent))
      .observe(document.querySelector(sel), { childList: true, characterData: true, subtree: true });
  }, live);
  const changes = () => page.evaluate(() => window.__liveChanges);
  // A replay of six iterations: the counter moves, the live region stays silent.
  await lab.click('play');
  await page.waitForFunction(() => /iteration 3 of 5/.test(document.querySelector('[data-testid="iteration"]').textContent));
  assert.deepEqual(await changes(), []);
  await lab.click('play');
  // A drag through several solves: silent while held, one announcement on release.
  const before = await lab.status();
  await lab.drag([12, -18], [30, -40], { steps: 12, hold: true });
  assert.notEqual(await lab.status(), before, 'the drag solved for new targets');
  assert.deepEqual(await changes(), [], 'nothing announced during the drag');
  await page.mouse.up();
  await page.waitForFunction(() => window.__liveChanges.length > 0);
  const heard = await changes();
  assert.equal(heard.length, 1, `announced ${JSON.stringify(heard)}`);
  // What is heard is the settled result: the final pose's status line, which the visible line
  // shows once the replay (which names each replayed pose's joints inside the wall) has ended.
  await page.waitForFunction(() => {
    const m = /iteration (\d+) of (\d+)/.exec(document.querySelector('[data-testid="iteration"]').textContent);
    return m !== null && m[1] === m[2];
  });
  assert.equal(heard[0], await lab.status());
  assert.deepEqual(await changes(), heard, 'the replay itself said nothing more');

  // The description of the canvas: linked by aria-describedby, with the readouts' numbers.
  const described = await page.$eval('[data-testid="canvas"]', (c) => document.getElementById(c.getAttribute('aria-describedby'))?.textContent);
  const [tx, ty] = await lab.tip();
  const [gx, gy] = await lab.target();
  for (const part of ['index finger, coupled model', `Tip at x = ${tx.toFixed(3)} mm, y = ${ty.toFixed(3)} mm`,
    `target at x = ${gx.toFixed(3)} mm, y = ${gy.toFixed(3)} mm`,
    // The status without its "; D is … inside the wall": the description's wall sentence says that.
    `Status: ${(await lab.status()).replace(/; [^;]*? inside the wall/, '')}.`, 'the tip can touch it for x = ']) {
    assert.ok(described.includes(part), `${part} not in ${described}`);
  }
  await lab.select('finger-select', 'thumb');
  assert.match(await page.textContent('[data-testid="canvas-description"]'), /^thumb finger, free model; joint angles θM = -?\d/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('reduced motion: no automatic replay and no transitions; Play still plays', async () => {
  const { page, problems, context } = await openPage(browser, server.url, PROJECTOR);
  const lab = new Lab(page);
  // Without the preference a release replays from iteration 0 (slowly here: 0.5 iterations/s).
  await lab.setInput('speed', 0); // the logarithmic slider's slowest, 0.5 iterations/s
  await lab.drag([12, -18], [20, -30]);
  assert.match(await lab.text('play'), /pause/);
  assert.equal((await iteration(page))[0], 0);
  // The viewer turns the preference on: the app follows (the media query's change event)…
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.waitForFunction(() => /play/.test(document.querySelector('[data-testid="play"]').textContent), null, { timeout: 1500 });
  const [stopped, total] = await iteration(page);
  assert.ok(stopped < total, `the replay stopped at ${stopped} of ${total}`);
  // …and reads it at start-up.
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]');
  assert.equal(await page.evaluate(() => matchMedia('(prefers-reduced-motion: reduce)').matches), true);
  // Slowly (0.5 iterations/s): a replay, had one started, would still be at iteration 0 or 1.
  await lab.setInput('speed', 0); // the logarithmic slider's slowest, 0.5 iterations/s
  await lab.drag([12, -18], [20, -30]);
  // The solve is done (nothing pending) and two frames have been drawn since.
  await page.waitForFunction(() => !document.querySelector('[data-testid="status"]').textContent.startsWith('solving'));
  await pageHadItsChance(page, { frames: 2 });
  const [shown, of] = await iteration(page);
  assert.ok(of > 1 && shown === of, `iteration ${shown} of ${of}: the final one, not a replay`);
  assert.match(await lab.text('play'), /play/);
  // No element animates or transitions.
  const moving = await page.evaluate(() => [...document.querySelectorAll('*')].filter((el) => {
    const s = getComputedStyle(el);
    return s.transitionDuration.split(',').some((d) => parseFloat(d) > 0) || s.animationName !== 'none';
  }).map((el) => el.tagName));
  assert.deepEqual(moving, []);
  // Play on request still plays the iterations.
  await lab.click('play');
  assert.match(await lab.text('play'), /pause/);
  await page.waitForFunction(() => /iteration [1-9]\d* of/.test(document.querySelector('[data-testid="iteration"]').textContent)
    && !/iteration 0 of/.test(document.querySelector('[data-testid="iteration"]').textContent));
  assert.deepEqual(problems, []);
  await context.close();
});

for (const [name, size] of [['projector', PROJECTOR], ['phone', PHONE]]) {
  test(`at the ${name} size (${size.width}×${size.height}) nothing scrolls sideways and every target is ≥ 44 px`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, size);
    const check = async (where) => {
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
      assert.ok(overflow <= 0, `${where}: the page is ${overflow} px wider than the window`);
      const small = await page.evaluate(() => {
        const open = document.querySelector('dialog[open]');
        const scope = open ?? document;
        return [...scope.querySelectorAll('button, select, input, [tabindex]')]
          .filter((el) => el.getClientRects().length > 0 && !(open === null && el.closest('dialog')))
          .map((el) => {
            // A checkbox is hit through its label.
            const box = (el.type === 'checkbox' ? el.closest('label') : el).getBoundingClientRect();
            return { id: el.dataset.testid ?? el.tagName, w: Math.round(box.width), h: Math.round(box.height), right: box.right };
          })
          .filter((b) => b.w < 44 || b.h < 44 || b.right > window.innerWidth + 0.5);
      });
      assert.deepEqual(small, [], `${where}: targets under 44 px or off screen`);
    };
    await check('default');
    await page.click('[data-testid="help-open"]');
    await check('help open');
    await screenshot(page, `a11y-help-${name}`);
    await page.keyboard.press('Escape');
    await page.focus('[data-testid="play"]');
    await page.keyboard.press('Shift+Tab');
    await page.keyboard.press('Tab');
    await screenshot(page, `a11y-focus-${name}`);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

/** Runs axe-core in the page (injected through page.evaluate, which the page's CSP does not apply
 * to) and returns its violations. */
async function axe(page) {
  await page.evaluate(await axeSource);
  return page.evaluate(async () => {
    const result = await window.axe.run(document, { resultTypes: ['violations'] });
    return result.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.length, targets: v.nodes.slice(0, 3).map((n) => n.target.join(' ')) }));
  });
}

for (const [name, size] of [['projector', PROJECTOR], ['phone', PHONE]]) {
  test(`axe-core finds no serious or critical violation at the ${name} size, with and without the help open`, async () => {
    const { page, problems, context } = await openPage(browser, server.url, size);
    for (const state of ['default', 'help open']) {
      if (state === 'help open') await page.click('[data-testid="help-open"]');
      const violations = await axe(page);
      const counts = { critical: 0, serious: 0, moderate: 0, minor: 0 };
      for (const v of violations) counts[v.impact] += v.nodes;
      console.log(`axe at ${name}, ${state}: ${JSON.stringify(counts)} ${violations.map((v) => `${v.id}(${v.impact}×${v.nodes})`).join(' ')}`);
      const bad = violations.filter((v) => ['serious', 'critical'].includes(v.impact));
      assert.deepEqual(bad, [], `${state}: ${JSON.stringify(bad, null, 1)}`);
    }
    assert.deepEqual(problems, []);
    await context.close();
  });
}


test('the touchable part of the wall differs from the wall line by shape and, for colour-blind viewers, by colour', async () => {
  // The target up and to the left (a link's scene), so that no phalanx crosses the marks measured.
  const { page, problems, context } = await openPage(browser, `${server.url}?target=-20,40`, PROJECTOR);
  const described = await page.textContent('[data-testid="canvas-description"]');
  const [, a, b] = described.match(/the tip can touch it for x = (-?[\d.]+) to (-?[\d.]+) mm/).map(Number);
  const wallY = -18;
  // A column of canvas pixels (device px) through the wall line at x (mm): the colour on the
  // line and how many pixels of that colour the column has (the mark's thickness).
  // (`dx` device px beside it: the end tick is 2 px wide, and x = a may round to the pixel next to it.)
  // (`mark`: the colour is the most saturated pixel within 4 rows of the line, the bar's or the
  // tick's, not the antialiased edge that the line's row may fall on; 'dark': the darkest within 2.)
  const column = (x, dx = 0, mark = false) => page.$eval('[data-testid="canvas"]', (c, [x, y, dx, mark]) => {
    const [x0, x1, y0, y1, left, top, width, height] = c.dataset.viewport.split(',').map(Number);
    const px = Math.round(left + ((x - x0) / (x1 - x0)) * width) + dx;
    const py = Math.round(top + ((y1 - y) / (y1 - y0)) * height);
    const data = c.getContext('2d').getImageData(px, py - 40, 1, 81).data;
    const at = (i) => [data[4 * i], data[4 * i + 1], data[4 * i + 2]];
    const saturation = (p) => Math.max(...p) - Math.min(...p);
    let centre = at(40);
    const darkness = (p) => -(p[0] + p[1] + p[2]);
    for (let i = 36; mark === true && i <= 44; i += 1) if (saturation(at(i)) > saturation(centre)) centre = at(i);
    // The grey wall line: the darkest pixel within 2 rows (at a fractional row it may not be the centre one).
    for (let i = 38; mark === 'dark' && i <= 42; i += 1) if (darkness(at(i)) > darkness(centre)) centre = at(i);
    let run = 0;
    for (let i = 0; i < 81; i += 1) if (at(i).every((v, k) => Math.abs(v - centre[k]) <= 8)) run += 1;
    return { centre, run, background: at(0), below: at(80) };
  }, [x, wallY, dx, mark]);
  const bar = await column(a + 0.8 * (b - a), 0, true);
  const ends = await Promise.all([-1, 0, 1].map((dx) => column(a, dx, true)));
  const end = ends.reduce((tallest, c) => (c.run > tallest.run ? c : tallest));
  // The wall line past the bars' far end, clear of the labels, inside the fit view (x = −37 to 83 mm at 1280×720).
  const line = await column(80, 0, 'dark');
  console.log(`touch bar ${bar.centre} × ${bar.run} px, end tick × ${end.run} px, wall line ${line.centre} × ${line.run} px, shading ${line.below}`);
  // The bar is drawn twice the line's width; antialiasing at a fractional row can take a pixel
  // off the count of either: at least 1.5 times.
  assert.ok(bar.run >= 1.5 * line.run, `bar ${bar.run} px vs line ${line.run} px thick`);
  assert.ok(end.run >= 2 * bar.run, `the end tick (${end.run} px) is not taller than the bar (${bar.run} px)`);
  // The bar against the wall line, the shading under it and the white canvas, as each viewer sees them.
  for (const [who, matrix] of [['normal', null], ...Object.entries(CVD)]) {
    for (const [what, other] of [['wall line', line.centre], ['wall shading', line.below], ['background', line.background]]) {
      const d = deltaE(seenAs(bar.centre, matrix), seenAs(other, matrix));
      assert.ok(d >= 10, `${who}: the touch bar and the ${what} differ by ΔE ${d.toFixed(1)} only`);
    }
  }
  assert.deepEqual(problems, []);
  await context.close();
});
