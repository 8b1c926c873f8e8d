// The site's Content-Security-Policy. Every page of site/ carries the policy as its first <meta>
// after the charset, and none has an inline script, an inline event handler or a style attribute;
// no script of site/ (the vendored uPlot included) sets a style attribute (setAttribute("style"),
// cssText). In Chromium: the policy is in force (a style attribute set from a script is refused
// and reported), and assigning CSSOM properties (element.style.width = ..., as uPlot does to size
// and place its canvas, cursor and legend) is not refused by style-src 'self'. Every other e2e
// file fails on any violation too (openSitePage in serve.mjs listens for them).
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { join, relative } from "node:path";
import { ROOT, openForTests } from "./serve.mjs";

export const CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:; worker-src 'self'; connect-src 'self'; object-src 'none'; base-uri 'none'";
const SITE = join(ROOT, "site");

const filesOf = (dir) => readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? filesOf(join(dir, e.name)) : [join(dir, e.name)]));
const pages = filesOf(SITE).filter((f) => f.endsWith(".html"));
const scripts = filesOf(SITE).filter((f) => f.endsWith(".js"));

test("every page of site/ has the policy in a meta tag before any script or stylesheet", () => {
  assert.ok(pages.length >= 1);
  for (const file of pages) {
    const html = readFileSync(file, "utf8");
    const name = relative(SITE, file);
    const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]*)">/.exec(html);
    assert.ok(meta, `${name}: a CSP meta tag`);
    assert.equal(meta[1], CSP, `${name}: the site's policy`);
    const first = html.search(/<script|<link|<style/);
    assert.ok(first === -1 || meta.index < first, `${name}: the policy comes before any script or stylesheet`);
  }
});

test("no inline script, inline event handler, <style> element or style attribute in any page", () => {
  for (const file of pages) {
    const html = readFileSync(file, "utf8");
    const name = relative(SITE, file);
    for (const [, attributes] of html.matchAll(/<script\b([^>]*)>/g)) assert.match(attributes, /\bsrc=/, `${name}: <script${attributes}> has a src`);
    assert.doesNotMatch(html, /<style\b/, `${name}: no <style> element`);
    assert.doesNotMatch(html, /\sstyle=/, `${name}: no style attribute`);
    assert.doesNotMatch(html, /\son[a-z]+=/, `${name}: no inline event handler`);
  }
});

test("no script of the site sets a style attribute", () => {
  for (const file of scripts) {
    const source = readFileSync(file, "utf8");
    const name = relative(SITE, file);
    assert.doesNotMatch(source, /setAttribute\(\s*["']style["']/, `${name}: setAttribute("style")`);
    assert.doesNotMatch(source, /\.cssText\s*=/, `${name}: style.cssText`);
    assert.doesNotMatch(source, /style=/, `${name}: markup with a style attribute`);
    // the page's own modules use classes and `hidden`, never element.style (uPlot does: see the browser test)
    if (!name.startsWith("vendor/")) assert.doesNotMatch(source, /\.style\.[a-zA-Z]+\s*=(?!=)/, `${name}: element.style.x =`);
  }
});

const opened = openForTests();

test("in Chromium: a style attribute set by a script is refused and reported; a CSSOM assignment is not", async () => {
  const { page, site, problems } = opened;
  await page.goto(site.url);
  await page.waitForFunction(() => document.body.dataset.state === "ready" && Number(document.body.dataset.plots) >= 1);
  const outcome = await page.evaluate(async () => {
    const reported = new Promise((resolve) => document.addEventListener("securitypolicyviolation", (e) => resolve(e.violatedDirective), { once: true }));
    const byAttribute = document.createElement("div");
    const byProperty = document.createElement("div");
    document.body.append(byAttribute, byProperty);
    byAttribute.setAttribute("style", "width: 123px");
    byProperty.style.width = "77px";
    const result = {
      attribute: getComputedStyle(byAttribute).width,
      property: getComputedStyle(byProperty).width,
      directive: await reported,
    };
    byAttribute.remove();
    byProperty.remove();
    return result;
  });
  assert.notEqual(outcome.attribute, "123px", "the style attribute was refused");
  assert.match(outcome.directive, /^style-src/, "and reported as a style-src violation");
  assert.equal(outcome.property, "77px", "element.style.width = ... applies under style-src 'self'");
  // exactly the one violation this test caused, and no other
  assert.equal(problems.cspViolations.length, 1, JSON.stringify(problems.cspViolations));
  problems.cspViolations.length = 0;
  // uPlot's plots are drawn (uPlot sizes them with element.style) and nothing else was refused
  assert.ok((await page.locator(".uplot").count()) >= 1);
});
