// What the page tells the user when something is wrong, in one place: the
// status lines, the text of an error value, and the wrapper that turns a
// trap (an escaped panic) or a thrown error into an error value like the
// core's own. No DOM is touched on import, so a worker can use it too.

/** An error value as the core returns them: `{error: {kind, field, message}}`. */
export function errorValue(kind, field, message) {
  return { error: { kind, field, message } };
}

/**
 * `call()`'s value, or, if it throws (a wasm trap, a JS error), an internal
 * error value naming `field` whose message is `what` and the thrown message.
 */
export function guarded(call, what = "the calculation failed", field = "(core)") {
  try {
    return call();
  } catch (e) {
    return errorValue("internal", field, `${what}: ${e?.message ?? e}`);
  }
}

/** Whether an error value is a defect of the core (nothing the user can correct). */
export const isInternal = (error) => error?.kind === "internal";

/**
 * The text of an error (`{kind?, field?, message}`): "field: message" for
 * input, usage and I/O errors (and errors without a kind); an internal error
 * says it is a defect to report.
 */
export function errorText(error) {
  const text = error.field ? `${error.field}: ${error.message}` : String(error.message);
  if (!isInternal(error)) return text;
  return /please report/i.test(text) ? `Internal error (a defect): ${text}` : `Internal error (a defect: please report it): ${text}`;
}

/** Shows `text` in the status line `id` with `kind` ("ok", "invalid"); no text hides it. */
export function showStatus(id, kind, text) {
  const status = document.getElementById(id);
  status.hidden = !text;
  status.className = `status ${kind}`;
  status.textContent = text ?? "";
}
