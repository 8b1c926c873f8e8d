// Test helpers: serve site/ as `make serve` does (python3 http.server on
// 127.0.0.1, here on a free port) and start Debian's Chromium headless with
// playwright-core, a fresh profile, no background networking.
import { spawn } from "node:child_process";
import { mkdirSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), "..");
/** Where the tests leave screenshots, downloads and PDFs. */
export const ARTIFACTS = join(ROOT, "e2e", "artifacts");
const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";
const CHROMIUM_ARGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];

/** Serves site/ (or another folder, `dir`) on 127.0.0.1; resolves to { url, stop }. */
export function serveSite(dir = join(ROOT, "site")) {
  return new Promise((resolve, reject) => {
    const server = spawn("python3", ["-u", "-m", "http.server", "0", "--bind", "127.0.0.1", "--directory", dir], {
      stdio: ["ignore", "pipe", "pipe"],
    });
    const timer = setTimeout(() => reject(new Error("http.server did not start in 10 s")), 10_000);
    server.stdout.on("data", (chunk) => {
      const match = /port (\d+)/.exec(String(chunk));
      if (match) {
        clearTimeout(timer);
        resolve({ url: `http://127.0.0.1:${match[1]}/`, stop: () => server.kill() });
      }
    });
    server.stderr.resume();
    server.on("error", reject);
  });
}

/** Chromium with a fresh user-data-dir; resolves to { context, close }. */
export async function startBrowser() {
  const profile = mkdtempSync(join(tmpdir(), "footbridge-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    acceptDownloads: true,
    viewport: { width: 1400, height: 1000 },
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
 * What a test file's tests share: site/ served, one page in a fresh Chromium watched for console
 * errors and requests off 127.0.0.1 (`problems`), the artifacts folder made; `close` ends both.
 */
export async function openSitePage() {
  const site = await serveSite();
  const browser = await startBrowser();
  const page = await browser.context.newPage();
  mkdirSync(ARTIFACTS, { recursive: true });
  return {
    site,
    browser,
    page,
    problems: watchPage(page),
    close: async () => {
      await browser.close();
      site.stop();
    },
  };
}
