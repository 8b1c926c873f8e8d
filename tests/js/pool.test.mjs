// The Simulate panel's worker pool (www/simulate/pool.js, plain ES module): how many workers a
// machine gets and the order the jobs are taken in. Expected values by hand in the comments.
import { test } from "node:test";
import assert from "node:assert/strict";

const { poolSize, jobsOf } = await import(new URL("../../www/simulate/pool.js", import.meta.url).href);

test("one worker per logical processor less one, at least one", () => {
  // 1 → 1 (the only core), 2 → 1, 4 → 3, 8 → 7; no count or an odd one is one processor
  assert.deepEqual([1, 2, 4, 8].map((cores) => poolSize(cores)), [1, 1, 3, 7]);
  assert.equal(poolSize(0), 1);
  assert.equal(poolSize(2.5), 1);
  assert.equal(poolSize(Number.NaN), 1);
});

test("one run of every density first, longest first, then the rest longest first", () => {
  // 2 runs × densities costing 1 s (ρ 0.3) and 3 s (ρ 1.5): (1, 0), (0, 0), then (1, 1), (0, 1)
  const jobs = jobsOf({ runs: 2, densities: [0.3, 1.5] }, (rho) => (rho > 1 ? 3 : 1));
  assert.deepEqual(jobs.map((j) => [j.densityIndex, j.runIndex]), [[1, 0], [0, 0], [1, 1], [0, 1]]);
  assert.deepEqual(jobs.map((j) => j.seconds), [3, 1, 3, 1]);
});
