// The README's screenshot of the joint-space panel during the report's run (2), at 1366×768:
// node screenshot-joint-space.js after bash .ci/build; saved over www/screenshot-joint-space.png.
// Look at it before committing it.
import { join } from 'node:path';
import { serveDist, launch, openPage, Lab, pageHadItsChance } from './harness.js';

const server = await serveDist();
const browser = await launch();
try {
  const { page, problems } = await openPage(browser, server.url, { width: 1366, height: 768, deviceScaleFactor: 1 });
  const lab = new Lab(page);
  await lab.click('lesson-run2');
  await page.waitForSelector('[data-testid="lesson-card"]');
  await lab.showLast();
  await lab.click('joint-space-toggle');
  await page.waitForSelector('[data-testid="joint-space"][data-viewport]');
  await pageHadItsChance(page);
  await page.screenshot({ path: join(import.meta.dirname, '..', 'screenshot-joint-space.png') });
  if (problems.length) throw new Error(problems.join('\n'));
} finally {
  await browser.close();
  await server.close();
}
