// The methods the report carries, how the page names them, and where in a
// density result their numbers are (`comfort` null: the core gives no class). Shared by the table, the plots and the export.
// Also how the page names and colours the comfort classes; the classes and their limits are the core's.
import { referenceClasses } from "../core/core.js";

export const METHODS = [
  { key: "hivoss_sdof", label: "HiVOSS SDOF", short: "SDOF (ψ)", color: "#1f5fa8",
    value: (r) => r.hivoss_sdof.a_max_m_s2, comfort: (r) => r.hivoss_sdof.comfort_class, chart: "hivoss_sdof_m_s2" },
  { key: "hivoss_sdof_without_psi", label: "HiVOSS SDOF without ψ (Eq 23 as printed)", short: "SDOF no ψ", color: "#7aa6d6",
    value: (r) => r.hivoss_sdof.a_max_without_psi_m_s2, comfort: null, chart: "hivoss_sdof_without_psi_m_s2", dash: [6, 4] },
  { key: "hivoss_rs", label: "HiVOSS response spectra", short: "HiVOSS RS", color: "#c0392b",
    value: (r) => r.hivoss_rs.a_max_m_s2, comfort: (r) => r.hivoss_rs.comfort_class, chart: "hivoss_rs_m_s2" },
  { key: "gesm", label: "GESM", short: "GESM", color: "#e67e22",
    value: (r) => r.gesm.a_max_m_s2, comfort: (r) => r.gesm.comfort_class, chart: "gesm_m_s2" },
  { key: "mgesm", label: "M-GESM", short: "M-GESM", color: "#1e8449",
    value: (r) => r.mgesm.a_max_m_s2, comfort: (r) => r.mgesm.comfort_class, chart: "mgesm_m_s2" },
];

/** Whether the report has `method` for a density result (GESM, M-GESM and the HiVOSS response
 * spectra are absent for a lateral mode). */
export const hasMethod = (method, result) => result[method.key === "hivoss_sdof_without_psi" ? "hivoss_sdof" : method.key] !== undefined;

/** A method's value, or undefined where the report has none. */
export const methodValue = (method, result) => (hasMethod(method, result) ? method.value(result) : undefined);

/** Whether a report's mode is lateral (the core writes `direction` for lateral modes only). */
export const isLateral = (mode) => mode.direction === "lateral";

/** Which methods a core warning is about, from the warning's prefix. */
export function methodsWarned(warning) {
  if (warning.startsWith("HiVOSS SDOF")) return ["hivoss_sdof", "hivoss_sdof_without_psi"];
  if (warning.startsWith("HiVOSS response spectra")) return ["hivoss_rs"];
  if (warning.startsWith("M-GESM")) return ["mgesm"];
  if (warning.startsWith("Peak factor")) return ["gesm", "mgesm"];
  return [];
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
