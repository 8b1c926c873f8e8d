// The Remedies panel's results as the core reports them: the target, the damping each method
// requires (per mode and density, and the codes' where they have one), each damper's parameters,
// a_max without and with it per method and density, its stroke, and the pedestrians' mass (ΔM, the
// loaded frequency, whether included, and HiVOSS's 5 % rule). Generic: every method result that
// carries `required_damping_ratio` / `required_damping_reason` or `with_tmd` gets its columns, so
// a method the core adds them to appears here unchanged. Shape only: every number is the core's.
import { METHODS, formatNumber, isLateral } from "./methods.js";
import { CODE_NAMES } from "./codes.js";
import { el, comfortBadge, densityLabel, headedTable, numberCell } from "./results.js";

const LABELS = Object.fromEntries(METHODS.map((m) => [m.key, m.label]));
const labelOf = (key) => LABELS[key] ?? CODE_NAMES[key] ?? key;
export const isObject = (v) => v !== null && typeof v === "object" && !Array.isArray(v);
export const hasRequired = (v) => isObject(v) && ("required_damping_ratio" in v || "required_damping_reason" in v);
export const hasWithTmd = (v) => isObject(v) && isObject(v.with_tmd);

/** The keys of a report's density results (`results`) or codes (`codes`) for which `has` holds
 * somewhere, in the report's order. */
export function keysWhere(report, has, part) {
  const keys = new Set();
  for (const mode of report.modes) {
    const objects = part === "codes" ? [mode.codes ?? {}] : mode.results;
    for (const o of objects) for (const [key, value] of Object.entries(o)) if (has(value)) keys.add(key);
  }
  return [...keys];
}

/** A cell with a ratio as % (data-value the ratio itself) or, where the core has none, its reason. */
function dampingCell(row, key, result) {
  if (result?.required_damping_ratio !== undefined) {
    const cell = numberCell(row, key, result.required_damping_ratio);
    cell.querySelector(".value").textContent = `${formatNumber(result.required_damping_ratio * 100)} %`;
    return cell;
  }
  const cell = row.insertCell();
  cell.dataset.key = key;
  if (result?.required_damping_reason) {
    cell.className = "reason";
    cell.dataset.reason = result.required_damping_reason;
    cell.textContent = result.required_damping_reason;
  } else cell.textContent = "–";
  return cell;
}

function modeCell(row, mode, first) {
  const cell = row.insertCell();
  if (first) cell.append(el("strong", "", `${mode.index + 1}`), el("span", "mode-info", ` ${formatNumber(mode.frequency_hz)} Hz`));
}

/** Rows per vertical mode and density of `modes`; `fill(row, mode, result)` adds the cells. */
function densityRows(body, modes, fill) {
  for (const mode of modes) {
    mode.results.forEach((result, i) => {
      const row = body.insertRow();
      Object.assign(row.dataset, { mode: mode.index, density: result.density_ped_m2 });
      modeCell(row, mode, i === 0);
      row.insertCell().textContent = densityLabel(result);
      fill(row, mode, result);
    });
  }
}

const vertical = (report) => report.modes.filter((m) => !isLateral(m));

function requiredDampingTable(report) {
  const methods = keysWhere(report, hasRequired, "results");
  const { node, body } = headedTable("results-table remedies-table", "Damping ratio required to meet the target, per method (bare mode; the mode's damper beside it below)", [
    { label: "Mode" }, { label: "ρ [ped/m²]" }, { label: "ξ given" }, ...methods.map((key) => ({ label: labelOf(key) })),
  ]);
  node.id = "required-damping-table";
  densityRows(body, vertical(report), (row, mode, result) => {
    const given = numberCell(row, "damping_ratio", mode.damping_ratio);
    given.querySelector(".value").textContent = `${formatNumber(mode.damping_ratio * 100)} %`;
    for (const key of methods) dampingCell(row, key, result[key]);
  });
  return node;
}

/** The codes' required damping, a row per mode and code that has it. */
function codeDampingTable(report) {
  const codes = keysWhere(report, hasRequired, "codes");
  if (codes.length === 0) return null;
  const { node, body } = headedTable("results-table remedies-table", "Design codes: damping ratio required for the case the code requires", [
    { label: "Mode" }, { label: "Code" }, { label: "ξ required" },
  ]);
  for (const mode of report.modes) {
    for (const code of codes.filter((c) => hasRequired(mode.codes?.[c]))) {
      const row = body.insertRow();
      Object.assign(row.dataset, { mode: mode.index, code });
      row.insertCell().textContent = String(mode.index + 1);
      row.insertCell().textContent = `${labelOf(code)}${mode.codes[code].class ? ` class ${mode.codes[code].class}` : ""}`;
      dampingCell(row, "required", mode.codes[code]);
    }
  }
  return node;
}

const DAMPER_COLUMNS = [
  ["tuning", "Tuning"], ["mass_kg", "m_T [kg]"], ["position_m", "x_T [m]"], ["effective_mass_ratio", "μ = m_T·φ²/M"],
  ["frequency_hz", "f_T [Hz]"], ["frequency_ratio", "f_T/f"], ["damping_ratio", "ζ (of f_T)"], ["stiffness_n_m", "k_T [N/m]"],
  ["dashpot_n_s_m", "c_T [N·s/m]"], ["peak_transfer_m_s2_per_n", "max |H_a| [(m/s²)/N]"],
];

function damperTable(modes) {
  const { node, body } = headedTable("results-table remedies-table", "The dampers as the core designed them", [{ label: "Mode" }, ...DAMPER_COLUMNS.map(([, label]) => ({ label }))]);
  node.id = "damper-table";
  for (const mode of modes) {
    const row = body.insertRow();
    row.dataset.mode = mode.index;
    row.insertCell().textContent = String(mode.index + 1);
    for (const [key] of DAMPER_COLUMNS) {
      if (typeof mode.tmd[key] === "number") numberCell(row, key, mode.tmd[key]);
      else Object.assign(row.insertCell(), { textContent: mode.tmd[key] ?? "–" }).dataset.key = key;
    }
  }
  return node;
}

/** a_max (and its class) of a method result or its `with_tmd`. */
function amaxCell(row, key, value) {
  const cell = numberCell(row, key, value?.a_max_m_s2);
  const cl = value?.comfort_class;
  if (cl) cell.append(comfortBadge(cl));
  return cell;
}

const mm = (row, key, metres) => {
  const cell = numberCell(row, key, metres);
  if (metres !== undefined) cell.querySelector(".value").textContent = formatNumber(metres * 1000);
};

function withTmdTable(report, modes) {
  const methods = keysWhere({ modes }, hasWithTmd, "results");
  const equivalent = methods.filter((k) => modes.some((m) => m.results.some((r) => r[k]?.with_tmd?.equivalent_damping_ratio !== undefined)));
  const { node, body } = headedTable("results-table remedies-table", "a_max [m/s²] without → with the damper, and its stroke", [
    { label: "Mode" }, { label: "ρ [ped/m²]" },
    ...methods.flatMap((k) => [{ label: `${labelOf(k)} without` }, { label: `with` },
      ...(equivalent.includes(k) ? [{ label: "ξ_eq", title: "the equivalent damping ratio of structure and damper, 1/(2M·max|H_a|)" }] : [])]),
    { label: "stroke rms [mm]", title: "the damper's displacement relative to the deck" }, { label: "stroke peak [mm]" },
  ]);
  node.id = "with-tmd-table";
  densityRows(body, modes, (row, mode, result) => {
    for (const k of methods) {
      amaxCell(row, `${k}.without`, result[k]);
      amaxCell(row, `${k}.with`, result[k]?.with_tmd);
      if (equivalent.includes(k)) numberCell(row, `${k}.equivalent_damping_ratio`, result[k]?.with_tmd?.equivalent_damping_ratio);
    }
    mm(row, "stroke_rms", result.tmd_stroke?.rms_m);
    mm(row, "stroke_peak", result.tmd_stroke?.peak_m);
  });
  return node;
}

/** A code's a_max without the damper: the largest of its cases' and loads' a_max. */
function codeAmax(check) {
  const parts = [...(check.cases ?? []), ...Object.values(check).filter((v) => isObject(v) && v !== check.with_tmd)];
  const values = parts.map((p) => p.a_max_m_s2).filter((v) => typeof v === "number");
  return values.length ? Math.max(...values) : undefined;
}

function codeWithTmdTable(modes) {
  const codes = keysWhere({ modes }, hasWithTmd, "codes");
  if (codes.length === 0) return null;
  const { node, body } = headedTable("results-table remedies-table", "Design codes without → with the damper (the governing case's a_max)", [
    { label: "Mode" }, { label: "Code" }, { label: "a_max without [m/s²]" }, { label: "with [m/s²]" }, { label: "ξ_eq" }, { label: "Comfort with" },
  ]);
  for (const mode of modes) {
    for (const code of codes.filter((c) => hasWithTmd(mode.codes?.[c]))) {
      const check = mode.codes[code];
      const row = body.insertRow();
      Object.assign(row.dataset, { mode: mode.index, code });
      row.insertCell().textContent = String(mode.index + 1);
      row.insertCell().textContent = `${labelOf(code)}${check.class ? ` class ${check.class}` : ""}`;
      numberCell(row, "without", codeAmax(check));
      numberCell(row, "with", check.with_tmd.a_max_m_s2);
      numberCell(row, "equivalent_damping_ratio", check.with_tmd.equivalent_damping_ratio);
      Object.assign(row.insertCell(), { textContent: check.with_tmd.comfort ?? check.with_tmd.comfort_class ?? "–" }).dataset.key = "comfort";
    }
  }
  return node;
}

/** The pedestrians' mass per mode and density: ΔM and the loaded frequency from `probe` (the input
 * with `pedestrian_mass: "auto"`, whose inclusion is HiVOSS's 5 % rule), whether `report` used it. */
function pedestrianMassTable(report, probe) {
  const { node, body } = headedTable("results-table remedies-table", "The pedestrians' mass", [
    { label: "Mode" }, { label: "ρ [ped/m²]" }, { label: "ΔM [kg]", title: "the crowd's modal mass ρ·B·m_p·∫φ²dx" },
    { label: "f loaded [Hz]", title: "f·√(M/(M + ΔM))" }, { label: "HiVOSS 5 % rule", title: "ΔM above 5 % of M: HiVOSS includes the pedestrians' mass" }, { label: "Used here" },
  ]);
  node.id = "pedestrian-mass-table";
  densityRows(body, vertical(probe), (row, mode, p) => {
    const used = report.modes[mode.index].results.find((r) => r.density_ped_m2 === p.density_ped_m2);
    numberCell(row, "pedestrian_modal_mass_kg", p.pedestrian_modal_mass_kg);
    numberCell(row, "loaded_frequency_hz", p.loaded_frequency_hz);
    const rule = row.insertCell();
    Object.assign(rule.dataset, { key: "hivoss_rule", value: String(Boolean(p.pedestrian_mass_included)) });
    rule.textContent = p.pedestrian_mass_included ? "would include it" : "would not";
    const here = row.insertCell();
    Object.assign(here.dataset, { key: "pedestrian_mass_included", value: String(Boolean(used?.pedestrian_mass_included)) });
    here.textContent = used?.pedestrian_mass_included ? "included" : "excluded";
  });
  return node;
}

const scroll = (table) => {
  const wrap = el("div", "table-scroll");
  wrap.append(table);
  return wrap;
};

/** The panel's results for `report` (and the pedestrian-mass `probe` report, or its error value). */
export function renderRemedies(report, probe) {
  const $ = (id) => document.getElementById(id);
  const target = report.target;
  $("target-note").textContent = target
    ? `Target: a_max ≤ ${formatNumber(target.a_limit_m_s2)} m/s²${target.comfort_class ? ` (HiVOSS ${target.comfort_class})` : ""}.`
    : "No target: choose one to see the damping each method requires.";
  $("required-damping").replaceChildren(...(target ? [requiredDampingTable(report), codeDampingTable(report)] : []).filter(Boolean).map(scroll));
  const damped = report.modes.filter((m) => m.tmd);
  $("damper-results").replaceChildren(...(damped.length ? [damperTable(damped), withTmdTable(report, damped), codeWithTmdTable(damped)] : []).filter(Boolean).map(scroll));
  $("pedestrian-mass").replaceChildren(probe.error ? el("p", "muted", `The pedestrians' mass: ${probe.error.message}`) : scroll(pedestrianMassTable(report, probe)));
  fillPlotChoices(report, damped);
}

/** The psd plot's mode (those with a damper) and density choices, keeping what was chosen. */
function fillPlotChoices(report, damped) {
  const $ = (id) => document.getElementById(id);
  $("tmd-plot").hidden = damped.length === 0;
  const keep = (select, options) => {
    const previous = select.value;
    select.replaceChildren(...options);
    if ([...select.options].some((o) => o.value === previous)) select.value = previous;
  };
  keep($("tmd-plot-mode"), damped.map((m) => new Option(`${m.index + 1} · ${formatNumber(m.frequency_hz)} Hz`, String(m.index))));
  const mode = report.modes[Number($("tmd-plot-mode").value)] ?? damped[0];
  keep($("tmd-plot-density"), (mode?.results ?? []).map((r, i) => new Option(`${densityLabel(r)} ped/m²`, String(i))));
}

/** The UK NA a_limit the core computed (the first mode that has one), or undefined. */
export const ukNaLimitOf = (report) => report.modes.map((m) => m.codes?.uk_na?.a_limit_m_s2).find((v) => v !== undefined);

/** Empties the panel's results (the input is invalid: no report to show). */
export function clearRemedies() {
  for (const id of ["required-damping", "damper-results", "pedestrian-mass"]) document.getElementById(id).replaceChildren();
  document.getElementById("tmd-plot").hidden = true;
}
