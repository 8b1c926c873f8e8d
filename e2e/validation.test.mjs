// The validation page: one row per case file of tests/cases/, every case the page's core can
// compute shown as passing (computed in this browser: each row's value is checked here against
// its case file's expected value too, independently of the page's verdict), the Monte Carlo cases
// listed as checked by the native test suite; linked from the calculator; no console error.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { ARTIFACTS, ROOT, openForTests } from "./serve.mjs";

const CASES = readdirSync(join(ROOT, "tests/cases"))
  .filter((f) => f.endsWith(".json"))
  .map((f) => JSON.parse(readFileSync(join(ROOT, "tests/cases", f), "utf8")));

const opened = openForTests();

test("the validation page lists every case file and each computed case passes", async () => {
  const { page, site, problems } = opened;
  await page.goto(site.url + "validation.html");
  await page.waitForFunction(() => document.body.dataset.state === "ready" || document.body.dataset.state === "error");
  assert.equal(await page.evaluate(() => document.body.dataset.state), "ready", await page.textContent("#validation-summary"));
  const rows = await page.$$eval("tr[data-case]", (trs) =>
    trs.map((tr) => ({ id: tr.dataset.case, status: tr.dataset.status, value: tr.querySelector("td[data-value]")?.dataset.value, text: tr.textContent })),
  );
  assert.equal(rows.length, CASES.length, "one row per case file");
  assert.deepEqual(rows.map((r) => r.id).sort(), CASES.map((c) => c.id).sort());
  for (const c of CASES) {
    const row = rows.find((r) => r.id === c.id);
    if (c.checked_by === "native") {
      assert.equal(row.status, "native", c.id);
      assert.ok(row.text.includes(c.test), `${c.id} names its test`);
      continue;
    }
    assert.equal(row.status, "pass", `${c.id}: ${row.text}`);
    // a single number: the browser's value within the case's tolerance, checked here as well
    if (typeof c.expected === "number" && row.value !== undefined) {
      const x = Number(row.value);
      const { relative, absolute } = c.tolerance;
      const within = relative !== undefined ? Math.abs(x / c.expected - 1) <= relative : Math.abs(x - c.expected) <= absolute;
      assert.ok(within, `${c.id}: ${x} vs ${c.expected}`);
    }
  }
  const live = CASES.filter((c) => c.checked_by !== "native").length;
  assert.ok(live >= 40, `${live} cases computed live`);
  assert.equal(await page.evaluate(() => Number(document.body.dataset.pass)), live);
  assert.match(await page.textContent("#validation-summary"), new RegExp(`^${CASES.length} cases: ${live} pass and 0 fail`));
  await page.screenshot({ path: join(ARTIFACTS, "validation.png"), fullPage: true });
  assert.deepEqual(problems.consoleErrors, []);
  assert.deepEqual(problems.offHostRequests, []);
});

test("the calculator links to the validation page", async () => {
  const { page, site } = opened;
  await page.goto(site.url);
  await page.waitForFunction(() => document.body.dataset.state === "ready");
  await page.click('a[href="validation.html"]');
  await page.waitForFunction(() => document.body.dataset.state === "ready");
  assert.match(page.url(), /validation\.html$/);
});
