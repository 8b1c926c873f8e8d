// Test helpers: serve site/ as `make serve` does (python3 http.server on
// 127.0.0.1, here on a free port) and start Debian's Chromium headless with
// playwright-core, a fresh profile, no background networking.
import { spawn } from "node:child_process";
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { before, after } from "node:test";
import { chromium } from "playwright-core";

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), "..");
/** Where the tests leave screenshots, downloads and PDFs. */
export const ARTIFACTS = join(ROOT, "e2e", "artifacts");
export const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";
/** Chromium's command line for the tests and the benchmarks: headless, nothing in the background. */
export const CHROMIUM_ARGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];

/** Serves `dir` (site/) on 127.0.0.1, on `port` (0: a free one); resolves to { url, port, stop }. */
export function serveSite({ dir = join(ROOT, "site"), port = 0 } = {}) {
  return new Promise((resolve, reject) => {
    const server = spawn("python3", ["-u", "-m", "http.server", String(port), "--bind", "127.0.0.1", "--directory", dir], {
      stdio: ["ignore", "pipe", "pipe"],
    });
    const timer = setTimeout(() => reject(new Error("http.server did not start in 10 s")), 10_000);
    server.stdout.on("data", (chunk) => {
      const match = /port (\d+)/.exec(String(chunk));
      if (match) {
        clearTimeout(timer);
        const stopped = new Promise((done) => server.once("exit", done));
        resolve({ url: `http://127.0.0.1:${match[1]}/`, port: Number(match[1]), stop: () => (server.kill(), stopped) });
      }
    });
    server.stderr.resume();
    server.on("error", reject);
  });
}

/** Chromium with a fresh user-data-dir; resolves to { context, close }. `options` are playwright's
 * context options (a phone's viewport, deviceScaleFactor, isMobile, hasTouch) over the desktop's. */
export async function startBrowser(options = {}) {
  const profile = mkdtempSync(join(tmpdir(), "footbridge-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    acceptDownloads: true,
    viewport: { width: 1400, height: 1000 },
    ...options,
  });
  return {
    context,
    close: async () => {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/** Records what a page does that a test forbids: console errors, page errors, requests off 127.0.0.1. */
export function watchPage(page) {
  const problems = { consoleErrors: [], offHostRequests: [] };
  page.on("console", (msg) => {
    if (msg.type() === "error") problems.consoleErrors.push(msg.text());
  });
  page.on("pageerror", (error) => problems.consoleErrors.push(String(error)));
  page.on("request", (request) => {
    const url = new URL(request.url());
    const local = url.protocol === "data:" || url.protocol === "blob:" || url.hostname === "127.0.0.1";
    if (!local) problems.offHostRequests.push(request.url());
  });
  return problems;
}

/**
 * Records every Content-Security-Policy violation of every page of `context` (its
 * `securitypolicyviolation` events, listened for before the page's scripts run) into `violations`.
 */
export async function watchCsp(context, violations) {
  await context.exposeBinding("__footbridgeCspViolation", ({ page }, violation) => violations.push({ page: page?.url(), ...violation }));
  await context.addInitScript(() => {
    document.addEventListener("securitypolicyviolation", (e) => {
      window.__footbridgeCspViolation({ directive: e.violatedDirective, blocked: e.blockedURI, source: e.sourceFile, line: e.lineNumber, sample: e.sample });
    });
  });
}

/**
 * What a test file's tests share: site/ served, one page in a fresh Chromium (`browserOptions`:
 * startBrowser's) watched for console errors, requests off 127.0.0.1 and CSP violations
 * (`problems`), the artifacts folder made; `close` ends both, and fails when any page broke the
 * site's Content-Security-Policy.
 */
export async function openSitePage(browserOptions = {}) {
  const site = await serveSite();
  const browser = await startBrowser(browserOptions);
  const cspViolations = [];
  await watchCsp(browser.context, cspViolations);
  const page = await browser.context.newPage();
  mkdirSync(ARTIFACTS, { recursive: true });
  const problems = Object.assign(watchPage(page), { cspViolations });
  return {
    site,
    browser,
    page,
    problems,
    close: async () => {
      await browser.close();
      await site.stop();
      if (cspViolations.length) throw new Error(`Content-Security-Policy violations: ${JSON.stringify(cspViolations)}`);
    },
  };
}

/**
 * openSitePage for a test file's tests: opened in node:test's `before` (with `browser`, startBrowser's
 * options; the page given `initScripts`, playwright's addInitScript arguments, to run before the
 * page's own; then `setup(opened)`, e.g. to keep its page in the file's variables), closed in
 * `after`. Returns the object openSitePage gives, filled in once `before` has run.
 */
export function openForTests({ browser = {}, initScripts = [], setup } = {}) {
  const opened = {};
  before(async () => {
    Object.assign(opened, await openSitePage(browser));
    for (const script of initScripts) await opened.page.addInitScript(script);
    await setup?.(opened);
  });
  after(async () => opened.close?.());
  return opened;
}
