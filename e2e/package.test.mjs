// The npm package wasm-pack built in pkg/: pkg-config/ was applied (name,
// licence, files, README), and used from Node as its README says, it returns
// the native CLI's numbers and errors as values. Both builds (pkg/ and the
// page's lean pkg-page/) hand out the HiVOSS classes the CLI's reports use.
// The package carries the embeddable element (pkg/embed/) with every file it
// refers to, and served from the package's folder it shows the CLI's numbers
// computed by the package's own wasm.
import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, readFileSync, readdirSync } from "node:fs";
import { join, posix } from "node:path";
import { ROOT, serveSite, startBrowser, watchPage } from "./serve.mjs";
import { runCli } from "./cli.mjs";

const PKG = join(ROOT, "pkg");

test("pkg/ carries pkg-config/'s package fields, README and licence", () => {
  const built = JSON.parse(readFileSync(join(PKG, "package.json"), "utf8"));
  const ours = JSON.parse(readFileSync(join(ROOT, "pkg-config/package.json"), "utf8"));
  for (const key of Object.keys(ours)) assert.deepEqual(built[key], ours[key], key);
  assert.equal(built.type, "module");
  for (const file of built.files) assert.ok(existsSync(join(PKG, file)), `${file} is in pkg/`);
  assert.equal(readFileSync(join(PKG, "README.md"), "utf8"), readFileSync(join(ROOT, "pkg-config/README.md"), "utf8"));
});

test("from Node, assess returns the native CLI's numbers and errors as values", async () => {
  const { initSync, assess, chart } = await import(join(PKG, "footbridge_crowd.js"));
  initSync({ module: readFileSync(join(PKG, "footbridge_crowd_bg.wasm")) });
  const input = JSON.parse(readFileSync(join(ROOT, "examples/ideal-footbridge.json"), "utf8"));
  const cli = runCli(["assess", join(ROOT, "examples/ideal-footbridge.json")]);
  const report = assess(input);
  report.modes[0].results.forEach((r, i) => {
    const expected = cli.modes[0].results[i];
    for (const method of ["hivoss_sdof", "hivoss_rs", "gesm", "mgesm"]) {
      assert.ok(Math.abs(r[method].a_max_m_s2 - expected[method].a_max_m_s2) <= 1e-9 * expected[method].a_max_m_s2, method);
    }
  });
  assert.equal(chart(input, 1, 5, 11).frequency_hz.length, 11);
  const bad = assess({ ...input, densities_ped_m2: [9] });
  assert.equal(bad.error.field, "densities_ped_m2[0]");
  assert.match(bad.error.message, /allowed \(0, 5\.4\)/);
});

test("pkg/ and pkg-page/ hand out the HiVOSS classes the CLI's reports use", async () => {
  const input = { bridge: { length_m: 60, width_m: 2.7, modes: [{ frequency_hz: 2.17, modal_mass_kg: 51000, damping_ratio: 0.005 }] } };
  const byClass = runCli(["assess", "-"], JSON.stringify({ ...input, traffic_classes: ["TC1", "TC2", "TC3", "TC4", "TC5"] }));
  const byDensity = runCli(["assess", "-"], JSON.stringify({ ...input, densities_ped_m2: [0.1, 0.5, 1, 1.5, 2.5, 4] }));
  for (const dir of ["pkg", "pkg-page"]) {
    const { initSync, reference_classes } = await import(join(ROOT, dir, "footbridge_crowd.js"));
    initSync({ module: readFileSync(join(ROOT, dir, "footbridge_crowd_bg.wasm")) });
    const classes = reference_classes();
    assert.deepEqual(classes.comfort_classes.map((c) => c.name), ["CL1", "CL2", "CL3", "CL4"], dir);
    assert.equal(classes.comfort_classes.at(-1).upper_m_s2, undefined, `${dir}: CL4 has no upper limit`);
    const limits = classes.comfort_classes.slice(0, -1).map((c) => c.upper_m_s2);
    assert.deepEqual(limits, [...limits].sort((x, y) => x - y), `${dir}: the limits ascend`);
    // every class the CLI gives is the first whose upper limit the acceleration does not exceed
    for (const result of byDensity.modes[0].results) {
      for (const method of ["hivoss_sdof", "hivoss_rs", "gesm", "mgesm"]) {
        const a = result[method].a_max_m_s2;
        const expected = classes.comfort_classes.find((c) => c.upper_m_s2 === undefined || a <= c.upper_m_s2).name;
        assert.equal(result[method].comfort_class, expected, `${dir}: ${method} ${a} m/s²`);
      }
    }
    // each traffic class's density is the CLI's on this 60 m × 2.7 m deck (TC1: its pedestrians on 162 m²)
    assert.deepEqual(classes.traffic_classes.map((c) => c.name), byClass.modes[0].results.map((r) => r.traffic_class), dir);
    classes.traffic_classes.forEach((c, i) => {
      const density = c.pedestrians !== undefined ? c.pedestrians / (60 * 2.7) : c.density_ped_m2;
      assert.ok(Math.abs(byClass.modes[0].results[i].density_ped_m2 - density) <= 1e-12 * density, `${dir}: ${c.name}`);
    });
  }
});

test("pkg/embed/ holds the element and every file its modules refer to; its core is the package's own", () => {
  const embed = join(PKG, "embed");
  const seen = new Set();
  const visit = (path) => {
    if (seen.has(path)) return;
    seen.add(path);
    assert.ok(existsSync(join(embed, path)), `${path} is in pkg/embed/`);
    if (!path.endsWith(".js")) return;
    const text = readFileSync(join(embed, path), "utf8");
    for (const [, ref] of text.matchAll(/(?:\bimport\s*\(|\bfrom|\bimport|\bnew URL\()\s*"(\.{1,2}\/[^"]+)"/g)) {
      const target = posix.normalize(posix.join(posix.dirname(path), ref));
      // the one way out of embed/: the package's own build
      if (target === "../footbridge_crowd.js") assert.ok(existsSync(join(PKG, "footbridge_crowd.js")));
      else visit(target);
    }
  };
  visit("footbridge-calculator.js");
  for (const file of ["core/core.js", "state/state.js", "results/results.js", "plots/plots.js", "style.css", "vendor/uPlot.esm.js", "vendor/uPlot.min.css", "pkg-page/footbridge_crowd.js"]) {
    assert.ok(seen.has(file), `the element reaches ${file}`);
  }
  assert.deepEqual(readdirSync(join(embed, "pkg-page")), ["footbridge_crowd.js"], "no second wasm in the package");
  assert.match(readFileSync(join(embed, "pkg-page/footbridge_crowd.js"), "utf8"), /export \* from "\.\.\/\.\.\/footbridge_crowd\.js"/);
  assert.ok(existsSync(join(embed, "vendor/uPlot.LICENSE")), "uPlot's licence travels with it");
});

test("served from the package's folder, the element shows the CLI's numbers with the package's own wasm", async () => {
  const server = await serveSite({ dir: PKG });
  const browser = await startBrowser();
  try {
    const page = await browser.context.newPage();
    const problems = watchPage(page);
    const wasm = [];
    page.on("request", (request) => request.url().endsWith(".wasm") && wasm.push(request.url()));
    const html = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>package</title>
<script type="module" src="embed/footbridge-calculator.js"></script></head>
<body><footbridge-calculator id="pkg" L="60" B="2.7" f="1.65" M="151000" xi="0.005" rho="0.3,0.7,1.1,1.5" view="table"></footbridge-calculator></body></html>`;
    await page.route(server.url + "demo.html", (route) => route.fulfill({ contentType: "text/html", body: html }));
    await page.goto(server.url + "demo.html");
    await page.waitForFunction(() => document.getElementById("pkg")?.shadowRoot?.querySelector(".fc")?.dataset.state === "ready");
    const shown = await page.evaluate(() =>
      [...document.getElementById("pkg").shadowRoot.querySelectorAll('td[data-method="mgesm"] .value')].map((v) => Number(v.textContent)),
    );
    const cli = runCli(["assess", join(ROOT, "examples/ideal-footbridge.json")]);
    const expected = cli.modes[0].results.map((r) => r.mgesm.a_max_m_s2);
    assert.equal(shown.length, expected.length);
    // four significant digits shown: within half a unit of the fourth
    shown.forEach((v, i) => assert.ok(Math.abs(v - expected[i]) <= 0.5 * 10 ** (Math.floor(Math.log10(expected[i])) - 3), `ρ ${i}: ${v} vs ${expected[i]}`));
    assert.deepEqual(wasm, [server.url + "footbridge_crowd_bg.wasm"], "the package's own wasm");
    assert.deepEqual(problems.consoleErrors, []);
  } finally {
    await browser.close();
    server.stop();
  }
});
