// The validation page: every case of tests/cases/ (the site's cases/, listed by cases/index.json),
// each computed live by the page's core (core.js assessInput) and held to its published or hand
// value (case-check.js); cases that need the Monte Carlo are listed as checked by the native test
// suite. For the e2e: each row's data-case and data-status, body data-state "ready" when all ran.
import { loadCore, assessInput, coreVersion } from "../core/core.js";
import { checkCase } from "./case-check.js";
import { el } from "../results/results.js";

const $ = (id) => document.getElementById(id);

/** The order of the page's tables: the paper first, then the guidelines, the remedies, the Monte
 * Carlo; a group not named here comes after these. */
const GROUP_ORDER = [
  "Table 4 (M-GESM)", "Paper trends (Section 4)", "Design check value", "HiVOSS SDOF (Eq 22-23)", "GESM (Eq 9-14)",
  "Sétra 2006 (annex example)", "UK NA (NA.2.44)", "Lateral modes", "Remedies", "Monte Carlo (time domain)",
];
const groupRank = (name) => (GROUP_ORDER.includes(name) ? GROUP_ORDER.indexOf(name) : GROUP_ORDER.length);

async function fetchJson(url) {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  return response.json();
}

/** A number as the case file would write it: up to 7 significant digits. */
function shown(x) {
  if (typeof x !== "number") return String(x);
  if (x === 0 || (Math.abs(x) >= 1e-3 && Math.abs(x) < 1e7)) return String(Number(x.toPrecision(7)));
  return x.toExponential(5);
}

/** A difference or a tolerance: three significant digits ("1e-6", "+2.92e-7"). */
function brief(x) {
  if (x === 0) return "0";
  return Math.abs(x) >= 1e-3 && Math.abs(x) < 1e7 ? String(Number(x.toPrecision(3))) : Number(x.toPrecision(3)).toExponential();
}

/** What a case expects, in words: a number, a word, or a rule on the values. */
function expectedText(testCase) {
  const { expected, unit } = testCase;
  const withUnit = (text) => (unit ? `${text} ${unit}` : text);
  if (typeof expected === "number") return withUnit(shown(expected));
  if (typeof expected !== "object") return String(expected);
  const [key, bound] = Object.entries(expected)[0];
  const ratio = testCase.divided_by ? "ratio " : "";
  if (key === "trend") return bound.replace("_", " ");
  if (key === "largest_at") return `largest at index ${bound}`;
  return `${ratio}${key} ${bound}`;
}

function toleranceText(testCase) {
  if (testCase.checked_by === "native") return testCase.criterion ?? "";
  const t = testCase.tolerance;
  if (!t) return typeof testCase.expected === "object" ? "—" : "exact";
  return t.relative !== undefined ? `relative ${brief(t.relative)}` : `absolute ${brief(t.absolute)}`;
}

function statusCell(row, status, reason) {
  const cell = row.insertCell();
  const words = { pass: "PASS", fail: "FAIL", native: "native test suite" };
  cell.append(el("span", `status-word ${status}`, words[status]));
  if (reason) cell.append(el("span", "case-reason", reason));
}

/** One case's row: computed live unless the native suite checks it. */
function caseRow(body, testCase) {
  const row = body.insertRow();
  row.dataset.case = testCase.id;
  const title = row.insertCell();
  title.append(el("span", "", testCase.title), el("span", "case-id", testCase.id));
  const source = row.insertCell();
  source.className = "case-source";
  source.append(el("span", "", testCase.source), el("span", "case-test", testCase.test));
  row.insertCell().textContent = expectedText(testCase);
  const computed = row.insertCell();
  computed.className = "num";
  const difference = row.insertCell();
  difference.className = "num";
  row.insertCell().textContent = toleranceText(testCase);
  if (testCase.checked_by === "native") {
    computed.textContent = "not in the page's core";
    difference.textContent = "—";
    row.dataset.status = "native";
    statusCell(row, "native", "");
    return "native";
  }
  const report = assessInput(testCase.input);
  const result = report.error ? { status: "fail", values: [], reason: `${report.error.field}: ${report.error.message}` } : checkCase(testCase, report);
  computed.textContent = result.values.map(shown).join(", ");
  if (result.values.length === 1) computed.dataset.value = String(result.values[0]);
  const sign = (x) => `${x > 0 ? "+" : ""}${brief(x)}`;
  const percent = result.difference !== undefined && testCase.expected !== 0 ? ` (${sign((100 * result.difference) / testCase.expected)} %)` : "";
  difference.textContent = result.difference === undefined ? "—" : `${sign(result.difference)}${percent}`;
  row.dataset.status = result.status;
  statusCell(row, result.status, result.reason);
  return result.status;
}

function groupTable(name, cases, counts) {
  const section = el("section", "panel");
  section.append(el("h2", "", name));
  const wrap = el("div", "table-wrap");
  const table = el("table", "cases");
  const head = table.createTHead().insertRow();
  for (const text of ["Case", "Source and test", "Expected", "Computed here", "Difference", "Tolerance", "Result"]) head.append(el("th", "", text));
  const body = table.createTBody();
  for (const testCase of cases) counts[caseRow(body, testCase)] += 1;
  wrap.append(table);
  section.append(wrap);
  return section;
}

async function main() {
  try {
    await loadCore();
    $("validation-version").textContent = `footbridge-crowd ${coreVersion()}.`;
    const { cases: files } = await fetchJson("cases/index.json");
    const cases = await Promise.all(files.map((file) => fetchJson(`cases/${file}`)));
    const groups = new Map();
    // within a group the cases computed here first, those of the native suite after
    const ordered = [...cases].sort((a, b) => groupRank(a.group) - groupRank(b.group) || (a.checked_by === "native") - (b.checked_by === "native"));
    for (const testCase of ordered) groups.set(testCase.group, [...(groups.get(testCase.group) ?? []), testCase]);
    const counts = { pass: 0, fail: 0, native: 0 };
    $("validation-groups").replaceChildren(...[...groups].map(([name, list]) => groupTable(name, list, counts)));
    $("validation-summary").textContent =
      `${cases.length} cases: ${counts.pass} pass and ${counts.fail} fail, computed in this browser; ` +
      `${counts.native} checked by the native test suite.`;
    Object.assign(document.body.dataset, { state: "ready", cases: String(cases.length), pass: String(counts.pass), fail: String(counts.fail) });
  } catch (e) {
    $("validation-summary").textContent = `The cases could not be run: ${e?.message ?? e}`;
    document.body.dataset.state = "error";
  }
}

main();
