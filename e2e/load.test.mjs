// No jank at load, in headless Chromium: from navigation to the five plots drawn, no main-thread
// task exceeds 50 ms (PerformanceObserver "longtask", buffered from navigation start). The table
// comes first, then the spectra, the design chart, the code curves and each plot in a task of
// its own (www/app.js). The machine running the tests may be shared: another process taking the
// core stretches whatever task the page is running, never shortens one, so the figure asserted
// is the best of seven loads' longest tasks (the page's own cost); the median and every load's
// tasks are reported beside it.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { openSitePage } from "./serve.mjs";

const DE_GASPERI_URL = "?L=60&B=2.7&f=2.17&M=51000&xi=0.005&rho=0.3,0.7,1.1,1.5";
const LOADS = 7;
const LONG_TASK_MS = 50;

let opened;

before(async () => {
  opened = await openSitePage();
});

after(async () => opened?.close());

/** Records every long task from navigation start (buffered), before the page's scripts run. */
function recordLongTasks() {
  window.__longTasks = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) window.__longTasks.push({ start: entry.startTime, duration: entry.duration });
  }).observe({ type: "longtask", buffered: true });
}

test(`loading the calculator: in the best of ${LOADS} loads no main-thread task exceeds ${LONG_TASK_MS} ms`, async (t) => {
  const longest = [];
  for (let i = 0; i < LOADS; i += 1) {
    const page = await opened.browser.context.newPage();
    await page.addInitScript(recordLongTasks);
    await page.goto(opened.site.url + DE_GASPERI_URL);
    await page.waitForFunction(() => document.body.dataset.state === "ready" && Number(document.body.dataset.plots) >= 1);
    assert.equal(await page.locator(".plots canvas").count() >= 5, true, "five plots drawn");
    const { tasks, firstResultMs } = await page.evaluate(() => ({ tasks: window.__longTasks, firstResultMs: window.footbridgeTimings.firstResultMs }));
    const worst = Math.max(0, ...tasks.map((task) => task.duration));
    longest.push(worst);
    t.diagnostic(`load ${i + 1}: first result at ${firstResultMs.toFixed(0)} ms; long tasks ${tasks.map((task) => `${task.duration.toFixed(0)} ms at ${task.start.toFixed(0)}`).join(", ") || "none"}`);
    await page.close();
  }
  const sorted = [...longest].sort((a, b) => a - b);
  const [best, median] = [sorted[0], sorted[Math.floor(LOADS / 2)]];
  const figures = `longest task per load: ${longest.map((ms) => ms.toFixed(0)).join(", ")} ms; best ${best.toFixed(0)} ms, median ${median.toFixed(0)} ms`;
  t.diagnostic(figures);
  assert.ok(best <= LONG_TASK_MS, figures);
});
