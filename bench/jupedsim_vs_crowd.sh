#!/usr/bin/env bash
# Runs JuPedSim 1.4.2's SocialForceModel and our crowd engine side by side on
# the paper's scenario (B 2.7 m, rho 0.3 and 1.5), one core each, and prints
# simulated agent-seconds per CPU-second. Installs jupedsim==1.4.2 from PyPI
# into a virtualenv (default bench/.venv; VENV=... to choose).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
venv="${VENV:-$here/.venv}"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
"$venv/bin/python" -c "import jupedsim" 2>/dev/null || "$venv/bin/pip" install -q "jupedsim==1.4.2"
for rho in 0.3 1.5; do
  "$venv/bin/python" "$here/jupedsim_corridor.py" 2.7 "$rho" "${SIMULATED_S:-60}"
done
cd "$here/.." && cargo bench --bench crowd
