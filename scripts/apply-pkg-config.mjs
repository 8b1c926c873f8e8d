// Applies pkg-config/ to the npm package wasm-pack built in pkg/: merges
// pkg-config/package.json over pkg/package.json (ours wins) and copies the
// npm README and the licence. Usage: node scripts/apply-pkg-config.mjs [pkgDir]
import { readFileSync, writeFileSync, copyFileSync } from "node:fs";
import { join } from "node:path";

const pkgDir = process.argv[2] ?? "pkg";
const built = JSON.parse(readFileSync(join(pkgDir, "package.json"), "utf8"));
const ours = JSON.parse(readFileSync("pkg-config/package.json", "utf8"));
const merged = { ...built, ...ours };
writeFileSync(join(pkgDir, "package.json"), JSON.stringify(merged, null, 2) + "\n");
copyFileSync("pkg-config/README.md", join(pkgDir, "README.md"));
copyFileSync("pkg-config/LICENSE", join(pkgDir, "LICENSE"));
console.log(`applied pkg-config/ to ${pkgDir}/ (${merged.name}@${merged.version})`);
