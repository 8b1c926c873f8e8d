// The printed calc sheet: a title and a reference typed into the page (and kept in the URL), both
// design codes on, the page printed by Chromium (page.pdf(), the browser's print to PDF) and the
// PDF's text read back with pdfjs-dist: it holds the inputs, each code's verdict and reason as the
// native CLI gives them for the same input, the tool's version (the CLI's --version), the build id,
// the date and the signature block. The screen shows none of the sheet's own parts.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { writeFileSync } from "node:fs";
import { join } from "node:path";
import { getDocument } from "pdfjs-dist/legacy/build/pdf.mjs";
import { ARTIFACTS, openForTests } from "./serve.mjs";
import { cliPath, runCli } from "./cli.mjs";

// the Sétra guide's Warren truss (examples/setra-warren-truss.json's bridge) at two densities
const WARREN_URL = "?L=38.85&B=2.5&f=2.16&M=28283&xi=0.006&rho=0.5,0.8";
const TITLE = "Footbridge over the Rhône, stage 2";
const REFERENCE = "FB-2026-017 rev B";

const opened = openForTests();

/** Every text item of every page of a PDF, joined with spaces and whitespace collapsed. */
async function pdfText(bytes) {
  const pdf = await getDocument({ data: new Uint8Array(bytes), useSystemFonts: false, isEvalSupported: false }).promise;
  const pages = [];
  for (let n = 1; n <= pdf.numPages; n += 1) {
    const content = await (await pdf.getPage(n)).getTextContent();
    pages.push(content.items.map((item) => item.str).join(" "));
  }
  await pdf.destroy();
  return { pages: pdf.numPages, text: pages.join(" ").replace(/\s+/g, " ") };
}

const squashed = (s) => s.replace(/\s+/g, "");

test("the printed calc sheet holds the inputs, each code's verdict, the version, build id and date", async () => {
  const { page, site, problems } = opened;
  await page.goto(site.url + WARREN_URL);
  await page.waitForFunction(() => document.body.dataset.state === "ready");
  assert.equal(await page.locator("#calc-sheet").isHidden(), true, "no calc sheet on screen");
  await page.fill("#project-title", TITLE);
  await page.fill("#project-ref", REFERENCE);
  await page.selectOption("#setra", "II");
  await page.selectOption("#ukna", "C");
  await page.waitForFunction(() => {
    const p = new URL(location.href).searchParams;
    return p.get("setra") === "II" && p.get("ukna") === "C" && p.get("title") && p.get("ref");
  });
  const params = new URL(page.url()).searchParams;
  assert.equal(params.get("title"), TITLE);
  assert.equal(params.get("ref"), REFERENCE);
  await page.waitForFunction(() => document.body.dataset.state === "ready" && document.querySelectorAll("#code-verdicts li").length === 2);
  await page.waitForFunction(() => document.querySelectorAll(".plots canvas").length >= 5);

  // the same input through the native CLI: its verdicts are what the sheet must print
  const input = {
    bridge: { length_m: 38.85, width_m: 2.5, modes: [{ frequency_hz: 2.16, modal_mass_kg: 28283, damping_ratio: 0.006, shape: { sine_half_waves: 1 } }] },
    densities_ped_m2: [0.5, 0.8],
    codes: { setra: { class: "II", required_comfort: "mean" }, uk_na: { class: "C", k1: 1, k2: 1, k3: 1, k4: 1 } },
  };
  const report = runCli(["assess", "-"], JSON.stringify(input));
  const version = String(execFileSync(cliPath(), ["--version"])).trim().replace(/^footbridge /, "");
  const build = (await page.evaluate(() => document.body.dataset.build)) || "development build";
  const today = new Date().toISOString().slice(0, 10);

  // print media: the sheet's parts show, the form does not
  await page.emulateMedia({ media: "print" });
  assert.equal(await page.locator("#calc-sheet").isVisible(), true, "the sheet's head prints");
  assert.equal(await page.locator("#calc-sheet-sign").isVisible(), true, "the signature block prints");
  assert.equal(await page.locator("#inputs").isVisible(), false, "the form does not print");
  const pdf = await page.pdf({ format: "A4", printBackground: true });
  await page.emulateMedia({ media: "screen" });
  assert.equal(await page.locator("#calc-sheet").isHidden(), true, "the screen is as before");
  writeFileSync(join(ARTIFACTS, "calcsheet.pdf"), pdf);

  const { pages, text } = await pdfText(pdf);
  writeFileSync(join(ARTIFACTS, "calcsheet.txt"), text);
  const has = (what, label = what) => assert.ok(squashed(text).includes(squashed(what)), `the PDF has ${label}`);
  assert.ok(pages >= 1);
  has(TITLE, "the title");
  has(REFERENCE, "the reference");
  has(`footbridge-crowd ${version}`, `the version ${version}`);
  has(build, `the build id ${build}`);
  has(today, `the date ${today}`);
  has("Checked by", "the signature block");
  // the bridge and modes as entered, and the methods with their equations and clauses
  for (const value of ["38.85 m", "2.5 m", "2.16", "28283", "0.006", "Eq 22", "Eq 15", "Table 2.5", "NA.2.44.5"]) has(value);
  // each code's verdict word and reason, as the CLI gives them
  const codes = report.modes[0].codes;
  const words = { pass: "PASS", fail: "FAIL", not_required: "NOT REQUIRED", incomplete: "INCOMPLETE" };
  has(`Sétra 2006 · class II`, "the Sétra verdict line");
  has(`UK NA NA.2.44 · class C`, "the UK NA verdict line");
  for (const code of ["setra", "uk_na"]) {
    has(words[codes[code].verdict.result], `${code}'s verdict ${codes[code].verdict.result}`);
    has(codes[code].verdict.reason, `${code}'s reason "${codes[code].verdict.reason}"`);
  }
  // the limits the results are held to
  const limit = codes.uk_na.a_limit_m_s2;
  has(`a_limit ${Number.isInteger(limit) ? limit.toFixed(1) : limit} m/s²`, "the UK NA limit");
  has("mean comfort, a ≤ 1.0 m/s²", "the Sétra limit");
  assert.deepEqual(problems.consoleErrors, []);
  assert.deepEqual(problems.offHostRequests, []);
});
