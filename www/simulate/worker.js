// One worker of the simulation pool (a module worker): loads the wasm core
// and computes whole Monte Carlo runs on request. No physics here either:
// `simulate_run` is the core's, the same code as `footbridge simulate`.
import init, { simulate_run } from "../pkg/footbridge_crowd.js";
import { guarded, errorValue } from "../core/status.js";

const ready = init();

self.onmessage = async ({ data: { job, input, densityIndex, runIndex } }) => {
  try {
    await ready;
  } catch (e) {
    self.postMessage({ job, run: errorValue("io", "(core)", `the core could not be loaded in a worker: ${e?.message ?? e}`), ms: 0 });
    return;
  }
  const started = performance.now();
  const result = guarded(() => simulate_run(input, densityIndex, runIndex), "the simulation failed");
  self.postMessage({ job, run: result, ms: performance.now() - started });
};
