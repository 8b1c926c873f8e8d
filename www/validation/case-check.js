// A validation case (tests/cases/*.json, docs/validation.md) held against a report the core
// computed: the value at the case's path, and whether it meets the expected value within the
// tolerance. The same rules as the native runner, tests/it/cases.rs. Comparison only: the
// numbers are the core's and the case file's.

/** The values at `path` ("modes[0].results[*].mgesm.a_max_m_s2"): one, or one per `[*]` element. */
export function valuesAt(report, path) {
  let current = [report];
  for (const segment of path.split(".")) {
    const [name, ...indices] = segment.split("[");
    current = current.map((v) => {
      if (v === null || typeof v !== "object" || !(name in v)) throw new Error(`no \`${name}\` in ${path}`);
      return v[name];
    });
    for (const raw of indices) {
      const index = raw.replace(/\]$/, "");
      current = current.flatMap((v) => {
        if (!Array.isArray(v)) throw new Error(`\`${name}\` is not a list in ${path}`);
        if (index === "*") return v;
        if (!(Number(index) < v.length)) throw new Error(`no ${name}[${index}] in ${path}`);
        return [v[Number(index)]];
      });
    }
  }
  return current;
}

const numbers = (values) =>
  values.map((v) => {
    if (typeof v !== "number") throw new Error(`${JSON.stringify(v)} is not a number`);
    return v;
  });

/** Whether `values` meet `expected` (with `tolerance` for a number): {pass, reason?}. */
export function meets(values, expected, tolerance) {
  const fail = (what) => ({ pass: false, reason: what });
  if (typeof expected === "number") {
    if (!tolerance) return fail("a number needs a tolerance");
    const { relative, absolute } = tolerance;
    if ((relative === undefined) === (absolute === undefined)) return fail("tolerance: one of relative, absolute");
    const ok = numbers(values).every((x) => (relative !== undefined ? Math.abs(x / expected - 1) <= relative : Math.abs(x - expected) <= absolute));
    return ok ? { pass: true } : fail(`not ${expected} within the tolerance`);
  }
  if (typeof expected === "string" || typeof expected === "boolean") {
    return values.every((v) => v === expected) ? { pass: true } : fail(`not ${JSON.stringify(expected)}`);
  }
  const x = numbers(values);
  const [key, bound] = Object.entries(expected)[0] ?? [];
  let ok;
  if (key === "above") ok = x.every((v) => v > bound);
  else if (key === "below") ok = x.every((v) => v < bound);
  else if (key === "trend" && bound === "strictly_increasing") ok = x.every((v, i) => i === 0 || v > x[i - 1]);
  else if (key === "trend" && bound === "strictly_decreasing") ok = x.every((v, i) => i === 0 || v < x[i - 1]);
  else if (key === "largest_at") ok = bound < x.length && x.every((v) => v <= x[bound]);
  else return fail(`unknown rule ${JSON.stringify(expected)}`);
  if (ok && x.length < 2 && (key === "trend" || key === "largest_at")) return fail(`${key} needs a [*] path`);
  return ok ? { pass: true } : fail(`not ${JSON.stringify(expected)}`);
}

/** The values a case checks in `report` (divided elementwise by those at `divided_by` when given). */
export function caseValues(testCase, report) {
  const values = valuesAt(report, testCase.path);
  if (!testCase.divided_by) return values;
  const divisors = numbers(valuesAt(report, testCase.divided_by));
  if (divisors.length !== values.length) throw new Error("path and divided_by differ in length");
  return numbers(values).map((v, i) => v / divisors[i]);
}

/** A case checked against `report`: {status: "pass" | "fail", values, difference?, reason?}
 * (`difference`: value − expected, for a number with one value). */
export function checkCase(testCase, report) {
  try {
    const values = caseValues(testCase, report);
    const { pass, reason } = meets(values, testCase.expected, testCase.tolerance);
    const difference = typeof testCase.expected === "number" && values.length === 1 ? values[0] - testCase.expected : undefined;
    return { status: pass ? "pass" : "fail", values, difference, reason };
  } catch (e) {
    return { status: "fail", values: [], reason: e.message };
  }
}
