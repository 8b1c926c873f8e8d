// Browser benchmarks of the served calculator (`make bench-web`; not a test):
// one assess, a 400-point design chart and an assess with spectra through the
// wasm boundary in headless Chromium, the same assess and chart with both design
// codes (Sétra II, UK NA C), the wasm size gzipped, the time from navigation
// start to the first result on screen and the longest main-thread task of a
// load (to the five plots drawn), and the result and design chart after an
// edit with both codes, as the page times them. Prints a Markdown table.
import { readFileSync } from "node:fs";
import { gzipSync } from "node:zlib";
import { join } from "node:path";
import { chromium } from "playwright-core";
import { CHROMIUM, CHROMIUM_ARGS, ROOT, serveSite } from "./serve.mjs";
import { longestTask, recordLongTasks } from "./longtasks.mjs";

const PAGE_LOADS = 7;
/** The edits of the frequency with both codes on, each a result and a design chart. */
const EDITS = ["2.1", "2.11", "2.12", "2.13", "2.14", "2.15", "2.16"];
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const site = await serveSite();
const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
try {
  // first result after page load and the load's longest task: a fresh context (empty cache) per load
  const firstResults = [];
  const loadTasks = [];
  for (let i = 0; i < PAGE_LOADS; i += 1) {
    const context = await browser.newContext();
    const page = await context.newPage();
    await page.addInitScript(recordLongTasks);
    await page.goto(site.url);
    await page.waitForFunction(() => window.footbridgeTimings?.firstResultMs);
    firstResults.push(await page.evaluate(() => window.footbridgeTimings.firstResultMs));
    await page.waitForFunction(() => Number(document.body.dataset.plots) >= 1 && document.querySelectorAll(".plots .uplot").length >= 5);
    loadTasks.push(await longestTask(page));
    await context.close();
  }

  // an edit with both codes: the page's result (two assessments) and its 400-point design chart
  const edits = { result: [], chart: [] };
  {
    const context = await browser.newContext();
    const page = await context.newPage();
    await page.goto(site.url + "?setra=II&ukna=C");
    await page.waitForFunction(() => Number(document.body.dataset.plots) >= 1);
    for (const f of EDITS) {
      const plotsBefore = await page.evaluate(() => Number(document.body.dataset.plots));
      await page.fill("#f0", f);
      await page.waitForFunction((g) => document.body.dataset.state === "ready" && Number(document.body.dataset.plots) > g, plotsBefore);
      const { lastResultMs, lastChartMs } = await page.evaluate(() => window.footbridgeTimings);
      edits.result.push(lastResultMs);
      edits.chart.push(lastChartMs);
    }
    await context.close();
  }

  const context = await browser.newContext();
  const page = await context.newPage();
  await page.goto(site.url);
  await page.waitForFunction(() => window.footbridgeTimings?.firstResultMs);
  const calls = await page.evaluate(async () => {
    const core = await import("./core/core.js");
    const input = JSON.parse(JSON.stringify({
      bridge: { length_m: 60, width_m: 2.7, modes: [{ frequency_hz: 2.17, modal_mass_kg: 51000, damping_ratio: 0.005, shape: { sine_half_waves: 1 } }] },
      densities_ped_m2: [0.3, 0.7, 1.1, 1.5],
    }));
    // warm up (let the engine tier the wasm up), then the median of batches [ms per call]
    function perCall(fn, perBatch, batches = 15) {
      const until = performance.now() + 1000;
      while (performance.now() < until) fn();
      const times = [];
      for (let b = 0; b < batches; b += 1) {
        const t0 = performance.now();
        for (let i = 0; i < perBatch; i += 1) fn();
        times.push((performance.now() - t0) / perBatch);
      }
      times.sort((a, b) => a - b);
      return { median: times[Math.floor(batches / 2)], best: times[0] };
    }
    const check = (r) => { if (r.error) throw new Error(r.error.message); return r; };
    const withCodes = { ...input, codes: { setra: { class: "II" }, uk_na: { class: "C" } } };
    return {
      assess: perCall(() => check(core.assessInput(input)), 200),
      spectra: perCall(() => check(core.assessInput(input, { spectra: true })), 5),
      chart: perCall(() => check(core.chartInput(input, 1, 5, 400)), 2),
      assessCodes: perCall(() => check(core.assessInput(withCodes)), 20),
      chartCodes: perCall(() => check(core.chartInput(withCodes, 1, 5, 400)), 1, 5),
    };
  });
  await context.close();

  // the page's module (pkg-page/); the workers' full one (pkg/) loads only when a simulation starts
  const wasm = readFileSync(join(ROOT, "site/pkg-page/footbridge_crowd_bg.wasm"));
  const gzipKB = gzipSync(wasm, { level: 9 }).length / 1024;
  const workerWasm = readFileSync(join(ROOT, "site/pkg/footbridge_crowd_bg.wasm"));
  const workerGzipKB = gzipSync(workerWasm, { level: 9 }).length / 1024;
  const rows = [
    ["one `assess`, De Gasperi (1 mode, 4 densities), JS object in and out", "< 0.2 ms", calls.assess.median, calls.assess.best, "ms"],
    ["400-point design chart (1 mode, 4 densities)", "< 50 ms", calls.chart.median, calls.chart.best, "ms"],
    ["`assess` with spectra (psds and pdfs, 4 densities)", "", calls.spectra.median, calls.spectra.best, "ms"],
    ["one `assess` with both codes (Sétra II, UK NA C: two group integrations)", "", calls.assessCodes.median, calls.assessCodes.best, "ms"],
    ["400-point design chart with both codes (1 mode, 4 densities)", "", calls.chartCodes.median, calls.chartCodes.best, "ms"],
    ["page wasm (pkg-page/), gzipped (raw " + (wasm.length / 1024).toFixed(0) + " KB)", "< 250 KB", gzipKB, gzipKB, "KB"],
    ["simulation workers' wasm (pkg/), gzipped (raw " + (workerWasm.length / 1024).toFixed(0) + " KB)", "", workerGzipKB, workerGzipKB, "KB"],
    [`first result after page load (navigation start → table, empty cache, ${PAGE_LOADS} loads)`, "< 500 ms", median(firstResults), Math.min(...firstResults), "ms"],
    [`longest main-thread task of a load, navigation start → the five plots drawn (${PAGE_LOADS} loads)`, "≤ 50 ms", median(loadTasks), Math.min(...loadTasks), "ms"],
    [`result after an edit, both codes (form read → results on screen, the page's two tasks; ${EDITS.length} edits)`, "< 50 ms", median(edits.result), Math.min(...edits.result), "ms"],
    [`the page's 400-point design chart after that edit, both codes (in the core, one density per task)`, "", median(edits.chart), Math.min(...edits.chart), "ms"],
  ];
  const fmt = (x) => (x < 1 ? x.toFixed(3) : x < 10 ? x.toFixed(2) : x.toFixed(1));
  console.log(`| benchmark | target | median | best |\n|---|---|---|---|`);
  for (const [what, target, med, best, unit] of rows) console.log(`| ${what} | ${target} | ${fmt(med)} ${unit} | ${fmt(best)} ${unit} |`);
  console.log("\nA longest task of 0 ms: none over 50 ms (the threshold of Chromium's long-task entries).");
  console.log(`Chromium ${browser.version()}, load average ${(await import("node:os")).loadavg().map((x) => x.toFixed(2)).join(" ")}`);
} finally {
  await browser.close();
  site.stop();
}
