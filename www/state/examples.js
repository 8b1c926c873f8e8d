// The paper's two example footbridges, as page states (see state.js), every
// traffic class of the core ticked for when the crowd is given by class.
import { trafficClassNames } from "../core/core.js";

const PAPER_DENSITIES = "0.3, 0.7, 1.1, 1.5";

export const EXAMPLES = {
  "de-gasperi": {
    label: "De Gasperi footbridge (2.17 Hz, 51 000 kg)",
    state: {
      L: "60", B: "2.7", crowd: "rho", rho: PAPER_DENSITIES,
      modes: [{ f: "2.17", M: "51000", xi: "0.005", k: "1" }],
    },
  },
  ideal: {
    label: "Ideal footbridge (1.65 Hz, 151 000 kg)",
    state: {
      L: "60", B: "2.7", crowd: "rho", rho: PAPER_DENSITIES,
      modes: [{ f: "1.65", M: "151000", xi: "0.005", k: "1" }],
    },
  },
};

/** The view the page opens on. */
export const DEFAULT_EXAMPLE = "de-gasperi";

/** The page state of example `key` (the core loaded). */
export function exampleState(key) {
  return { ...structuredClone(EXAMPLES[key].state), tc: trafficClassNames() };
}
