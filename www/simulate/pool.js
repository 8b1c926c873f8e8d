// The pool of module Web Workers that runs a simulation: one worker per
// logical processor less one (navigator.hardwareConcurrency − 1, at least 1), each taking
// the next (density, run) job as soon as it is free. Each run's random stream
// depends only on (seed, density index, run index), so the results do not
// depend on how many workers there are or which one ran what. Cancel
// terminates every worker at once; runs already handed back are kept by the caller.
import { errorValue } from "../core/status.js";

/** Workers for `cores` logical processors (navigator.hardwareConcurrency): one per processor less
 * one, so the main thread has a core to draw and fold the results on; at least one. Two workers on
 * two cores would run the panel about twice as fast but stretch the main thread's tasks past
 * 50 ms while the runs come back (docs/benchmarks.md, "The Simulate panel with two workers, and
 * the native floor"). */
export function poolSize(cores = Number(navigator.hardwareConcurrency) || 1) {
  return Math.max(1, (Math.floor(cores) || 1) - 1);
}

/**
 * The jobs of a plan in the order the pool takes them: first one run of every
 * density (so every density shows early), then the rest longest first (so the
 * last jobs are short and the workers finish together). `cost(density)` is a
 * run's expected seconds. The order changes no result, only the wait.
 */
export function jobsOf(plan, cost) {
  const jobs = [];
  for (let r = 0; r < plan.runs; r += 1) {
    for (let d = 0; d < plan.densities.length; d += 1) jobs.push({ densityIndex: d, runIndex: r, seconds: cost(plan.densities[d]) });
  }
  const longestFirst = (a, b) => b.seconds - a.seconds || a.runIndex - b.runIndex || a.densityIndex - b.densityIndex;
  const first = jobs.filter((j) => j.runIndex === 0).sort(longestFirst);
  return [...first, ...jobs.filter((j) => j.runIndex > 0).sort(longestFirst)];
}

/**
 * Runs `jobs` of `input` on `size` workers. `onRun({ job, run, ms })` hears each
 * finished run (or its error value) in the order they finish; the promise
 * resolves with "done" or "cancelled" once no job is left running.
 */
export function runPool(input, jobs, { size = poolSize(), onRun }) {
  const workers = [];
  let next = 0;
  let busy = 0;
  let settle;
  const finished = new Promise((resolve) => (settle = resolve));
  const stopAll = (outcome) => {
    for (const worker of workers) worker.terminate();
    workers.length = 0;
    settle(outcome);
  };
  const feed = (worker) => {
    if (next >= jobs.length) {
      if (busy === 0) stopAll("done");
      return;
    }
    const job = next;
    next += 1;
    busy += 1;
    const { densityIndex, runIndex } = jobs[job];
    jobs[job].startedAt = performance.now(); // for the time left: how long it has been running
    worker.postMessage({ job, input, densityIndex, runIndex });
  };
  const count = Math.min(size, jobs.length);
  for (let i = 0; i < count; i += 1) {
    const worker = new Worker(new URL("./worker.js", import.meta.url), { type: "module", name: `simulation-${i}` });
    worker.onmessage = ({ data }) => {
      busy -= 1;
      onRun({ ...data, ...jobs[data.job] });
      if (workers.length) feed(worker);
    };
    worker.onerror = (event) => {
      event.preventDefault();
      busy -= 1;
      onRun({ job: -1, run: errorValue("io", "(worker)", event.message || "a simulation worker failed to start"), ms: 0 });
      stopAll("failed");
    };
    workers.push(worker);
  }
  if (count === 0) settle("done");
  for (const worker of [...workers]) feed(worker);
  return {
    finished,
    cancel: () => stopAll("cancelled"),
    get workers() {
      return count;
    },
  };
}
