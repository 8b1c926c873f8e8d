// One worker of the simulation pool (a module worker): loads the wasm core
// and computes whole Monte Carlo runs on request. No physics here either:
// `simulate_run` is the core's, the same code as `footbridge simulate`.
import init, { simulate_run } from "../pkg/footbridge_crowd.js";

const ready = init();

/** A trap (an escaped panic) becomes an error value like any other. */
function run(input, densityIndex, runIndex) {
  try {
    return simulate_run(input, densityIndex, runIndex);
  } catch (e) {
    return { error: { field: "(core)", message: `the simulation failed: ${e?.message ?? e}` } };
  }
}

self.onmessage = async ({ data: { job, input, densityIndex, runIndex } }) => {
  try {
    await ready;
  } catch (e) {
    self.postMessage({ job, run: { error: { field: "(core)", message: `the core could not be loaded in a worker: ${e?.message ?? e}` } }, ms: 0 });
    return;
  }
  const started = performance.now();
  const result = run(input, densityIndex, runIndex);
  self.postMessage({ job, run: result, ms: performance.now() - started });
};
