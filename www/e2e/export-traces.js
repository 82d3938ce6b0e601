// Prints the page's JSON export (export-json) and its trace hook (trace-json) for the report's
// runs (1), (2) and the wall sequence, one JSON object per line: a behaviour fingerprint to diff
// between two commits (`node export-traces.js > a.jsonl`, then again on the other build).
// Not a test: it asserts nothing; it records what the page offers for download.
import { serveDist, launch, openPage, Lab } from './harness.js';
import { captureDownloads } from './downloads.js';

const server = await serveDist();
const browser = await launch();
try {
  for (const lesson of ['run1', 'run2', 'sliding']) {
    const { page } = await openPage(browser, server.url);
    const lab = new Lab(page);
    await lab.click(`lesson-${lesson}`);
    await page.waitForSelector('[data-testid="lesson-card"]');
    // Solved when the status no longer says it is solving (the lesson's runs finish in frames).
    await page.waitForFunction(() => !/solving|running/i.test(document.querySelector('[data-testid="status"]')?.textContent ?? ''));
    await page.evaluate(captureDownloads);
    await lab.click('export-json');
    const [file] = await page.waitForFunction(() => window.__downloads.length === 1 && Promise.all(window.__downloads)).then((h) => h.jsonValue());
    const hook = await page.textContent('[data-testid="trace-json"]');
    const status = await lab.status();
    console.log(JSON.stringify({ lesson, status, file: file.download, export: JSON.parse(file.body), hook: JSON.parse(hook) }));
    await page.context().close();
  }
} finally {
  await browser.close();
  await server.close();
}
