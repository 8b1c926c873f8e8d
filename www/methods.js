// The methods the report carries, how the page names them, and where in a
// density result their numbers are (`comfort` null: the core gives no class). Shared by the table, the plots and the export.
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

/** Which methods a core warning is about, from the warning's prefix. */
export function methodsWarned(warning) {
  if (warning.startsWith("HiVOSS SDOF")) return ["hivoss_sdof", "hivoss_sdof_without_psi"];
  if (warning.startsWith("HiVOSS response spectra")) return ["hivoss_rs"];
  if (warning.startsWith("M-GESM")) return ["mgesm"];
  if (warning.startsWith("Peak factor")) return ["gesm", "mgesm"];
  return [];
}

export const COMFORT_NAMES = { CL1: "maximum comfort", CL2: "medium comfort", CL3: "minimum comfort", CL4: "unacceptable" };

/** The HiVOSS comfort-class bands, for the plots' backgrounds [m/s²] (HiVOSS's limits, as in the core). */
export const COMFORT_BANDS = [
  { cl: "CL1", from: 0, to: 0.5, fill: "rgba(39, 174, 96, 0.10)" },
  { cl: "CL2", from: 0.5, to: 1.0, fill: "rgba(241, 196, 15, 0.13)" },
  { cl: "CL3", from: 1.0, to: 2.5, fill: "rgba(230, 126, 34, 0.12)" },
  { cl: "CL4", from: 2.5, to: Infinity, fill: "rgba(192, 57, 43, 0.10)" },
];

/** A number for display: four significant digits. */
export function formatNumber(x) {
  if (!Number.isFinite(x)) return "–";
  if (x === 0) return "0";
  const abs = Math.abs(x);
  if (abs >= 1e-3 && abs < 1e6) return String(Number(x.toPrecision(4)));
  return x.toExponential(3);
}
