// The load's work in tasks of its own (www/app.js), in headless Chromium, seen without a clock: a
// MutationObserver, whose callbacks run at the end of each task's script and so between any two
// tasks, notes what is on the page each time the page changes. The table, warnings and verdicts
// come in one task, the rest of the first result (the codes, lateral modes, remedies, calc sheet,
// the plots' menus and `data-state="ready"`) in a later one; then each of the five plots is drawn
// in a task of its own. How long those tasks take is measured by `make bench-web` (e2e/bench.mjs,
// docs/benchmarks.md), never asserted here: another process on the machine lengthens them.
import { test } from "node:test";
import assert from "node:assert/strict";
import { openForTests } from "./serve.mjs";

const DE_GASPERI_URL = "?L=60&B=2.7&f=2.17&M=51000&xi=0.005&rho=0.3,0.7,1.1,1.5";
const PLOT_IDS = ["plot-amax", "plot-design", "plot-force", "plot-accel", "plot-pdf"];

const opened = openForTests();

/** Runs before the page's scripts: every batch of mutations (the end of a task's script, or of a
 * microtask run) records whether the table has rows, the page's state, how many densities the
 * design chart's menu offers and which plots are drawn, whenever one of these changed. */
function recordSteps(plotIds) {
  window.__steps = [];
  const look = () => ({
    table: Boolean(document.querySelector("#results-table tbody tr")),
    state: document.body?.dataset.state ?? null,
    chartDensities: document.getElementById("chart-density")?.options.length ?? 0,
    plots: plotIds.filter((id) => document.querySelector(`#${id} .uplot`)),
  });
  new MutationObserver(() => {
    const now = look();
    if (JSON.stringify(now) !== JSON.stringify(window.__steps.at(-1))) window.__steps.push(now);
  }).observe(document, { subtree: true, childList: true, attributes: true });
}

test("the first result comes in two tasks, then each plot in a task of its own", async () => {
  const page = await opened.browser.context.newPage();
  await page.addInitScript(recordSteps, PLOT_IDS);
  await page.goto(opened.site.url + DE_GASPERI_URL);
  await page.waitForFunction((n) => document.body.dataset.state === "ready" && Number(document.body.dataset.plots) >= 1 && document.querySelectorAll(".plots .uplot").length >= n, PLOT_IDS.length);
  const steps = await page.evaluate(() => window.__steps);

  // the table on screen at the end of a task that did not render the rest of the result
  const firstTable = steps.find((s) => s.table);
  assert.ok(firstTable, "the table appeared");
  assert.notEqual(firstTable.state, "ready", `the table came before the rest: ${JSON.stringify(firstTable)}`);
  assert.equal(firstTable.chartDensities, 0, "the plots' menus came in a later task");
  assert.deepEqual(firstTable.plots, [], "no plot in the table's task");
  const ready = steps.find((s) => s.state === "ready");
  assert.equal(ready.chartDensities, 4, "the rest: one design-chart density per density of the link");
  assert.deepEqual(ready.plots, [], "the plots after the result");

  // the plots one at a time, in their order, every one of the five
  const drawn = steps.map((s) => s.plots.length);
  drawn.slice(1).forEach((n, i) => assert.ok(n - drawn[i] <= 1, `at most one plot more between two looks: ${drawn.join(" → ")}`));
  assert.deepEqual(steps.at(-1).plots, PLOT_IDS);
  assert.deepEqual(
    [...new Set(steps.flatMap((s) => s.plots.at(-1) ?? []))],
    PLOT_IDS,
    "drawn in the page's order: a_max, the design chart, the force and acceleration psds, the pdf",
  );
  await page.close();
});
