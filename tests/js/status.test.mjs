// The page's error texts (www/core/status.js, plain ES module, no DOM on import):
// input, usage and I/O errors read "field: message" as they always have, an
// error value without a kind too; an internal error says it is a defect to
// report (once); a trap or thrown error becomes an internal error value.
import { test } from "node:test";
import assert from "node:assert/strict";

const { errorText, errorValue, guarded, isInternal } = await import(new URL("../../www/core/status.js", import.meta.url).href);

test("input, usage and I/O errors, and errors without a kind, read field: message", () => {
  const message = "0.5 is out of range: allowed [0.0001, 0.2]";
  for (const kind of ["input", "usage", "io", undefined]) {
    assert.equal(errorText({ kind, field: "bridge.modes[0].damping_ratio", message }), `bridge.modes[0].damping_ratio: ${message}`);
  }
  assert.equal(errorText({ kind: "input", message: "no field" }), "no field");
});

test("an internal error says it is a defect to report, once", () => {
  assert.equal(
    errorText({ kind: "internal", field: "modes[0].results[0].gesm.a_max_m_s2", message: "the computation produced a non-finite number for this input" }),
    "Internal error (a defect: please report it): modes[0].results[0].gesm.a_max_m_s2: the computation produced a non-finite number for this input",
  );
  assert.equal(
    errorText({ kind: "internal", field: "(report)", message: "the computation produced a non-finite number for this input; please report it" }),
    "Internal error (a defect): (report): the computation produced a non-finite number for this input; please report it",
  );
  assert.ok(isInternal({ kind: "internal" }));
  assert.ok(!isInternal({ kind: "input" }) && !isInternal({}) && !isInternal(undefined));
});

test("a trap or thrown error becomes an internal error value; a value passes through", () => {
  const trapped = guarded(() => {
    throw new WebAssembly.RuntimeError("unreachable");
  });
  assert.deepEqual(trapped, errorValue("internal", "(core)", "the calculation failed: unreachable"));
  assert.deepEqual(guarded(() => { throw "text"; }, "the simulation failed"), { error: { kind: "internal", field: "(core)", message: "the simulation failed: text" } });
  const report = { modes: [] };
  assert.equal(guarded(() => report), report);
  const inputError = { error: { kind: "input", field: "runs", message: "required" } };
  assert.equal(guarded(() => inputError), inputError);
});
