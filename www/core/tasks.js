// Ending the current main-thread task, so the page can paint and answer input between two steps
// of its work (no task over 50 ms).

/** Resumes in a new task: scheduler.yield where Chromium has it, else a zero timeout. */
export const nextTask = () => (globalThis.scheduler?.yield ? globalThis.scheduler.yield() : new Promise((resolve) => setTimeout(resolve, 0)));
