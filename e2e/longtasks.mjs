// How the browser benchmarks (`make bench-web`) see the main thread: every long task (over 50 ms,
// PerformanceObserver "longtask", buffered from navigation start) recorded into window.__longTasks
// by an init script, and the longest of them in a stretch of the page's clock.

/** An init script (page.addInitScript): records every long task from navigation start. */
export function recordLongTasks() {
  window.__longTasks = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) window.__longTasks.push({ start: entry.startTime, duration: entry.duration });
  }).observe({ type: "longtask", buffered: true });
}

/** The longest task [ms] the page recorded that started at or after `from` (the page's
 * performance.now()), up to `to`; 0 when there was none. */
export function longestTask(page, from = 0, to = Infinity) {
  return page.evaluate(
    ([from, to]) => Math.max(0, ...window.__longTasks.filter((t) => t.start >= from && t.start <= to).map((t) => t.duration)),
    [from, to === Infinity ? Number.MAX_VALUE : to],
  );
}
