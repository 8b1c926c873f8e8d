// The native command line the e2e compares the page with, where cargo put it
// (`make cli`): under $CARGO_TARGET_DIR when that is set, else under the
// `target_directory` cargo metadata names (target/ unless cargo's
// configuration says otherwise).
import { execFileSync } from "node:child_process";
import { existsSync } from "node:fs";
import { join, resolve } from "node:path";
import { ROOT } from "./serve.mjs";

let cli = null;

/** cargo's output folder for this package. */
export function targetDirectory() {
  const fromEnvironment = process.env.CARGO_TARGET_DIR;
  // cargo reads a relative CARGO_TARGET_DIR from the directory it runs in (make's: the repository)
  if (fromEnvironment) return resolve(fromEnvironment);
  const metadata = execFileSync(process.env.CARGO ?? "cargo", ["metadata", "--format-version", "1", "--no-deps"], {
    cwd: ROOT,
    encoding: "utf8",
    maxBuffer: 64 * 1024 * 1024,
  });
  return JSON.parse(metadata).target_directory;
}

/** The path of the release `footbridge` binary (found once). */
export function cliPath() {
  if (cli) return cli;
  const path = join(targetDirectory(), "release", "footbridge");
  if (!existsSync(path)) throw new Error(`${path} does not exist: build it with \`make cli\``);
  cli = path;
  return cli;
}

/** Runs `footbridge args…` (with `input` on stdin if given) and parses the JSON it prints. */
export function runCli(args, input) {
  return JSON.parse(execFileSync(cliPath(), args, { input, maxBuffer: 256 * 1024 * 1024 }));
}

/** A result's a_max of each method the page's results table shows, by the table's method keys. */
export const METHOD_VALUES = {
  hivoss_sdof: (r) => r.hivoss_sdof.a_max_m_s2,
  hivoss_sdof_without_psi: (r) => r.hivoss_sdof.a_max_without_psi_m_s2,
  hivoss_rs: (r) => r.hivoss_rs.a_max_m_s2,
  gesm: (r) => r.gesm.a_max_m_s2,
  mgesm: (r) => r.mgesm.a_max_m_s2,
};
