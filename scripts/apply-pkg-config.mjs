// Applies pkg-config/ to the npm package wasm-pack built in pkg/: merges
// pkg-config/package.json over pkg/package.json (ours wins), copies the
// npm README and the licence, and puts the embeddable element in pkg/embed/:
// www/footbridge-calculator.js with every module, stylesheet and vendored file
// it reaches (followed from its imports and its `new URL("…", import.meta.url)`s),
// at the same places relative to it as in the site, so it runs unchanged; the
// page's wasm build it imports (pkg-page/footbridge_crowd.js) is answered by the
// package's own. Usage, from the repository: node scripts/apply-pkg-config.mjs [pkgDir]
import { readFileSync, writeFileSync, copyFileSync, mkdirSync, rmSync } from "node:fs";
import { join, dirname, posix } from "node:path";

const pkgDir = process.argv[2] ?? "pkg";
const built = JSON.parse(readFileSync(join(pkgDir, "package.json"), "utf8"));
const ours = JSON.parse(readFileSync("pkg-config/package.json", "utf8"));
const merged = { ...built, ...ours };
writeFileSync(join(pkgDir, "package.json"), JSON.stringify(merged, null, 2) + "\n");
copyFileSync("pkg-config/README.md", join(pkgDir, "README.md"));
copyFileSync("pkg-config/LICENSE", join(pkgDir, "LICENSE"));

/** The element's module, relative to the site (www/) and to pkg/embed/. */
const ELEMENT = "footbridge-calculator.js";
/** The page's wasm build, which the element's core/core.js imports. */
const PAGE_CORE = "pkg-page/footbridge_crowd.js";
/** In the package, PAGE_CORE is the package's own build, two folders up from pkg/embed/pkg-page/. */
const PAGE_CORE_IN_PACKAGE = `// The page's core in the npm package: the package's own build, which finds its wasm beside itself.
export * from "../../footbridge_crowd.js";
export { default } from "../../footbridge_crowd.js";
`;

/** A site path's source: the vendored files come from npm (as the Makefile's site target copies them). */
const source = (path) => (path.startsWith("vendor/") ? join("node_modules/uplot/dist", path.slice("vendor/".length)) : join("www", path));

/** The relative paths a module refers to: `from "./x.js"`, `import "./x.js"`, `import("./x.js")`, `new URL("./x.css", import.meta.url)`. */
function references(text) {
  return [...text.matchAll(/(?:\bimport\s*\(|\bfrom|\bimport|\bnew URL\()\s*"(\.{1,2}\/[^"]+)"/g)].map((m) => m[1]);
}

/** Every site path the element reaches, itself first. */
function reachable() {
  const seen = new Set([ELEMENT]);
  const queue = [ELEMENT];
  while (queue.length) {
    const path = queue.shift();
    if (path === PAGE_CORE || !path.endsWith(".js")) continue;
    for (const ref of references(readFileSync(source(path), "utf8"))) {
      const target = posix.normalize(posix.join(posix.dirname(path), ref));
      if (target.startsWith("../")) throw new Error(`${path} refers to ${ref}, outside the site`);
      if (!seen.has(target)) {
        seen.add(target);
        queue.push(target);
      }
    }
  }
  return [...seen];
}

const embedDir = join(pkgDir, "embed");
rmSync(embedDir, { recursive: true, force: true });
const files = reachable();
for (const path of files) {
  mkdirSync(dirname(join(embedDir, path)), { recursive: true });
  if (path === PAGE_CORE) writeFileSync(join(embedDir, path), PAGE_CORE_IN_PACKAGE);
  else copyFileSync(source(path), join(embedDir, path));
}
copyFileSync("node_modules/uplot/LICENSE", join(embedDir, "vendor/uPlot.LICENSE"));
console.log(`applied pkg-config/ to ${pkgDir}/ (${merged.name}@${merged.version}); ${files.length} files of the element in ${embedDir}/`);
