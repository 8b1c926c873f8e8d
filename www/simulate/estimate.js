// The simulation's time estimate: the core's plan gives each run's work
// (crowd agent-seconds, pedestrian-mode force samples); these throughputs of
// one worker with a core to itself, measured by `make bench-web`
// (e2e/bench-simulate.mjs: work over Chromium's CPU time) on the project's
// 2-core machine, turn it into seconds. On a machine busy with other work the
// workers get less than a core and take longer; once runs finish, the
// remaining time comes from the measured pace instead.

/** Crowd agent-seconds one worker simulates per second with a core to itself (wasm in Chromium,
 * per CPU-second; README "Benchmarks", browser simulation). */
export const AGENT_SECONDS_PER_S = 230_000;
/** Pedestrian-mode force samples (Eq 6-7 and the Eq 3 step, with traffic and Welch) per CPU-second. */
export const FORCE_SAMPLES_PER_S = 30_000_000;

/** Seconds one worker needs for one run of `density` (an entry of the plan's `densities`). */
export function runSeconds(density) {
  return density.agent_seconds / AGENT_SECONDS_PER_S + density.force_samples / FORCE_SAMPLES_PER_S;
}

/** Seconds of the whole plan on `workers` workers (the work shared evenly). */
export function planSeconds(plan, workers) {
  const perRound = plan.densities.reduce((sum, d) => sum + runSeconds(d), 0);
  return (perRound * plan.runs) / Math.max(1, Math.min(workers, plan.total_runs));
}

/**
 * Seconds left: from the measured pace (elapsed per unit of work done) once a
 * run has finished, else the estimate less the time spent.
 */
export function remainingSeconds({ estimateS, elapsedS, doneWork, totalWork }) {
  if (doneWork > 0) return Math.max(0, (elapsedS * (totalWork - doneWork)) / doneWork);
  return Math.max(0, estimateS - elapsedS);
}

/** m:ss (or h:mm:ss) for a duration in seconds. */
export function clock(seconds) {
  const s = Math.round(seconds);
  const h = Math.floor(s / 3600);
  const m = Math.floor((s % 3600) / 60);
  const ss = String(s % 60).padStart(2, "0");
  return h ? `${h}:${String(m).padStart(2, "0")}:${ss}` : `${m}:${ss}`;
}
