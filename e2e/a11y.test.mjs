// Accessibility of the calculator in headless Chromium: axe-core (npm, pinned in package.json,
// injected before the page's scripts with addInitScript, which the page's CSP does not govern)
// finds no serious or critical violation in each state a user reaches: results shown, an
// invalid input, a lateral mode, both design codes on; every input has a label; and the main
// flow works from the keyboard alone: Tab to an input and type (the results change, as the
// native CLI says they should), choose a paper example, export with Enter, start a simulation.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { ROOT, openForTests, openSitePage } from "./serve.mjs";
import { runCli } from "./cli.mjs";
import { AXE_SCRIPT, seriousViolations } from "./axe.mjs";
import { download } from "./compare.mjs";

const DE_GASPERI_URL = "?L=60&B=2.7&f=2.17&M=51000&xi=0.005&rho=0.3,0.7,1.1,1.5";
const STATES = {
  "results shown": DE_GASPERI_URL,
  "an invalid input": DE_GASPERI_URL.replace("xi=0.005", "xi=0.9"),
  "a lateral mode": "?L=100&B=3&f=2,0.9&M=60000,60000&xi=0.008,0.008&k=1,1&dir=v,l&mpm=1200&rho=0.1,0.5,1.5",
  "both design codes on": DE_GASPERI_URL + "&setra=II&setra_comfort=minimum&ukna=C",
};
/** The simulation the keyboard starts: the fixture's short crowd (tests/fixtures/crowd_short.input.json), one run. */
const SHORT_URL = "?L=30&B=2&f=1.8&M=20000&xi=0.01&k=1&rho=0.4,0.8&traffic=crowd&runs=1&seed=3";

let site;
let page;
let problems;
openForTests({ initScripts: [{ path: AXE_SCRIPT }], setup: (opened) => ({ site, page, problems } = opened) });

const ready = () => page.waitForFunction(() => document.body.dataset.state === "ready" && Number(document.body.dataset.plots) >= 1);

for (const [state, url] of Object.entries(STATES)) {
  test(`axe-core: no serious or critical violation with ${state}`, async () => {
    await page.goto(site.url + url);
    if (state === "an invalid input") await page.waitForFunction(() => document.body.dataset.state === "invalid");
    else await ready();
    if (state === "a lateral mode") assert.equal(await page.isHidden("#lateral-panel"), false, "the lateral panel shows");
    if (state === "both design codes on") assert.equal(await page.isHidden("#codes-panel"), false, "the codes panel shows");
    assert.deepEqual(await seriousViolations(page), []);
  });
}

test("axe-core: no serious or critical violation on the validation page, every case computed", async () => {
  await page.goto(site.url + "validation.html");
  await page.waitForFunction(() => document.body.dataset.state === "ready", null, { timeout: 60_000 });
  assert.deepEqual(await seriousViolations(page), []);
});

test("axe-core: no serious or critical violation on the embed page, both elements drawn", async () => {
  // axe-core adds a <style> of its own while it walks shadow roots, which the page's CSP refuses;
  // this page is audited with the CSP bypassed (every other e2e file holds the page to its CSP)
  const embed = await openSitePage({ bypassCSP: true });
  try {
    await embed.page.addInitScript({ path: AXE_SCRIPT });
    await embed.page.goto(embed.site.url + "embed.html");
    await embed.page.waitForFunction(() => {
      const elements = [...document.querySelectorAll("footbridge-calculator")];
      return elements.length === 2 && elements.every((e) => e.result);
    });
    assert.deepEqual(await seriousViolations(embed.page), []);
  } finally {
    await embed.close();
  }
});

test("every input, select and button has an accessible name, every input and select a label", async () => {
  await page.goto(site.url + STATES["both design codes on"]);
  await ready();
  const unlabelled = await page.$$eval("input, select, textarea", (controls) =>
    controls.filter((c) => !c.labels?.length && !c.getAttribute("aria-label") && !c.getAttribute("aria-labelledby")).map((c) => c.id || c.outerHTML),
  );
  assert.deepEqual(unlabelled, []);
  const unnamed = await page.$$eval("button", (buttons) => buttons.filter((b) => !b.textContent.trim() && !b.getAttribute("aria-label")).map((b) => b.id || b.outerHTML));
  assert.deepEqual(unnamed, []);
});

/** Presses Tab (`key`: or Shift+Tab) until `selector` has the focus (at most `limit` times); fails
 * when it never does. */
async function tabTo(selector, key = "Tab", limit = 120) {
  for (let i = 0; i < limit; i += 1) {
    if (await page.evaluate((s) => document.activeElement?.matches(s), selector)) return;
    await page.keyboard.press(key);
  }
  assert.fail(`Tab never reached ${selector}`);
}

test("keyboard only: Tab to the span and type, choose an example, export with Enter, start a simulation", async () => {
  await page.goto(site.url + DE_GASPERI_URL);
  await ready();
  const before = await page.textContent("#results-table");

  // an input: the span, typed; the table changes to the CLI's numbers for a 50 m span
  await page.keyboard.press("Tab");
  await tabTo("#L");
  await page.keyboard.press("Control+A");
  await page.keyboard.type("50");
  await page.waitForFunction(() => new URL(location.href).searchParams.get("L") === "50" && document.body.dataset.state === "ready");
  const deGasperi = JSON.parse(readFileSync(join(ROOT, "examples/de-gasperi.json"), "utf8"));
  const span50 = runCli(["assess", "-"], JSON.stringify({ ...deGasperi, bridge: { ...deGasperi.bridge, length_m: 50 } }));
  const gesm = span50.modes[0].results[0].gesm.a_max_m_s2;
  const shownGesm = Number(await page.textContent('tr[data-mode="0"][data-density="0.3"] td[data-method="gesm"] .value'));
  assert.ok(Math.abs(shownGesm - gesm) <= 0.005 * gesm, `GESM at ρ 0.3 for L 50 m: page ${shownGesm}, CLI ${gesm}`);
  assert.notEqual(await page.textContent("#results-table"), before);

  // an example, chosen from the select with the arrow keys and Enter
  await tabTo("#examples", "Shift+Tab");
  const optionCount = await page.$$eval("#examples option", (o) => o.length);
  assert.ok(optionCount >= 2);
  await page.keyboard.press("ArrowDown"); // a closed select in Chromium: ArrowDown picks the next option
  await page.waitForFunction(() => new URL(location.href).searchParams.get("L") !== "50" && document.body.dataset.state === "ready");

  // export: Tab to the button, Enter downloads the CSV
  await tabTo("#export-csv");
  assert.match((await download(page, { key: "Enter" }, "keyboard-export.csv")).suggested, /\.csv$/);

  // simulate: a short run started with the keyboard
  await page.goto(site.url + SHORT_URL);
  await page.waitForFunction(() => document.body.dataset.state === "ready" && !document.querySelector("#sim-start").disabled);
  await page.keyboard.press("Tab");
  await tabTo("#sim-start");
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => document.body.dataset.simulation === "done", null, { timeout: 120_000 });
  await tabTo("#sim-export-json");
  assert.equal(await page.isDisabled("#sim-export-json"), false);
});

test("no console error and no request leaving 127.0.0.1", () => {
  assert.deepEqual(problems.consoleErrors, []);
  assert.deepEqual(problems.offHostRequests, []);
});
