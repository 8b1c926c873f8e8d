// The npm package wasm-pack built in pkg/: pkg-config/ was applied (name,
// licence, files, README), and used from Node as its README says, it returns
// the native CLI's numbers and errors as values. Both builds (pkg/ and the
// page's lean pkg-page/) hand out the HiVOSS classes the CLI's reports use.
import { test } from "node:test";
import assert from "node:assert/strict";
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { ROOT } from "./serve.mjs";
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
