// The embedded calculator's attributes (footbridge-calculator.js) in the URL's vocabulary
// (state.js): which URL parameter each attribute sets, the URL query of an element's attributes
// (read by the page's own stateFromQuery), and which attribute set the field a core error names.
// Names only: no number, range or class here (those are the core's).
import { fieldPath } from "../form/validation.js";

/** Each attribute → its URL parameter. HTML lowercases attribute names, so `L`, `B` and `M` arrive
 * as `l`, `b` and `m`; `span` and `width` are the long forms of `L` and `B` (listed first: when an
 * element has both forms, the short one wins). */
const ATTRIBUTE_PARAMS = [
  ["span", "L"], ["width", "B"], ["l", "L"], ["b", "B"],
  ["f", "f"], ["m", "M"], ["xi", "xi"], ["k", "k"], ["dir", "dir"], ["mpm", "mpm"], ["klock", "klock"],
  ["rho", "rho"], ["tc", "tc"],
  ["setra", "setra"], ["setra_comfort", "setra_comfort"], ["ukna", "ukna"], ["k1", "k1"], ["k2", "k2"], ["k3", "k3"], ["k4", "k4"],
];

/** The attributes that change what the element shows: the URL's vocabulary and `view`. */
export const OBSERVED_ATTRIBUTES = [...ATTRIBUTE_PARAMS.map(([name]) => name), "view"];

/** The URL query (`?L=60&B=2.7…`) of `element`'s attributes; an attribute it lacks takes the
 * page's default (stateFromQuery: De Gasperi's values). */
export function queryFromAttributes(element) {
  const params = new URLSearchParams();
  for (const [name, param] of ATTRIBUTE_PARAMS) {
    if (element.hasAttribute(name)) params.set(param, element.getAttribute(name));
  }
  return `?${params}`;
}

/** How an error names the attributes HTML lowercased: as the URL writes them. */
const URL_SPELLING = { l: "L", b: "B", m: "M" };

/** The attribute of `element` that sets URL parameter `param`: the one it has (the short form when
 * it has both, as queryFromAttributes reads them), else the short form. */
function attributeFor(element, param) {
  const names = ATTRIBUTE_PARAMS.filter(([, p]) => p === param).map(([name]) => name);
  const name = names.filter((n) => element.hasAttribute(n)).at(-1) ?? names.at(-1);
  return URL_SPELLING[name] ?? name;
}

/** The URL parameter of a core input field (`bridge.modes[0].damping_ratio` → `xi`, mode 1), or
 * null for a field no attribute sets. */
function paramOfField(field) {
  const path = fieldPath(field);
  if (path[0] === "densities_ped_m2") return { param: "rho", item: path[1] };
  if (path[0] === "traffic_classes") return { param: "tc", item: path[1] };
  if (path[0] === "lock_in_coefficient_n_s_m") return { param: "klock" };
  if (path[0] === "codes") {
    const key = { setra: { class: "setra", required_comfort: "setra_comfort" }, uk_na: { class: "ukna", k1: "k1", k2: "k2", k3: "k3", k4: "k4" } }[path[1]]?.[path[2]];
    return key ? { param: key } : null;
  }
  if (path[0] !== "bridge") return null;
  const deck = { length_m: "L", width_m: "B", mass_per_m_kg: "mpm" }[path[1]];
  if (deck) return { param: deck };
  if (path[1] === "modes" && typeof path[2] === "number") {
    const key = { frequency_hz: "f", modal_mass_kg: "M", damping_ratio: "xi", shape: "k", direction: "dir" }[path[3]];
    return key ? { param: key, mode: path[2] } : null;
  }
  return null;
}

/** Where a core error points among `element`'s attributes: `xi (mode 1)`, `rho (value 2)`, `span`;
 * null when no attribute sets the field. */
export function attributeOfField(element, field) {
  const found = field ? paramOfField(field) : null;
  if (!found) return null;
  const name = attributeFor(element, found.param);
  if (found.mode !== undefined) return `${name} (mode ${found.mode + 1})`;
  if (typeof found.item === "number") return `${name} (value ${found.item + 1})`;
  return name;
}
