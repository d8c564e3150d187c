#!/usr/bin/env bash
# Regenerates the figures (and prints the tables) of docs/validation.md from the built-in cases.
# Needs a build (scripts/setup.sh) and Debian's python3-matplotlib. The tables printed here are
# the ones pasted into docs/validation.md; issue 8 turns this into one command that writes the
# whole page.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/rotorad
[ -x "$BIN" ] || { echo "run scripts/setup.sh first ($BIN missing)" >&2; exit 1; }
PY=/usr/bin/python3
echo "## figure 26"; $PY scripts/figure26_blade_response.py "$BIN" 0.3
echo "## figures 27-31"; $PY scripts/figure27_air_resonance.py "$BIN" docs/figures
echo "## figure 32"; build/flat_wake_profile > docs/figures/figure32_downwash.csv && $PY scripts/figure32_downwash.py docs/figures/figure32_downwash.csv
echo "## figure 33"; $PY scripts/figure33_trim_sweep.py "$BIN" docs/figures
echo "## figures 34-41"; $PY scripts/figure34_step_responses.py "$BIN" docs/figures
echo "## figures 42-45"; $PY scripts/figure42_body_model.py "$BIN" docs/figures
