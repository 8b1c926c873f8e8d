#!/usr/bin/env bash
# Runs the wasm tests under wasm-bindgen-test and fails unless tests really ran
# where asked: a runner that silently skips (as `wasm-pack test --headless
# --chrome` does) must not pass.
#   node    tests/web.rs and tests/web_timedomain.rs in Node
#   chrome  the same in headless Chromium (WASM_BINDGEN_USE_BROWSER=1)
#   worker  tests/web_worker.rs in a dedicated Web Worker in headless Chromium
#           (WASM_BINDGEN_USE_DEDICATED_WORKER=1); the test checks its global
#           scope and logs it, and this script checks that line
set -euo pipefail
where=${1:?usage: scripts/test-wasm.sh node|chrome|worker}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
tests=(--test web --test web_timedomain)
case $where in
  node) ;;
  chrome) export WASM_BINDGEN_USE_BROWSER=1 CHROMEDRIVER=${CHROMEDRIVER:-/usr/bin/chromedriver} ;;
  worker)
    export WASM_BINDGEN_USE_DEDICATED_WORKER=1 CHROMEDRIVER=${CHROMEDRIVER:-/usr/bin/chromedriver}
    tests=(--test web_worker -- --nocapture) ;;
  *) echo "usage: scripts/test-wasm.sh node|chrome|worker" >&2; exit 2 ;;
esac
${CARGO:-cargo} test --target wasm32-unknown-unknown "${tests[@]}" 2>&1 | tee "$log"
grep -Eq '^test result: ok\. [1-9][0-9]* passed' "$log" || { echo "error: no wasm test ran ($where)" >&2; exit 1; }
if [[ $where == node ]]; then
  grep -q 'Running headless tests in Chrome' "$log" && { echo "error: expected Node, ran in Chromium" >&2; exit 1; }
else
  grep -q 'Running headless tests in Chrome' "$log" || { echo "error: the tests did not run in Chromium" >&2; exit 1; }
fi
if [[ $where == worker ]]; then
  grep -q 'ran in DedicatedWorkerGlobalScope' "$log" || { echo "error: the test did not run in a dedicated worker" >&2; exit 1; }
fi
echo "wasm tests ran in $where"
