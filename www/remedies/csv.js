// The remedies' CSV columns ([name, value of (mode, result)]), for a report that has them: the
// target, each method's required damping (ratio or reason) and its `with_tmd` fields, the
// damper's stroke and parameters, the pedestrians' mass, and the codes' required damping and
// `with_tmd` (repeated on the mode's rows). Generic over the methods and fields the core reports.
import { hasRequired, hasWithTmd, isObject, keysWhere } from "./fields.js";

/** Every key of the objects `of(mode, result)` across the report, in the report's order. */
function fieldsOf(report, of) {
  const keys = new Set();
  for (const mode of report.modes) for (const r of mode.results) for (const key of Object.keys(of(mode, r) ?? {})) keys.add(key);
  return [...keys];
}

const blank = (value) => value ?? "";

/** `[name, value]` columns of an object's fields under `prefix`, an object field's own fields
 * flattened into `prefix_field_subfield` (a verdict's result and reason). */
function flatColumns(prefix, fields, objectOf) {
  return fields.flatMap(([field, sub]) =>
    sub ? sub.map((s) => [`${prefix}_${field}_${s}`, (m, r) => blank(objectOf(m, r)?.[field]?.[s])]) : [[`${prefix}_${field}`, (m, r) => blank(objectOf(m, r)?.[field])]],
  );
}

/** The fields of the objects `of(mode, result)` over the report: [field, sub-fields or null]. */
function shapeOf(report, of) {
  const shape = new Map();
  for (const mode of report.modes) {
    for (const r of mode.results) {
      for (const [field, value] of Object.entries(of(mode, r) ?? {})) {
        const sub = isObject(value) ? Object.keys(value) : null;
        shape.set(field, sub ? [...new Set([...(shape.get(field) ?? []), ...sub])] : shape.get(field) ?? null);
      }
    }
  }
  return [...shape.entries()];
}

export function remediesCsvColumns(report) {
  const columns = [];
  // the target's fields as the report has them (a_limit_m_s2, lateral_a_limit_m_s2, comfort_class)
  for (const field of Object.keys(report.target ?? {})) columns.push([`target_${field}`, () => blank(report.target[field])]);
  for (const k of keysWhere(report, hasRequired, "results")) {
    columns.push([`${k}_required_damping_ratio`, (m, r) => blank(r[k]?.required_damping_ratio)], [`${k}_required_damping_reason`, (m, r) => blank(r[k]?.required_damping_reason)]);
  }
  for (const k of keysWhere(report, hasWithTmd, "results")) columns.push(...flatColumns(`${k}_with_tmd`, shapeOf(report, (m, r) => r[k]?.with_tmd), (m, r) => r[k]?.with_tmd));
  for (const field of fieldsOf(report, (m, r) => r.tmd_stroke)) columns.push([`tmd_stroke_${field}`, (m, r) => blank(r.tmd_stroke?.[field])]);
  for (const field of fieldsOf(report, (m) => m.tmd)) columns.push([`tmd_${field}`, (m) => blank(m.tmd?.[field])]);
  for (const field of ["pedestrian_modal_mass_kg", "loaded_frequency_hz", "pedestrian_mass_included"]) {
    if (report.modes.some((m) => m.results.some((r) => field in r))) columns.push([field, (m, r) => blank(r[field])]);
  }
  for (const code of keysWhere(report, hasRequired, "codes")) {
    columns.push([`${code}_required_damping_ratio`, (m) => blank(m.codes?.[code]?.required_damping_ratio)], [`${code}_required_damping_reason`, (m) => blank(m.codes?.[code]?.required_damping_reason)]);
  }
  for (const code of keysWhere(report, hasWithTmd, "codes")) columns.push(...flatColumns(`${code}_with_tmd`, shapeOf(report, (m) => m.codes?.[code]?.with_tmd), (m) => m.codes?.[code]?.with_tmd));
  return columns;
}
