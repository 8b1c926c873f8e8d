// The embeddable calculator, <footbridge-calculator> (www/footbridge-calculator.js), in Debian's
// headless Chromium: the example page embed.html shows its two bridges with the native CLI's
// numbers (read inside the shadow roots, to 3 significant digits) from one loaded core, under the
// strict CSP with no violation; an attribute changed on one element redraws that one only; a bad
// attribute shows the core's error (the CLI's field and message) with the attribute's name; the
// page's rules do not reach inside the element and its rules do not reach the page; and the
// element works from a page elsewhere on the site and with the site served under a deeper path.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { ARTIFACTS, ROOT, openForTests } from "./serve.mjs";
import { cliPath, runCli } from "./cli.mjs";
import { assertTableMatches, readResultsTable } from "./compare.mjs";

const example = (name) => JSON.parse(readFileSync(join(ROOT, "examples", name), "utf8"));
const cliAssess = (input) => runCli(["assess", "-"], JSON.stringify(input));

/** The CLI's error for an input it refuses: `{kind, field, message}` (one JSON line on stderr, exit 2). */
function cliError(input) {
  try {
    execFileSync(cliPath(), ["assess", "-"], { input: JSON.stringify(input), stdio: ["pipe", "pipe", "pipe"] });
  } catch (e) {
    assert.equal(e.status, 2, "the CLI refuses the input with exit status 2");
    return JSON.parse(String(e.stderr).trim().split("\n").at(-1)).error;
  }
  throw new Error("the CLI accepted the input");
}

let page;
let site;
let problems;
/** The wasm files the page fetched. */
let wasmRequests = [];

openForTests({
  setup: async (opened) => {
    ({ page, site, problems } = opened);
    page.on("request", (request) => {
      if (request.url().endsWith(".wasm")) wasmRequests.push(request.url());
    });
    // every Content-Security-Policy violation, and every element's results (events bubble out of the shadow roots)
    await page.addInitScript(() => {
      window.cspViolations = [];
      document.addEventListener("securitypolicyviolation", (e) => window.cspViolations.push(`${e.violatedDirective}: ${e.blockedURI}`));
      window.renders = {};
      document.addEventListener("footbridge-result", (e) => (window.renders[e.target.id] = (window.renders[e.target.id] ?? 0) + 1));
    });
  },
});

/** Waits until element `id` shows results (`state` "ready") or an error ("invalid"). */
const settled = (id, state = "ready") =>
  page.waitForFunction(([id, state]) => document.getElementById(id)?.shadowRoot?.querySelector(".fc")?.dataset.state === state, [id, state]);

/** Every number of element `id`'s results table, read inside its shadow root. */
const readTable = (id) => readResultsTable(page, id);

/** Sets attribute `name` of element `id` and waits for its next result or error. */
function setAttribute(id, name, value) {
  return page.evaluate(
    ([id, name, value]) =>
      new Promise((resolve) => {
        const element = document.getElementById(id);
        const done = (e) => resolve(e.type);
        element.addEventListener("footbridge-result", done, { once: true });
        element.addEventListener("footbridge-error", done, { once: true });
        element.setAttribute(name, value);
      }),
    [id, name, value],
  );
}

test("embed.html: its two elements show De Gasperi's and the ideal footbridge's CLI numbers, from one core", async () => {
  await page.goto(site.url + "embed.html");
  await settled("de-gasperi");
  await settled("ideal");
  assertTableMatches(await readTable("de-gasperi"), cliAssess(example("de-gasperi.json")), "De Gasperi");
  assertTableMatches(await readTable("ideal"), cliAssess(example("ideal-footbridge.json")), "ideal footbridge");
  // the views: `table` has no verdicts and no plots; `full` has the five traffic classes' verdicts and five plots
  const parts = (id) => page.evaluate((id) => [...document.getElementById(id).shadowRoot.querySelectorAll("[data-part]")].map((p) => p.dataset.part), id);
  assert.deepEqual(await parts("de-gasperi"), ["table"]);
  assert.deepEqual(await parts("ideal"), ["table", "verdicts", "plots"]);
  const tcReport = cliAssess({ ...example("ideal-footbridge.json"), densities_ped_m2: undefined, traffic_classes: ["TC1", "TC2", "TC3", "TC4", "TC5"] });
  const verdicts = await page.evaluate(() => [...document.getElementById("ideal").shadowRoot.querySelectorAll("#verdicts li strong")].map((s) => s.textContent));
  assert.deepEqual(verdicts, tcReport.modes[0].results.map((r) => r.traffic_class), "one verdict per traffic class of the CLI's");
  await page.waitForFunction(() => document.getElementById("ideal").shadowRoot.querySelectorAll(".plots canvas").length >= 5);
  assert.equal(await page.locator("#ideal .plots canvas").count() >= 5, true, "five plots drawn inside the element");
  // the light DOM holds no table of the element's: it is all inside the shadow roots
  assert.equal(await page.evaluate(() => document.querySelectorAll("table").length), 0);
  assert.equal(wasmRequests.length, 1, `one wasm core for both elements: ${wasmRequests.join(", ")}`);
  assert.match(wasmRequests[0], /\/pkg-page\/footbridge_crowd_bg\.wasm$/);
  await page.screenshot({ path: join(ARTIFACTS, "embed.png"), fullPage: true });
});

test("changing xi on the first element redraws it with the CLI's numbers; the second keeps its own", async () => {
  const rendersBefore = await page.evaluate(() => ({ ...window.renders }));
  assert.equal(await setAttribute("de-gasperi", "xi", "0.01"), "footbridge-result");
  const input = example("de-gasperi.json");
  input.bridge.modes[0].damping_ratio = 0.01;
  assertTableMatches(await readTable("de-gasperi"), cliAssess(input), "De Gasperi at ξ 0.01");
  assertTableMatches(await readTable("ideal"), cliAssess(example("ideal-footbridge.json")), "ideal footbridge, untouched");
  const rendersAfter = await page.evaluate(() => ({ ...window.renders }));
  assert.equal(rendersAfter["de-gasperi"], rendersBefore["de-gasperi"] + 1, "the changed element rendered once");
  assert.equal(rendersAfter.ideal, rendersBefore.ideal, "the other element did not render again");
  // several attributes set in a row: the first result after them has both (the debounce), the long form `span` read as L
  const first = await page.evaluate(
    () =>
      new Promise((resolve) => {
        const element = document.getElementById("de-gasperi");
        element.addEventListener("footbridge-result", (e) => resolve(e.detail.input), { once: true });
        element.setAttribute("span", "80");
        element.setAttribute("rho", "0.5,1");
      }),
  );
  assert.equal(first.bridge.length_m, 80);
  assert.deepEqual(first.densities_ped_m2, [0.5, 1]);
  const longer = example("de-gasperi.json");
  Object.assign(longer, { densities_ped_m2: [0.5, 1] });
  longer.bridge.length_m = 80;
  longer.bridge.modes[0].damping_ratio = 0.01;
  assertTableMatches(await readTable("de-gasperi"), cliAssess(longer), "De Gasperi at L 80 m, ρ 0.5 and 1");
});

test("a bad attribute shows the core's error with the attribute's name, and a good one brings the results back", async () => {
  assert.equal(await setAttribute("de-gasperi", "xi", "0.5"), "footbridge-error");
  const input = example("de-gasperi.json");
  input.bridge.modes[0].damping_ratio = 0.5;
  const expected = cliError(input);
  assert.equal(expected.field, "bridge.modes[0].damping_ratio");
  const shown = await page.evaluate(() => {
    const root = document.getElementById("de-gasperi").shadowRoot;
    return { text: root.querySelector('[part="error"]').textContent, hidden: root.querySelector('[part="error"]').hidden, tables: root.querySelectorAll("[data-part]:not([hidden]) table").length };
  });
  assert.equal(shown.hidden, false);
  assert.equal(shown.text, `xi (mode 1): ${expected.field}: ${expected.message}`);
  assert.equal(shown.tables, 0, "no result beside the error");
  // a value that is not a number, in the long form of the span: named as the attribute the page wrote
  assert.equal(await setAttribute("de-gasperi", "xi", "0.005"), "footbridge-result");
  assert.equal(await setAttribute("de-gasperi", "span", "sixty"), "footbridge-error");
  const spanError = await page.evaluate(() => document.getElementById("de-gasperi").shadowRoot.querySelector('[part="error"]').textContent);
  assert.match(spanError, /^span: bridge\.length_m: /);
  assert.equal(await setAttribute("de-gasperi", "view", "graph"), "footbridge-error");
  assert.match(await page.evaluate(() => document.getElementById("de-gasperi").shadowRoot.textContent), /view: "graph" is not a view: one of table, verdict, chart, full/);
  await page.evaluate(() => document.getElementById("de-gasperi").setAttribute("view", "table"));
  assert.equal(await setAttribute("de-gasperi", "span", "60"), "footbridge-result");
  await settled("de-gasperi");
  assert.deepEqual(await page.evaluate(() => window.cspViolations), [], "no Content-Security-Policy violation");
  assert.deepEqual(problems.consoleErrors, [], "no console error");
  assert.deepEqual(problems.offHostRequests, [], "no request off 127.0.0.1");
});

test("view=\"verdict\" with the design codes' attributes shows the CLI's verdicts; view=\"chart\" its two plots", async () => {
  await page.evaluate(() => {
    const element = document.getElementById("de-gasperi");
    for (const [name, value] of [["span", "60"], ["rho", "0.3,0.7,1.1,1.5"], ["setra", "II"], ["ukna", "C"]]) element.setAttribute(name, value);
  });
  assert.equal(await setAttribute("de-gasperi", "view", "verdict"), "footbridge-result");
  const input = { ...example("de-gasperi.json"), codes: { setra: { class: "II", required_comfort: "mean" }, uk_na: { class: "C" } } };
  const cli = cliAssess(input);
  const shown = await page.evaluate(() => {
    const root = document.getElementById("de-gasperi").shadowRoot;
    return {
      parts: [...root.querySelectorAll("[data-part]")].map((p) => p.dataset.part),
      classes: [...root.querySelectorAll("#verdicts li strong")].map((s) => s.textContent),
      codes: [...root.querySelectorAll("#code-verdicts li")].map((li) => [li.dataset.code, li.dataset.result]),
    };
  });
  assert.deepEqual(shown.parts, ["verdicts"]);
  assert.deepEqual(shown.classes, ["TC1", "TC2", "TC3", "TC4", "TC5"]);
  // the codes' verdicts as the CLI gives them (setra_comfort left out: the core's default, "mean")
  assert.deepEqual(shown.codes, [["setra", cli.modes[0].codes.setra.verdict.result], ["uk_na", cli.modes[0].codes.uk_na.verdict.result]]);
  const plotted = page.evaluate(() => new Promise((resolve) => document.getElementById("de-gasperi").addEventListener("footbridge-plots", resolve, { once: true })));
  await page.evaluate(() => document.getElementById("de-gasperi").setAttribute("view", "chart"));
  await plotted;
  const chart = await page.evaluate(() => {
    const root = document.getElementById("de-gasperi").shadowRoot;
    return { parts: [...root.querySelectorAll("[data-part]")].map((p) => p.dataset.part), plots: [...root.querySelectorAll(".plots figure > div[id]")].map((d) => [d.id, d.querySelectorAll("canvas").length]) };
  });
  assert.deepEqual(chart.parts, ["plots"]);
  assert.deepEqual(chart.plots, [["plot-amax", 1], ["plot-design", 1]]);
  for (const name of ["setra", "ukna"]) await page.evaluate((name) => document.getElementById("de-gasperi").removeAttribute(name), name);
  assert.equal(await setAttribute("de-gasperi", "view", "table"), "footbridge-result");
  assertTableMatches(await readTable("de-gasperi"), cliAssess(example("de-gasperi.json")), "De Gasperi, back to its table");
});

/** A page of the site's origin the test serves itself at `path`: rules for `td`, `.cl`, `.results-table`
 * and the body's font, a table of its own, and one element imported from `moduleSrc`. */
function isolationPage(moduleSrc) {
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Isolation</title>
<style>td { color: rgb(255, 0, 0); } .cl { background: rgb(0, 0, 255); } body { font-family: serif; letter-spacing: 3px; }</style>
<script type="module" src="${moduleSrc}"></script></head>
<body><table class="results-table"><tbody><tr><td id="host-cell" class="num">1</td></tr></tbody></table>
<footbridge-calculator id="iso" view="table" rho="0.3,1.5"></footbridge-calculator></body></html>`;
}

test("no page rule reaches inside the element and none of its rules reaches the page", async () => {
  const path = "guides/isolation.html";
  await page.route(site.url + path, (route) => route.fulfill({ contentType: "text/html", body: isolationPage("../footbridge-calculator.js") }));
  await page.goto(site.url + path);
  await settled("iso");
  const styles = await page.evaluate(() => {
    const root = document.getElementById("iso").shadowRoot;
    const look = (node, ...keys) => Object.fromEntries(keys.map((k) => [k, getComputedStyle(node)[k]]));
    return {
      inside: look(root.querySelector("table.results-table td.num"), "color", "letterSpacing", "fontFamily"),
      badge: look(root.querySelector(".cl"), "backgroundColor"),
      host: look(document.getElementById("host-cell"), "color", "textAlign", "whiteSpace"),
      hostTable: look(document.querySelector("table.results-table"), "borderCollapse"),
      sheets: document.styleSheets.length,
    };
  });
  // inside: the page's style.css (--ink #1d2733), not the host page's red, serif or letter-spacing
  assert.equal(styles.inside.color, "rgb(29, 39, 51)");
  assert.equal(styles.inside.letterSpacing, "normal");
  assert.doesNotMatch(styles.inside.fontFamily, /^serif$/);
  assert.notEqual(styles.badge.backgroundColor, "rgb(0, 0, 255)");
  // outside: the host page's own rule, and none of style.css's `.results-table td` (nowrap) or `td.num` (right)
  assert.deepEqual(styles.host, { color: "rgb(255, 0, 0)", textAlign: "start", whiteSpace: "normal" });
  assert.deepEqual(styles.hostTable, { borderCollapse: "separate" });
  assert.equal(styles.sheets, 1, "the host document has only its own stylesheet");
  assertTableMatches(await readTable("iso"), cliAssess({ ...example("de-gasperi.json"), densities_ped_m2: [0.3, 1.5] }), "another page of the site");
});

test("served under a deeper path, embed.html finds the module, its styles and its wasm beside the module", async () => {
  const prefix = "docs/tools/footbridge/";
  await page.route(`${site.url}${prefix}**`, async (route) => {
    const response = await route.fetch({ url: site.url + route.request().url().slice(site.url.length + prefix.length) });
    await route.fulfill({ response });
  });
  wasmRequests = [];
  await page.goto(site.url + prefix + "embed.html");
  await settled("de-gasperi");
  await settled("ideal");
  assertTableMatches(await readTable("ideal"), cliAssess(example("ideal-footbridge.json")), "ideal footbridge, deeper path");
  assert.deepEqual(wasmRequests, [`${site.url}${prefix}pkg-page/footbridge_crowd_bg.wasm`]);
  const linked = await page.evaluate(() => [...document.getElementById("ideal").shadowRoot.querySelectorAll("link")].map((l) => [l.href, Boolean(l.sheet)]));
  assert.deepEqual(linked.map(([href]) => href.slice(href.lastIndexOf("/footbridge/") + 12)), ["embed/element.css", "vendor/uPlot.min.css", "style.css"]);
  assert.ok(linked.every(([, loaded]) => loaded), "every stylesheet of the element loaded");
  // the full view's plots (plots.js and uPlot, imported when the numbers are shown) come from there too
  await page.waitForFunction(() => document.getElementById("ideal").shadowRoot.querySelector(".fc").dataset.plots);
  await page.unrouteAll({ behavior: "wait" });
});
