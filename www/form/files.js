// Input files: Save writes the page's input as the CLI's JSON document (the file `footbridge assess`
// reads, sampled mode shapes included); Open reads such a file back, as data only (JSON.parse, a size
// limit, errors named), for state.js stateFromInput to turn into the form. No physics here.
import { download } from "../results/export.js";

/** The largest input file Open reads [bytes]: 2 MiB (20 modes of 1 001 samples take about 0.4 MiB). */
export const MAX_INPUT_FILE_BYTES = 2 * 1024 * 1024;

/** The name Save gives the file. */
export const INPUT_FILE_NAME = "footbridge-input.json";

/** Offers the core input document `input` as a JSON file, as `footbridge assess` reads it. */
export function saveInput(input) {
  download(INPUT_FILE_NAME, "application/json", JSON.stringify(input, null, 2) + "\n");
}

/**
 * Reads `file` as an input document: resolves to `{input}` (a JSON object), or `{error}` saying what is
 * wrong with the file (too large, not UTF-8 text JSON, not an object).
 */
export async function readInputFile(file) {
  if (file.size > MAX_INPUT_FILE_BYTES) {
    return { error: `${file.name} is ${file.size} bytes: an input file is at most ${MAX_INPUT_FILE_BYTES} bytes (2 MiB)` };
  }
  let text;
  try {
    text = await file.text();
  } catch (e) {
    return { error: `${file.name} could not be read: ${e?.message ?? e}` };
  }
  let input;
  try {
    input = JSON.parse(text);
  } catch (e) {
    return { error: `${file.name} is not JSON: ${e?.message ?? e}` };
  }
  if (typeof input !== "object" || input === null || Array.isArray(input)) {
    return { error: `${file.name} is not an input document: it holds ${Array.isArray(input) ? "a list" : JSON.stringify(input)?.slice(0, 40)}, not { "bridge": … }` };
  }
  return { input };
}
