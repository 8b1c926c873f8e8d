// axe-core (npm, pinned in package.json) in the page: the script a test injects before the page's
// scripts (page.addInitScript, which the page's CSP does not govern), and its serious and critical
// violations of the page as it is.
import { join } from "node:path";
import { ROOT } from "./serve.mjs";

/** axe-core's script: `page.addInitScript({ path: AXE_SCRIPT })`. */
export const AXE_SCRIPT = join(ROOT, "node_modules/axe-core/axe.min.js");

/** axe-core's serious and critical violations of `page` as it is, one line each: the rule, its
 * impact, the node and what fails there. */
export async function seriousViolations(page) {
  const { violations } = await page.evaluate(() => window.axe.run(document, { resultTypes: ["violations"] }));
  return violations
    .filter((v) => v.impact === "serious" || v.impact === "critical")
    .flatMap((v) => v.nodes.map((n) => `${v.id} (${v.impact}): ${n.target.join(" ")} — ${n.failureSummary.split("\n").slice(1).join(" ")}`));
}
