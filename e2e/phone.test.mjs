// The calculator on a phone, in headless Chromium emulating one (390 × 844 CSS px, device scale 3,
// mobile viewport, touch): no horizontal scroll of the page, wide tables scroll within themselves,
// the inputs and buttons are at least 44 px tall, axe-core finds no serious or critical violation
// there either, and a screenshot of the whole page is left in e2e/artifacts/phone.png.
import { test } from "node:test";
import assert from "node:assert/strict";
import { join } from "node:path";
import { ARTIFACTS, openForTests } from "./serve.mjs";
import { AXE_SCRIPT, seriousViolations } from "./axe.mjs";

const PHONE = { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true };
const TAP_PX = 44;
const CODES_URL = "?L=60&B=2.7&f=2.17&M=51000&xi=0.005&rho=0.3,0.7,1.1,1.5&setra=II&setra_comfort=minimum&ukna=C";

let page;
const opened = openForTests({ browser: PHONE, initScripts: [{ path: AXE_SCRIPT }], setup: (o) => (page = o.page) });

test("at 390 × 844: no horizontal scroll, tables scroll within themselves, 44 px tap targets, axe clean", async () => {
  await page.goto(opened.site.url + CODES_URL);
  await page.waitForFunction(() => document.body.dataset.state === "ready" && Number(document.body.dataset.plots) >= 1);
  const { scrollWidth, innerWidth } = await page.evaluate(() => ({ scrollWidth: document.scrollingElement.scrollWidth, innerWidth: window.innerWidth }));
  assert.equal(innerWidth, 390);
  assert.ok(scrollWidth <= innerWidth, `page ${scrollWidth} px wide in a ${innerWidth} px viewport`);

  // every table wider than its panel sits in a box that scrolls sideways, inside the viewport
  const tables = await page.$$eval("table", (all) =>
    all.map((table) => {
      const box = table.parentElement;
      return { id: table.className, wide: table.scrollWidth > box.clientWidth, scrolls: getComputedStyle(box).overflowX === "auto", right: box.getBoundingClientRect().right };
    }),
  );
  assert.ok(tables.some((t) => t.wide), "some table is wider than a phone (the results table)");
  for (const table of tables) {
    if (table.wide) assert.ok(table.scrolls, `${table.id}: its box scrolls sideways`);
    assert.ok(table.right <= 390 + 0.5, `${table.id}: its box ends inside the viewport (${table.right})`);
  }

  const small = await page.$$eval("input:not([type=radio]):not([type=checkbox]), select, button", (controls, min) =>
    controls.filter((c) => c.offsetParent !== null && c.getBoundingClientRect().height < min).map((c) => `${c.id || c.name || c.textContent.trim()} ${c.getBoundingClientRect().height.toFixed(0)} px`), TAP_PX);
  assert.deepEqual(small, [], `controls under ${TAP_PX} px tall`);

  assert.deepEqual(await seriousViolations(page), []);
  await page.screenshot({ path: join(ARTIFACTS, "phone.png"), fullPage: true });
});

test("on the phone, a tap on an input and typing updates the results", async () => {
  await page.tap("#L");
  await page.fill("#L", "50");
  await page.waitForFunction(() => new URL(location.href).searchParams.get("L") === "50" && document.body.dataset.state === "ready");
  const { scrollWidth, innerWidth } = await page.evaluate(() => ({ scrollWidth: document.scrollingElement.scrollWidth, innerWidth: window.innerWidth }));
  assert.ok(scrollWidth <= innerWidth, `still no horizontal scroll: ${scrollWidth} px`);
});

test("no console error and no request leaving 127.0.0.1", () => {
  assert.deepEqual(opened.problems.consoleErrors, []);
  assert.deepEqual(opened.problems.offHostRequests, []);
});
