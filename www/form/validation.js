// Every invalid field at once, each with the core's own message: the core
// reports the first error it meets, so the field it names is set aside (given
// a placeholder the core accepts) and the core is asked again.
import { assessInput } from "../core/core.js";
import { isInternal } from "../core/status.js";

const MAX_ERRORS = 12;
const PLACEHOLDERS = {
  length_m: 60, width_m: 2.7, frequency_hz: 2.17, modal_mass_kg: 51000, damping_ratio: 0.005,
  shape: { sine_half_waves: 1 }, sine_half_waves: 1, densities_ped_m2: [0.3], traffic_classes: ["TC3"],
  modes: [{ frequency_hz: 2.17, modal_mass_kg: 51000, damping_ratio: 0.005 }],
};

/** `bridge.modes[0].damping_ratio` → ["bridge", "modes", 0, "damping_ratio"] */
export function fieldPath(field) {
  return [...field.matchAll(/([^.[\]]+)|\[(\d+)\]/g)].map((m) => (m[2] !== undefined ? Number(m[2]) : m[1]));
}

/** Valid stand-ins for the design codes' fields: `codes.<code>.<field>`. */
const CODE_PLACEHOLDERS = {
  setra: { class: "II", required_comfort: "mean" },
  uk_na: { class: "C", k1: 1, k2: 1, k3: 1, k4: 1 },
};

function placeholderAt(path) {
  if (path[0] === "codes") return path.length === 3 ? CODE_PLACEHOLDERS[path[1]]?.[path[2]] : undefined;
  const last = path.at(-1);
  if (typeof last === "number") {
    const parent = path.at(-2);
    return parent === "densities_ped_m2" ? 0.3 : parent === "traffic_classes" ? "TC3" : undefined;
  }
  return PLACEHOLDERS[last];
}

/** Takes a remedy the error at `path` names out of `doc` (a mode's `tmd`, the `target`, the
 * pedestrians' mass): without it the rest is checked; false if `path` names none. */
function setAsideRemedy(doc, path) {
  if (path[0] === "bridge" && path[1] === "modes" && path[3] === "tmd" && doc.bridge?.modes?.[path[2]]) {
    delete doc.bridge.modes[path[2]].tmd;
    return true;
  }
  if (path[0] === "target" && "target" in doc) return delete doc.target;
  if ((path[0] === "pedestrian_mass" || path[0] === "pedestrian_mass_kg") && (path[0] in doc)) {
    delete doc.pedestrian_mass;
    delete doc.pedestrian_mass_kg;
    return true;
  }
  return false;
}

/** Replaces the value at `path` in `doc` with a valid placeholder; false if it cannot. */
function setAside(doc, path) {
  if (setAsideRemedy(doc, path)) return true;
  const value = placeholderAt(path);
  if (value === undefined || path.length === 0) return false;
  let node = doc;
  for (const key of path.slice(0, -1)) {
    if (node?.[key] === undefined || typeof node[key] !== "object") return false;
    node = node[key];
  }
  node[path.at(-1)] = structuredClone(value);
  return true;
}

/** The core's errors for `input`, every field that has one: [{kind, field, message}]
 * (an internal error ends the list: no placeholder corrects it). */
export function inputErrors(input) {
  const doc = structuredClone(input);
  const errors = [];
  for (let i = 0; i < MAX_ERRORS; i += 1) {
    const result = assessInput(doc);
    if (!result.error) break;
    errors.push(result.error);
    if (isInternal(result.error) || !setAside(doc, fieldPath(result.error.field))) break;
  }
  return errors;
}
