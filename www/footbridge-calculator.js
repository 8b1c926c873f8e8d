// <footbridge-calculator>: the calculator as a custom element for other pages (documentation
// sites), in a shadow root so no page style reaches in and none of its own leaks out. Its
// attributes are the URL's parameters (embed/attributes.js → the page's stateFromQuery), `view`
// chooses what it shows; it renders with the page's own modules and the page's wasm core, loaded
// once for every element of the page and found beside this module (import.meta.url), so the
// element works from any path. Wiring only: every number is the core's.
import { loadCore, assessInput } from "./core/core.js";
import { stateFromQuery, coreInput, trafficClassInput } from "./state/state.js";
import { renderTable, renderWarnings, renderVerdicts, renderComfortLegend } from "./results/results.js";
import { useMethods } from "./results/methods.js";
import { renderCodes } from "./codes/codes.js";
import { renderLateral } from "./results/lateral.js";
import { errorsOf } from "./form/validation.js";
import { errorText, isInternal } from "./core/status.js";
import { addCodeCurves, methodsChart } from "./plots/designchart.js";
import { OBSERVED_ATTRIBUTES, queryFromAttributes, attributeOfField } from "./embed/attributes.js";

/** How long the element waits after an attribute changes before it recomputes [ms] (several
 * attributes set in a row give one result). */
const DEBOUNCE_MS = 100;

/** The stylesheets inside the shadow root, beside this module: the element's own (first: it resets
 * what the host page would pass on by inheritance), uPlot's, and the page's. */
const STYLESHEETS = [
  new URL("./embed/element.css", import.meta.url),
  new URL("./vendor/uPlot.min.css", import.meta.url),
  new URL("./style.css", import.meta.url),
];

/** The parts each view shows: the results table (with the lateral and the codes' tables), the
 * verdicts (per HiVOSS traffic class and per design code), the plots (which ids of plots.js). */
const VIEWS = {
  table: { table: true },
  verdict: { verdicts: true },
  chart: { plots: ["plot-amax", "plot-design"] },
  full: { table: true, verdicts: true, plots: ["plot-amax", "plot-design", "plot-force", "plot-accel", "plot-pdf"] },
};
export const DEFAULT_VIEW = "full";

const PLOT_CAPTIONS = {
  "plot-amax": 'a<sub>max</sub> against crowd density, every method <span id="plot-amax-note"></span>',
  "plot-design": "Design chart of mode 1 at the first density: a<sub>max</sub> against natural frequency",
  "plot-force": "Modal force psd, GESM (solid) vs M-GESM (dashed)",
  "plot-accel": "Acceleration psd at the antinode, GESM (solid) vs M-GESM (dashed)",
  "plot-pdf": "Step-frequency pdf, GESM (solid) vs M-GESM (dashed)",
};

/** Where the element shows what is wrong (a host page may style it as `footbridge-calculator::part(error)`). */
const ERROR_BOX = '<div class="status invalid" part="error" role="alert" hidden></div>';

/** The markup of a view (no inline style: the page's strict policy holds inside the element too). */
function viewMarkup(view) {
  const parts = VIEWS[view];
  return [
    ERROR_BOX,
    parts.table
      ? `<section class="panel fc-part" data-part="table">
          <h3>Maximum vertical acceleration at the antinode</h3>
          <div class="table-scroll" id="results-table" tabindex="0" role="region" aria-label="Results table"></div>
          <div class="legend-classes" id="comfort-legend"></div>
          <div id="lateral-panel" hidden>
            <h3>Lateral modes: HiVOSS lateral, lock-in</h3>
            <div id="lateral-table"></div>
            <div class="legend-classes" id="lateral-legend"></div>
            <div id="lateral-code-tables" class="code-tables"></div>
          </div>
          <div id="code-tables" class="code-tables"></div>
          <div id="warnings-panel" hidden><h3>Warnings</h3><ul id="warnings" class="warnings"></ul></div>
        </section>`
      : "",
    parts.verdicts
      ? `<section class="panel fc-part" data-part="verdicts">
          <h3>Verdict per HiVOSS traffic class</h3>
          <ul id="verdicts" class="verdicts"></ul>
          <div id="codes-panel" hidden><h3>Design codes</h3><ul id="code-verdicts" class="verdicts"></ul></div>
        </section>`
      : "",
    parts.plots
      ? `<section class="panel fc-part" data-part="plots"><div class="plots">${parts.plots
          .map((id) => `<figure><figcaption>${PLOT_CAPTIONS[id]}</figcaption><div id="${id}"></div></figure>`)
          .join("")}</div></section>`
      : "",
  ].join("");
}

const plotsModule = () => import("./plots/plots.js");

export class FootbridgeCalculator extends HTMLElement {
  static observedAttributes = OBSERVED_ATTRIBUTES;

  #content;
  #view = null;
  #timer = null;
  #generation = 0;
  #result = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: "open" });
    const links = STYLESHEETS.map((href) => {
      const link = document.createElement("link");
      link.rel = "stylesheet";
      link.href = href.href;
      return link;
    });
    this.#content = document.createElement("div");
    this.#content.className = "fc";
    this.#content.setAttribute("aria-live", "polite");
    this.#content.innerHTML = ERROR_BOX;
    root.append(...links, this.#content);
  }

  /** The view the `view` attribute asks for (`full` when it has none). */
  get view() {
    return this.getAttribute("view") ?? DEFAULT_VIEW;
  }

  /** The last result on screen: `{input, report}` (the core's input document and report), or null
   * while there is none (loading, or the attributes are invalid). */
  get result() {
    return this.#result;
  }

  connectedCallback() {
    this.#schedule(0);
  }

  disconnectedCallback() {
    clearTimeout(this.#timer);
  }

  attributeChangedCallback() {
    if (this.isConnected) this.#schedule(DEBOUNCE_MS);
  }

  #schedule(ms) {
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => this.#update(), ms);
  }

  async #update() {
    const generation = ++this.#generation;
    try {
      await loadCore();
    } catch (e) {
      this.#showErrors([`The calculation core could not be loaded: ${e?.message ?? e}`], []);
      return;
    }
    if (generation !== this.#generation) return; // a newer change came while the core loaded
    try {
      this.#render(generation);
    } catch (e) {
      // a defect of the page's modules: shown, never thrown at the host page
      this.#showErrors([`Internal error (a defect: please report it): ${e?.message ?? e}`], []);
    }
  }

  #render(generation) {
    const view = this.view;
    if (!VIEWS[view]) {
      this.#showView(null);
      this.#showErrors([`view: "${view}" is not a view: one of ${Object.keys(VIEWS).join(", ")}`], []);
      return;
    }
    this.#showView(view);
    const input = coreInput(stateFromQuery(queryFromAttributes(this)));
    const report = assessInput(input);
    useMethods(report);
    const byTrafficClass = report.error ? report : assessInput(trafficClassInput(input));
    if (report.error || byTrafficClass.error) {
      const internal = [report, byTrafficClass].find((r) => isInternal(r.error))?.error;
      const errors = internal ? [internal] : errorsOf(report);
      this.#showErrors(errors.map((error) => this.#errorLine(error)), errors);
      return;
    }
    this.#result = { input, report };
    this.#error().hidden = true;
    for (const part of this.#content.querySelectorAll(".fc-part")) part.hidden = false;
    this.#content.dataset.state = "ready";
    const parts = VIEWS[view];
    const $ = (id) => this.shadowRoot.getElementById(id);
    if (parts.table) {
      renderTable($("results-table"), report);
      renderComfortLegend($("comfort-legend"));
      renderLateral($("lateral-panel"), $("lateral-table"), $("lateral-legend"), $("lateral-code-tables"), report);
      // the codes' tables here, their verdicts in the verdicts' part (a detached list takes them)
      renderCodes(document.createElement("div"), document.createElement("ul"), $("code-tables"), report);
      renderWarnings($("warnings-panel"), $("warnings"), report);
    }
    if (parts.verdicts) {
      renderVerdicts($("verdicts"), byTrafficClass);
      renderCodes($("codes-panel"), $("code-verdicts"), document.createElement("div"), report); // verdicts only
    }
    this.#emit("footbridge-result", { input, report });
    if (parts.plots) setTimeout(() => this.#drawPlots(input, generation), 0);
  }

  /** The spectra and the design chart of mode 1, a moment after the numbers (milliseconds, not
   * microseconds), drawn with the page's plots into this element's shadow root. */
  async #drawPlots(input, generation) {
    if (generation !== this.#generation) return;
    const spectra = assessInput(input, { spectra: true });
    const chart = methodsChart(input);
    const curves = chart.error ? null : addCodeCurves(chart, input, 0);
    const failed = [spectra, chart, curves ?? {}].find((r) => r.error);
    if (failed) {
      this.#showErrors([errorText(failed.error)], [failed.error]);
      return;
    }
    const { renderPlots } = await plotsModule();
    if (generation !== this.#generation) return;
    renderPlots(spectra, chart, 0, 0, this.shadowRoot);
    this.#content.dataset.plots = String(generation);
    this.#emit("footbridge-plots", {});
  }

  /** A core error as the element shows it: the attribute that set the field, then the core's text. */
  #errorLine(error) {
    const attribute = isInternal(error) ? null : attributeOfField(this, error.field);
    return attribute ? `${attribute}: ${errorText(error)}` : errorText(error);
  }

  #error() {
    return this.#content.querySelector('[part="error"]');
  }

  /** Builds the view's parts when the view changes. */
  #showView(view) {
    if (view === this.#view && view !== null) return;
    this.#view = view;
    this.#content.innerHTML = view ? viewMarkup(view) : ERROR_BOX;
    this.#content.dataset.view = view ?? "";
  }

  /** Shows `lines` instead of the results, and tells the host page (`footbridge-error`). */
  #showErrors(lines, errors) {
    this.#result = null;
    const box = this.#error();
    box.replaceChildren(...lines.map((line) => Object.assign(document.createElement("p"), { textContent: line })));
    box.hidden = false;
    for (const part of this.#content.querySelectorAll(".fc-part")) part.hidden = true;
    this.#content.dataset.state = "invalid";
    this.#emit("footbridge-error", { errors, messages: lines });
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail, bubbles: true, composed: true }));
  }
}

if (!customElements.get("footbridge-calculator")) customElements.define("footbridge-calculator", FootbridgeCalculator);
