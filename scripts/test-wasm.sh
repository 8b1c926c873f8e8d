#!/usr/bin/env bash
# Runs tests/web.rs and tests/web_timedomain.rs under wasm-bindgen-test in Node (`node`) or in headless
# Chromium (`chrome`), and fails unless tests really ran there: a runner that
# silently skips (as `wasm-pack test --headless --chrome` does) must not pass.
set -euo pipefail
where=${1:?usage: scripts/test-wasm.sh node|chrome}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
if [[ $where == chrome ]]; then
  export WASM_BINDGEN_USE_BROWSER=1 CHROMEDRIVER=${CHROMEDRIVER:-/usr/bin/chromedriver}
fi
${CARGO:-cargo} test --target wasm32-unknown-unknown --test web --test web_timedomain 2>&1 | tee "$log"
grep -Eq '^test result: ok\. [1-9][0-9]* passed' "$log" || { echo "error: no wasm test ran ($where)" >&2; exit 1; }
if [[ $where == chrome ]]; then
  grep -q 'Running headless tests in Chrome' "$log" || { echo "error: the tests did not run in Chromium" >&2; exit 1; }
else
  grep -q 'Running headless tests in Chrome' "$log" && { echo "error: expected Node, ran in Chromium" >&2; exit 1; }
fi
echo "wasm tests ran in $where"
