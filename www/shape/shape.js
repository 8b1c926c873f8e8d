// Mode shapes from CSV (an FE model's export) in the page: the core reads the text
// (mode_shape_from_csv: x_m, phi or phi per line, line-numbered errors, resampling)
// and this module keeps its samples per mode, checks a file's size before reading it,
// and draws the normalised shape the core returns as a small SVG (no style attributes).
import { shapeFromCsv, shapeCsvLimits } from "../core/core.js";
import { errorValue } from "../core/status.js";

const SVG = "http://www.w3.org/2000/svg";
const PLOT = { width: 240, height: 64, pad: 4 };

/** The last reply of the core per mode: { key: L + text, reply }. */
const replies = new Map();
/** A file that could not be loaded into mode i's text, until the text is edited: i → message. */
const fileProblems = new Map();

/** What a CSV mode with no text yet says: a link's k=file carries no samples, its saved file does. */
const NO_SAMPLES =
  "no samples yet: paste the CSV (x_m, phi or phi per line) or load a CSV file; a link with k=file does not carry the samples, Open the input file saved with it";

/** Whether mode `m` of a page state takes its shape from CSV. */
export const isCsvShape = (m) => m.shape === "csv";

/** The span for the core, or null when the field is not a positive number (the core names L then). */
function spanOf(state) {
  const value = Number((state.L ?? "").trim());
  return (state.L ?? "").trim() !== "" && Number.isFinite(value) && value > 0 ? value : null;
}

/** The core's reply for mode `index`'s CSV text on span `lengthM` (asked again only when either changed). */
function replyFor(index, text, lengthM) {
  const key = `${lengthM}\u0000${text}`;
  const last = replies.get(index);
  if (last?.key === key) return last.reply;
  const reply = shapeFromCsv(text, lengthM, index);
  replies.set(index, { key, reply });
  return reply;
}

/**
 * Reads every CSV mode of `state` through the core: sets `m.samples` (and `m.shapeInfo`, the core's
 * reply) on each mode it reads; returns the errors `[{kind, field, message}]` of those it cannot.
 * With no valid span the CSV modes are left unread (the core's error names L).
 */
export function resolveShapes(state) {
  const errors = [];
  const lengthM = spanOf(state);
  for (const [i, m] of state.modes.entries()) {
    delete m.samples;
    delete m.shapeInfo;
    if (!isCsvShape(m)) continue;
    if (fileProblems.has(i)) {
      errors.push(errorValue("input", `bridge.modes[${i}].shape`, fileProblems.get(i)).error);
      continue;
    }
    if (!(m.csv ?? "").trim()) {
      errors.push(errorValue("input", `bridge.modes[${i}].shape`, NO_SAMPLES).error);
      continue;
    }
    if (lengthM === null) continue;
    const reply = replyFor(i, m.csv ?? "", lengthM);
    if (reply.error) errors.push(reply.error);
    else {
      m.samples = reply.shape.samples;
      m.shapeInfo = reply;
    }
  }
  return errors;
}

/** Forgets a file problem of mode `index` (its text was edited). */
export function clearFileProblem(index) {
  fileProblems.delete(index);
}

/**
 * Loads `file` into mode `index`'s text (as text only, after checking its size against the core's
 * limit); resolves to the text, or to null with the problem kept for `resolveShapes` to report.
 */
export async function readShapeFile(file, index) {
  const { max_bytes: maxBytes } = shapeCsvLimits();
  if (file.size > maxBytes) {
    fileProblems.set(index, `the file ${file.name} is ${file.size} bytes: allowed at most ${maxBytes} (${maxBytes / 1024} KiB)`);
    return null;
  }
  try {
    const text = await file.text();
    fileProblems.delete(index);
    return text;
  } catch (e) {
    fileProblems.set(index, `the file ${file.name} could not be read: ${e?.message ?? e}`);
    return null;
  }
}

/** One line of what the core did: "41 stations (x_m, phi), resampled to 1001 equal stations; line 1 read as a header". */
export function shapeSummary(reply) {
  const given = `${reply.stations} stations (${reply.has_x ? "x_m, phi" : "phi at equal stations"})`;
  const used = reply.resampled ? `, used as ${reply.shape.samples.length} equal stations` : "";
  return [given + used, ...reply.warnings].join("; ");
}

/** Draws `samples` (φ at equal stations from 0 to L, max |φ| = 1) into `svg`; none empties it. */
export function drawShape(svg, samples) {
  const { width, height, pad } = PLOT;
  svg.setAttribute("viewBox", `0 0 ${width} ${height}`);
  if (!samples?.length) {
    svg.replaceChildren();
    return;
  }
  const middle = height / 2;
  const scale = middle - pad;
  const axis = document.createElementNS(SVG, "line");
  axis.setAttribute("class", "shape-axis");
  for (const [name, value] of [["x1", 0], ["y1", middle], ["x2", width], ["y2", middle]]) axis.setAttribute(name, String(value));
  const line = document.createElementNS(SVG, "polyline");
  line.setAttribute("class", "shape-line");
  const last = samples.length - 1;
  line.setAttribute(
    "points",
    samples.map((v, i) => `${((i / last) * width).toFixed(2)},${(middle - v * scale).toFixed(2)}`).join(" "),
  );
  svg.replaceChildren(axis, line);
}

/** The samples of a shape the page did not get from CSV (a file's `samples`) as CSV text, one phi a line. */
export const samplesCsv = (samples) => samples.map((v) => String(v)).join("\n") + "\n";
