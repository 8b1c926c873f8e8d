#!/usr/bin/env bash
# Writes the CLI's JSON for every examples/*.json into OUT_DIR: assess, assess --spectra,
# chart, and simulate with 2 runs (each example as given, and with the agent-based crowd
# on a 120-s record); and for every validation case with an input (tests/cases/*.json) assess,
# assess --spectra and chart. Two snapshots of two builds compare with `diff -r`: a change
# of layout must leave them byte-identical.
#   scripts/cli-snapshot.sh path/to/footbridge OUT_DIR
set -euo pipefail
bin=$1 out=$2
cd "$(dirname "$0")/.."
mkdir -p "$out"
for example in examples/*.json; do
  name=$(basename "$example" .json)
  # the assessment document: the example less the simulation's own fields
  python3 -c 'import json, sys
doc = json.load(open(sys.argv[1]))
for key in ("traffic", "runs", "seed", "duration_s", "lateral_force_amplitude_n",
            "lateral_feedback_n_s_m"): doc.pop(key, None)
print(json.dumps(doc))' "$example" > "$out/$name.assess.input.json"
  # an input refused is compared by its error line
  "$bin" assess "$out/$name.assess.input.json" > "$out/$name.assess.json" 2>&1 || true
  "$bin" assess "$out/$name.assess.input.json" --spectra > "$out/$name.spectra.json" 2>&1 || true
  "$bin" chart "$out/$name.assess.input.json" --from 1 --to 5 --points 41 \
    > "$out/$name.chart.json" 2>&1 || true
  for traffic in given crowd; do
    python3 - "$example" "$traffic" > "$out/$name.simulate-$traffic.input.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
doc["runs"] = 2
if sys.argv[2] == "crowd":
    doc["traffic"] = {"model": "crowd"}
    doc["duration_s"] = 120
print(json.dumps(doc))
PY
    "$bin" simulate "$out/$name.simulate-$traffic.input.json" --quiet \
      > "$out/$name.simulate-$traffic.json" 2>&1 || true
  done
done
for case in tests/cases/*.json; do
  name=case-$(basename "$case" .json)
  # a case checked by a native test alone has no assessment input
  grep -q '"input"' "$case" || continue
  python3 -c 'import json, sys; print(json.dumps(json.load(open(sys.argv[1]))["input"]))' \
    "$case" > "$out/$name.assess.input.json"
  "$bin" assess "$out/$name.assess.input.json" > "$out/$name.assess.json" 2>&1 || true
  "$bin" assess "$out/$name.assess.input.json" --spectra > "$out/$name.spectra.json" 2>&1 || true
  "$bin" chart "$out/$name.assess.input.json" --from 1 --to 5 --points 41 \
    > "$out/$name.chart.json" 2>&1 || true
done
echo "snapshot of $(ls "$out" | wc -l) files in $out"
