// Stamps an assembled site folder with its build id: `node scripts/site-build.mjs DIR`.
// The build id is the SHA-256 (first 16 hex digits) of every file of DIR, each named by its path
// and its own SHA-256, so it changes when any file does and only then. Writes DIR/build.json
// `{build_id, files: [{path, sha256}]}` and puts the same object into DIR/sw.js in place of its
// `const BUILD = ...;` line, so the service worker's cache is named after the build (a new build is a
// new worker script, hence a new install) and it can check every file it precaches against its hash.
// Run it again on a changed copy of a site and that copy gets a new id (the e2e does).
import { createHash } from "node:crypto";
import { readFileSync, readdirSync, writeFileSync } from "node:fs";
import { join, relative, sep } from "node:path";

const WORKER = "sw.js";
const MANIFEST = "build.json";
const BUILD_LINE = /^const BUILD = .*;$/m;

const sha256 = (bytes) => createHash("sha256").update(bytes).digest("hex");

/** Every file under `dir`, as '/'-separated paths relative to it, sorted. */
function filesOf(dir, root = dir) {
  return readdirSync(dir, { withFileTypes: true })
    .flatMap((entry) => (entry.isDirectory() ? filesOf(join(dir, entry.name), root) : [relative(root, join(dir, entry.name)).split(sep).join("/")]))
    .sort();
}

/** The worker as written in www/ (its BUILD line reset), so stamping twice gives the same id. */
function unstampedWorker(source) {
  return source.replace(BUILD_LINE, 'const BUILD = { build_id: "unbuilt", files: [] };');
}

const dir = process.argv[2];
if (!dir) {
  console.error("usage: node scripts/site-build.mjs DIR");
  process.exit(2);
}
const workerPath = join(dir, WORKER);
const worker = unstampedWorker(readFileSync(workerPath, "utf8"));
if (!BUILD_LINE.test(worker)) {
  console.error(`${workerPath}: no "const BUILD = ...;" line to stamp`);
  process.exit(1);
}
// what the worker precaches: every file but itself and the manifest it is stamped with
const files = filesOf(dir)
  .filter((path) => path !== WORKER && path !== MANIFEST)
  .map((path) => ({ path, sha256: sha256(readFileSync(join(dir, path))) }));
const listing = [...files.map((f) => `${f.sha256}  ${f.path}`), `${sha256(worker)}  ${WORKER}`].join("\n");
const build = { build_id: sha256(listing).slice(0, 16), files };
writeFileSync(join(dir, MANIFEST), JSON.stringify(build, null, 1) + "\n");
writeFileSync(workerPath, worker.replace(BUILD_LINE, `const BUILD = ${JSON.stringify(build)};`));
console.log(`${dir}: build ${build.build_id}, ${files.length} files`);
