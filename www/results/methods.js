// The methods the report carries (its `methods` list: names, columns, sources, from the core) as
// the page's columns, with the page's colours. Shared by the table, the plots and the export.
// Also how the page names and colours the comfort classes; the classes and their limits are the core's.
import { referenceClasses } from "../core/core.js";

/** The page's colours of the methods' columns, by column id; a column the page has not seen
 * takes the next colour of `SPARE_COLORS`. Presentation only: what a column is comes from the core. */
const COLORS = {
  hivoss_sdof: "#1f5fa8", hivoss_sdof_without_psi: "#7aa6d6", hivoss_rs: "#c0392b", gesm: "#e67e22", mgesm: "#1e8449",
};
const SPARE_COLORS = ["#8e44ad", "#16a085", "#7f8c8d", "#d35400", "#2c3e50"];

/** The report's method list (`report.methods`) of the methods that give an acceleration, as the
 * page's columns: one per column of each vertical method, in the report's order. A column's `key`
 * is its method's key for its first column (`mgesm`) and its curve's stem for the others
 * (`hivoss_sdof_without_psi`); `method` is its method's key (the field of a density result);
 * `value(r)` its number and `comfort(r)` its class (null: the core gives none). */
export function methodColumns(methods) {
  let spare = 0;
  return methods
    .filter((m) => m.direction === "vertical")
    .flatMap((m) =>
      m.columns.map((c, i) => {
        const key = i === 0 ? m.key : c.curve.replace(/_m_s2$/, "");
        return {
          key, method: m.key, label: c.label, short: c.short, source: m.source, unit: c.unit, chart: c.curve,
          color: COLORS[key] ?? SPARE_COLORS[spare++ % SPARE_COLORS.length],
          dash: i === 0 ? undefined : [6, 4],
          value: (r) => r[m.key][c.field],
          comfort: c.comfort ? (r) => r[m.key].comfort_class : null,
        };
      }),
    );
}

/** The columns of the last report shown (`useMethods`): every table, plot and export reads them. */
export let METHODS = [];
/** The last report's method list as the core gave it (what a calc sheet of an invalid input cites). */
export let METHOD_LIST = [];

/** Makes `report.methods` the page's methods (called with every report before it is shown). */
export function useMethods(report) {
  if (!report?.methods) return;
  METHOD_LIST = report.methods;
  METHODS = methodColumns(report.methods);
}

/** Whether the report has `method` for a density result (GESM, M-GESM and the HiVOSS response
 * spectra are absent for a lateral mode). */
export const hasMethod = (method, result) => result[method.method] !== undefined;

/** A method's value, or undefined where the report has none. */
export const methodValue = (method, result) => (hasMethod(method, result) ? method.value(result) : undefined);

/** Whether a report's mode is lateral (the core writes `direction` for lateral modes only). */
export const isLateral = (mode) => mode.direction === "lateral";

/** The columns a core warning is about: those of the methods it names (`warning.methods`). */
export function methodsWarned(warning) {
  const methods = warning.methods ?? [];
  return METHODS.filter((m) => methods.includes(m.method)).map((m) => m.key);
}

export const COMFORT_NAMES = { CL1: "maximum comfort", CL2: "medium comfort", CL3: "minimum comfort", CL4: "unacceptable" };
/** The shorter names of the legend under the table. */
export const COMFORT_LEGEND_NAMES = { CL1: "max. comfort", CL2: "medium", CL3: "minimum", CL4: "unacceptable" };
const COMFORT_FILLS = {
  CL1: "rgba(39, 174, 96, 0.10)", CL2: "rgba(241, 196, 15, 0.13)", CL3: "rgba(230, 126, 34, 0.12)", CL4: "rgba(192, 57, 43, 0.10)",
};

/** The HiVOSS comfort classes, best first, as bands [from, to] of a_max [m/s²] (the core's limits;
 * the last one open above), with the plots' background fill; `lateral`: the lateral classes' limits. */
export function comfortBands(lateral = false) {
  let from = 0;
  const classes = referenceClasses();
  return (lateral ? classes.lateral_comfort_classes : classes.comfort_classes).map(({ name, upper_m_s2 }) => {
    const band = { cl: name, from, to: upper_m_s2 ?? Infinity, fill: COMFORT_FILLS[name] };
    from = band.to;
    return band;
  });
}

/** A comfort class's rank in the core's order: 0 for the best. */
export const comfortRank = (cl) => referenceClasses().comfort_classes.findIndex((c) => c.name === cl);

/** A class's number in a label (a limit, a density): at least one decimal, as HiVOSS writes them (1.0, 0.5). */
export const classNumber = (x) => (Number.isInteger(x) ? x.toFixed(1) : String(x));

/** A number for display: four significant digits. */
export function formatNumber(x) {
  if (!Number.isFinite(x)) return "–";
  if (x === 0) return "0";
  const abs = Math.abs(x);
  if (abs >= 1e-3 && abs < 1e6) return String(Number(x.toPrecision(4)));
  return x.toExponential(3);
}
