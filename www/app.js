// The calculator page: form → core input → the core (wasm) → table, verdicts,
// warnings, plots; the URL mirrors the form. Wiring only: no physics here.
// The plots (uPlot) and the export load after the first result, off its path.
import { loadCore, assessInput, chartInput } from "./core.js";
import { EXAMPLES, exampleState } from "./examples.js";
import { stateFromQuery, queryFromState, coreInput, trafficClassInput } from "./state.js";
import { writeForm, readForm, markErrors } from "./form.js";
import { inputErrors } from "./validation.js";
import { renderTable, renderWarnings, renderVerdicts, renderComfortLegend } from "./results.js";
import { formatNumber } from "./methods.js";
import { showStatus, errorText, isInternal } from "./status.js";
import { wireSimulation, readSimulationForm, writeSimulationForm, refreshSimulation, startSimulation } from "./simulate/panel.js";

const DEBOUNCE_MS = 150;
const DESIGN_CHART = { fromHz: 1, toHz: 5, points: 400 };
const $ = (id) => document.getElementById(id);
let shown = null; // { input, report, spectra, chart } of the results on screen
let valid = false; // whether the calculator's inputs are valid (the Simulate panel needs them)

function showResults(visible) {
  for (const panel of document.querySelectorAll(".results .panel:not(#simulate-panel)")) panel.classList.toggle("stale", !visible);
}

function fillSelect(select, labels, keep) {
  const previous = keep ? select.value : "";
  select.replaceChildren(...labels.map((label, i) => new Option(label, String(i))));
  select.value = previous !== "" && labels[Number(previous)] !== undefined ? previous : "0";
}

const plotsModule = () => import("./plots.js");
const exportModule = () => import("./export.js");

async function drawPlots() {
  const current = shown;
  if (!current?.spectra) return;
  const { renderPlots } = await plotsModule();
  if (shown !== current) return; // a newer input came while uPlot loaded
  renderPlots(current.spectra, current.chart, Number($("plot-mode").value || 0), Number($("chart-density").value || 0));
}

/** The spectra and the design chart, a moment after the table (they take milliseconds, not microseconds). */
function computePlots(input, generation) {
  setTimeout(() => {
    if (generation !== updates || !shown) return;
    const spectra = assessInput(input, { spectra: true });
    const chart = chartInput(input, DESIGN_CHART.fromHz, DESIGN_CHART.toHz, DESIGN_CHART.points);
    const failed = [spectra, chart].find((r) => r.error);
    if (failed) {
      showStatus("status", "invalid", errorText(failed.error));
      return;
    }
    Object.assign(shown, { spectra, chart });
    drawPlots().then(() => {
      if (generation === updates) document.body.dataset.plots = String(generation);
    });
  }, 0);
}

let updates = 0;

/** The calculator's form with the Simulate panel's settings. */
const pageState = () => ({ ...readForm(), sim: readSimulationForm() });

function update() {
  updates += 1;
  const state = pageState();
  history.replaceState(null, "", queryFromState(state));
  const input = coreInput(state);
  const report = assessInput(input);
  const byTrafficClass = report.error ? report : assessInput(trafficClassInput(input));
  if (report.error || byTrafficClass.error) {
    const internal = [report, byTrafficClass].find((r) => isInternal(r.error))?.error;
    const unplaced = markErrors(internal ? [] : inputErrors(input));
    shown = null;
    $("results-table").replaceChildren();
    $("verdicts").replaceChildren();
    showResults(false);
    const detail = unplaced.map(errorText).join("; ");
    showStatus("status", "invalid", internal ? `No results: ${errorText(internal)}` : `No results: correct the marked fields.${detail ? " " + detail : ""}`);
    document.body.dataset.state = "invalid";
    valid = false;
    refreshSimulation();
    return;
  }
  markErrors([]);
  shown = { input, report };
  showStatus("status", "ok", "");
  showResults(true);
  renderTable($("results-table"), report);
  renderWarnings($("warnings-panel"), $("warnings"), report);
  renderVerdicts($("verdicts"), byTrafficClass);
  fillSelect($("plot-mode"), report.modes.map((m) => `${m.index + 1} · ${formatNumber(m.frequency_hz)} Hz`), true);
  $("plot-mode-label").hidden = report.modes.length < 2;
  fillSelect($("chart-density"), report.modes[0].results.map((r) => `${r.traffic_class ? r.traffic_class + " · " : ""}${formatNumber(r.density_ped_m2)} ped/m²`), true);
  document.body.dataset.state = "ready";
  valid = true;
  refreshSimulation();
  computePlots(input, updates);
}

function debounced(fn, ms) {
  let timer;
  return () => {
    clearTimeout(timer);
    timer = setTimeout(fn, ms);
  };
}

function load(state) {
  writeForm(state);
  if (state.sim) writeSimulationForm(state.sim);
  update();
}

function wire() {
  const later = debounced(update, DEBOUNCE_MS);
  const form = $("inputs");
  form.addEventListener("input", later);
  form.addEventListener("change", later);
  form.addEventListener("submit", (e) => e.preventDefault());
  $("add-mode").addEventListener("click", () => {
    const state = readForm();
    state.modes.push({ ...state.modes.at(-1) });
    load(state);
  });
  $("modes").addEventListener("click", (e) => {
    const button = e.target.closest(".remove-mode");
    if (!button) return;
    const state = readForm();
    state.modes.splice(Number(button.dataset.mode), 1);
    load(state);
  });
  const examples = $("examples");
  for (const [key, { label }] of Object.entries(EXAMPLES)) examples.append(new Option(label, key));
  examples.addEventListener("change", () => {
    if (examples.value) load(exampleState(examples.value));
    examples.value = "";
  });
  $("export-csv").addEventListener("click", async () => shown && (await exportModule()).exportCsv(shown.report));
  $("export-json").addEventListener("click", async () => shown && (await exportModule()).exportJson("footbridge-report.json", shown.input, shown.report));
  $("print").addEventListener("click", () => window.print());
  $("plot-mode").addEventListener("change", drawPlots);
  $("chart-density").addEventListener("change", drawPlots);
  window.addEventListener("resize", debounced(drawPlots, 200));
  window.addEventListener("popstate", () => load(stateFromQuery(location.search)));
  wireSimulation({ state: () => (valid ? pageState() : null), onSettingsChange: later });
}

async function main() {
  try {
    await loadCore();
  } catch (e) {
    showStatus("status", "invalid", `The calculation core could not be loaded: ${e?.message ?? e}`);
    return;
  }
  const coreLoadedMs = performance.now();
  renderComfortLegend($("comfort-legend"));
  wire();
  const state = stateFromQuery(location.search);
  load(state);
  if (state.sim.autorun) startSimulation(); // ?run=1: the link starts its simulation
  // for the browser benchmark: from navigation start to the first result on screen
  window.footbridgeTimings = { coreLoadedMs, firstResultMs: performance.now() };
}

main();
