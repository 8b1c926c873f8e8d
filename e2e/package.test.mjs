// The npm package wasm-pack built in pkg/: pkg-config/ was applied (name,
// licence, files, README), and used from Node as its README says, it returns
// the native CLI's numbers and errors as values.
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
