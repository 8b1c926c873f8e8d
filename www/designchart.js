// The design chart the page and the embedded calculator plot: the core's `chart` swept from 1 to
// 5 Hz, and the design codes' curves of the plotted mode only. Shape only: every point is the core's.
import { chartInput } from "./core.js";

/** The sweep of the design chart: natural frequency from `fromHz` to `toHz` [Hz], `points` points. */
export const DESIGN_CHART = { fromHz: 1, toHz: 5, points: 400 };

/** The core's design chart of `input` over DESIGN_CHART (a value or `{error}`). */
export const chartOf = (input) => chartInput(input, DESIGN_CHART.fromHz, DESIGN_CHART.toHz, DESIGN_CHART.points);

/** The design chart of `input` without its codes (their curves are added per plotted mode). */
export function methodsChart(input) {
  const methodsOnly = { ...input };
  delete methodsOnly.codes;
  return chartOf(methodsOnly);
}

/** Adds to `chart` (swept without codes) the design codes' curves of mode `index`, once: they cost
 * two group integrations a point (~0.5 ms in the page), so only the plotted mode's are computed,
 * from the input with that mode alone (each mode's checks are its own). An error value, or null. */
export function addCodeCurves(chart, input, index) {
  const mode = chart.modes[index];
  if (!input.codes || !mode || mode.codes) return null;
  const alone = chartOf({ ...input, bridge: { ...input.bridge, modes: [input.bridge.modes[index]] } });
  if (alone.error) return alone;
  mode.codes = alone.modes[0].codes;
  chart.warnings = [...new Set([...chart.warnings, ...alone.warnings])];
  return null;
}
