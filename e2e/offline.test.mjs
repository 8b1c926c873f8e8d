// Offline after one visit, in headless Chromium: the first load installs the service worker (sw.js),
// which precaches the build (site/build.json's files) and takes control; Chromium finds the page
// installable (its manifest and worker meet the install criteria: CDP Page.getInstallabilityErrors);
// with the network off a reload shows the same table, and a short crowd simulation still runs in its
// workers (the full wasm core from the cache). Then a second build (a copy of site/ with one file
// changed, stamped again by scripts/site-build.mjs) is served on the same origin: the page offers
// it, takes it on Reload, reports its build id and only its cache remains.
import { test, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { appendFileSync, cpSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { ROOT, openForTests, serveSite } from "./serve.mjs";

/** The fixture's short crowd (tests/fixtures/crowd_short.input.json): 2 runs × 2 densities. */
const SHORT_URL = "?L=30&B=2&f=1.8&M=20000&xi=0.01&k=1&rho=0.4,0.8&traffic=crowd&runs=2&seed=3";

let page;
let problems;
let secondSite = null;
let secondDir = null;

const opened = openForTests({ setup: (o) => ({ page, problems } = o) });

after(async () => {
  await secondSite?.stop();
  if (secondDir) rmSync(secondDir, { recursive: true, force: true });
});

const built = JSON.parse(readFileSync(join(ROOT, "site/build.json"), "utf8"));
const cacheNames = () => page.evaluate(() => caches.keys());
const tableText = () => page.textContent("#results-table");
const ready = () => page.waitForFunction(() => document.body.dataset.state === "ready" && Number(document.body.dataset.plots) >= 1);

test("one visit: the worker controls the page, has cached the build, and Chromium can install the app", async () => {
  await page.goto(opened.site.url + SHORT_URL);
  await ready();
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 60_000 });
  assert.equal(await page.getAttribute("body", "data-build"), built.build_id, "the page reports the build it came from");
  assert.equal(await page.textContent("#build-id"), `build ${built.build_id}`);
  const names = await cacheNames();
  assert.equal(names.length, 1, `one cache: ${names}`);
  assert.ok(names[0].endsWith(` ${built.build_id}`), `the cache is named after the build: ${names[0]}`);
  const cached = await page.evaluate(async (name) => (await (await caches.open(name)).keys()).map((r) => new URL(r.url).pathname), names[0]);
  for (const { path } of built.files) assert.ok(cached.includes(`/${path}`), `${path} is cached`);

  const cdp = await page.context().newCDPSession(page);
  const { installabilityErrors } = await cdp.send("Page.getInstallabilityErrors");
  assert.deepEqual(installabilityErrors, [], "Chromium's install criteria are met");
  const { errors } = await cdp.send("Page.getAppManifest");
  assert.deepEqual(errors, [], "the manifest parses");
});

test("offline: a reload shows the same table, and a short simulation runs in the workers", async () => {
  const online = await tableText();
  await page.context().setOffline(true);
  try {
    await page.reload();
    await ready();
    const logged = problems.consoleErrors.length;
    const network = await page.evaluate(() => fetch("not-in-the-build.txt").then((r) => `HTTP ${r.status}`, (e) => e.name));
    assert.equal(network, "TypeError", "the network is off: what the cache lacks cannot be fetched");
    // the refused fetch is logged by Chromium; it is this test's own, not the page's
    await page.waitForTimeout(200);
    assert.deepEqual(problems.consoleErrors.splice(logged), ["Failed to load resource: net::ERR_FAILED"]);
    assert.equal(await tableText(), online, "the same results offline");
    assert.equal(await page.getAttribute("body", "data-build"), built.build_id);
    await page.waitForFunction(() => !document.querySelector("#sim-start").disabled);
    await page.click("#sim-start");
    await page.waitForFunction(() => ["done", "failed"].includes(document.body.dataset.simulation), null, { timeout: 120_000 });
    assert.equal(await page.getAttribute("body", "data-simulation"), "done", await page.textContent("#sim-status"));
    assert.equal(await page.locator("#sim-table tbody tr").count(), 2, "one row per density");
    assert.match(await page.textContent("#sim-progress-text"), /^4 of 4 runs in/);
  } finally {
    await page.context().setOffline(false);
  }
});

test("a second build on the same origin: offered, taken on Reload, its id shown, the old cache deleted", async () => {
  secondDir = mkdtempSync(join(tmpdir(), "footbridge-site-"));
  cpSync(join(ROOT, "site"), secondDir, { recursive: true });
  appendFileSync(join(secondDir, "style.css"), "\n/* the second build */\n");
  execFileSync("node", [join(ROOT, "scripts/site-build.mjs"), secondDir]);
  const second = JSON.parse(readFileSync(join(secondDir, "build.json"), "utf8"));
  assert.notEqual(second.build_id, built.build_id, "a changed file is a new build id");

  const { port } = opened.site;
  await opened.site.stop();
  secondSite = await serveSite({ dir: secondDir, port });
  // the navigation is answered by the old build's worker, which fetches sw.js anew: the new build installs
  await page.reload();
  await ready();
  assert.equal(await page.getAttribute("body", "data-build"), built.build_id, "until Reload the page stays on its own build");
  await page.waitForFunction(() => document.body.dataset.update === "ready", null, { timeout: 60_000 });
  assert.equal(await page.isHidden("#update-notice"), false, "the page says a newer version is ready");
  await Promise.all([page.waitForEvent("load"), page.click("#update-reload")]);
  await page.waitForFunction((id) => document.body.dataset.build === id, second.build_id);
  await ready();
  const names = await cacheNames();
  assert.equal(names.length, 1, `only one cache remains: ${names}`);
  assert.ok(names[0].endsWith(` ${second.build_id}`), `the new build's: ${names[0]}`);
  const css = await page.evaluate(async () => (await fetch("style.css")).text());
  assert.match(css, /the second build/, "the page's files are the second build's");
});

test("no console error and no request leaving 127.0.0.1", () => {
  assert.deepEqual(problems.consoleErrors, []);
  assert.deepEqual(problems.offHostRequests, []);
});
