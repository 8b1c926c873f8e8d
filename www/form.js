// The input form: fields for the deck, the modes (add/remove), the crowd;
// reads the page state from them and marks the fields the core rejects.
import { referenceClasses } from "./core.js";
import { classNumber } from "./methods.js";
import { fieldPath } from "./validation.js";

/** How the page names the HiVOSS traffic classes; what each puts on the deck is the core's. */
const TC_NAMES = { TC1: "very weak", TC2: "weak", TC3: "dense", TC4: "very dense", TC5: "exceptionally dense" };

/** "TC2 weak — 0.2 ped/m²" for a traffic class of the core's list. */
function trafficClassLabel({ name, pedestrians, density_ped_m2 }) {
  const load = pedestrians !== undefined ? `${pedestrians} pedestrians` : `${classNumber(density_ped_m2)} ped/m²`;
  return `${[name, TC_NAMES[name]].filter(Boolean).join(" ")} — ${load}`;
}

const MODE_FIELDS = [
  { key: "f", label: "Frequency n", unit: "Hz" },
  { key: "M", label: "Modal mass M", unit: "kg" },
  { key: "xi", label: "Damping ξ", unit: "–" },
  { key: "k", label: "Half-waves k", unit: "sine" },
];

const $ = (selector, root = document) => root.querySelector(selector);

function fieldBlock(name, label, unit, value) {
  const block = document.createElement("div");
  block.className = "field";
  block.dataset.field = name;
  block.innerHTML = `<label for="${name}"></label>
    <div class="with-unit"><input id="${name}" name="${name}" inputmode="decimal"><span class="unit"></span></div>
    <p class="field-error" role="alert"></p>`;
  $("label", block).textContent = label;
  $(".unit", block).textContent = unit;
  $("input", block).value = value;
  return block;
}

function modeRow(mode, index, count) {
  const row = document.createElement("div");
  row.className = "mode";
  row.dataset.mode = index;
  const head = document.createElement("div");
  head.className = "mode-head";
  head.innerHTML = `<span>Mode ${index + 1}</span>`;
  if (count > 1) {
    const remove = document.createElement("button");
    remove.type = "button";
    remove.className = "link remove-mode";
    remove.dataset.mode = index;
    remove.textContent = "remove";
    head.append(remove);
  }
  row.append(head);
  const grid = document.createElement("div");
  grid.className = "mode-grid";
  for (const { key, label, unit } of MODE_FIELDS) grid.append(fieldBlock(`${key}${index}`, label, unit, mode[key]));
  row.append(grid);
  return row;
}

/** Fills the form with `state` (rebuilding the mode rows). */
export function writeForm(state) {
  $("#L").value = state.L;
  $("#B").value = state.B;
  const modes = $("#modes");
  modes.replaceChildren(...state.modes.map((m, i) => modeRow(m, i, state.modes.length)));
  $("#rho").value = state.rho;
  for (const radio of document.querySelectorAll('input[name="crowd"]')) radio.checked = radio.value === state.crowd;
  const tcList = $("#tc-list");
  tcList.replaceChildren(
    ...referenceClasses().traffic_classes.map((tc) => {
      const label = document.createElement("label");
      label.innerHTML = `<input type="checkbox" name="tc"> <span></span>`;
      $("input", label).value = tc.name;
      $("span", label).textContent = trafficClassLabel(tc);
      $("input", label).checked = state.tc.includes(tc.name);
      return label;
    }),
  );
  showCrowdChoice(state.crowd);
}

function showCrowdChoice(crowd) {
  $("#rho-field").hidden = crowd !== "rho";
  $("#tc-field").hidden = crowd !== "tc";
}

/** The page state as the form holds it now. */
export function readForm() {
  const modes = [...document.querySelectorAll("#modes .mode")].map((row, i) =>
    Object.fromEntries(MODE_FIELDS.map(({ key }) => [key, $(`#${key}${i}`, row).value])),
  );
  const crowd = $('input[name="crowd"]:checked').value;
  showCrowdChoice(crowd);
  return {
    L: $("#L").value,
    B: $("#B").value,
    modes,
    crowd,
    rho: $("#rho").value,
    tc: [...document.querySelectorAll('input[name="tc"]:checked')].map((box) => box.value),
  };
}

/** The form field a core error names: its `data-field`, or null for the whole document. */
function formFieldOf(coreField) {
  const path = fieldPath(coreField);
  if (path[0] === "densities_ped_m2") return "rho";
  if (path[0] === "traffic_classes") return "tc";
  if (path[0] !== "bridge") return null;
  if (path[1] === "length_m") return "L";
  if (path[1] === "width_m") return "B";
  if (path[1] === "modes" && typeof path[2] === "number") {
    const key = { frequency_hz: "f", modal_mass_kg: "M", damping_ratio: "xi", shape: "k" }[path[3]];
    return key ? `${key}${path[2]}` : null;
  }
  return null;
}

/** Marks each field the core rejected with its message; returns the errors no field shows. */
export function markErrors(errors) {
  for (const block of document.querySelectorAll(".field")) {
    block.classList.remove("invalid");
    $(".field-error", block).textContent = "";
    $("input", block)?.removeAttribute("aria-invalid");
  }
  const unplaced = [];
  for (const error of errors) {
    const name = formFieldOf(error.field);
    const block = name && document.querySelector(`.field[data-field="${name}"]`);
    if (!block) {
      unplaced.push(error);
      continue;
    }
    block.classList.add("invalid");
    $("input", block)?.setAttribute("aria-invalid", "true");
    const shown = $(".field-error", block);
    shown.textContent = shown.textContent ? `${shown.textContent}; ${error.message}` : error.message;
  }
  return unplaced;
}
