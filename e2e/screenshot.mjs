// The README's picture (`make screenshot`; not a test): the calculator on its
// opening example, the De Gasperi footbridge, as served from site/, written
// to docs/screenshot.png.
import { join } from "node:path";
import { serveSite, startBrowser, ROOT } from "./serve.mjs";

const server = await serveSite();
const browser = await startBrowser();
try {
  const page = await browser.context.newPage();
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto(server.url);
  await page.waitForSelector("#results-table table tbody tr", { timeout: 30_000 });
  await page.waitForTimeout(1000); // the plots draw after the table
  const path = join(ROOT, "docs", "screenshot.png");
  await page.screenshot({ path });
  console.log(`wrote ${path}`);
} finally {
  await browser.close();
  server.stop();
}
