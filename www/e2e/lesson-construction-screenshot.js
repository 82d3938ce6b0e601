// The README's screenshot of a lesson with its construction (node lesson-construction-screenshot.js,
// after bash .ci/build): the lesson "The reachable workspace (d)" at 1280×720 with "show this"
// pressed on its inner-radius claim — the report's circle r = 21.47 mm, the true r_min = 18.76 mm
// and the pose that reaches it — saved over www/screenshot-lesson-construction.png. Look at it
// before committing it.
import { join } from 'node:path';
import { serveDist, launch, openPage, Lab, pageHadItsChance } from './harness.js';

const file = join(import.meta.dirname, '..', 'screenshot-lesson-construction.png');
const server = await serveDist();
const browser = await launch();
try {
  const { page, context, problems } = await openPage(browser, server.url, { width: 1280, height: 720, deviceScaleFactor: 1 });
  const lab = new Lab(page);
  await lab.click('lesson-reach');
  await page.waitForSelector('[data-testid="lesson-card"]');
  await page.click('[data-testid="claim-workspace.r_min"] [data-testid="show-claim"]');
  await page.waitForSelector('[data-testid="claim-workspace.r_min"] [data-testid="show-claim"][aria-pressed="true"]');
  await pageHadItsChance(page, { ms: 100 });
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: file });
  if (problems.length) throw new Error(problems.join('; '));
  console.log(`wrote ${file}`);
  await context.close();
} finally {
  await browser.close();
  await server.close();
}
