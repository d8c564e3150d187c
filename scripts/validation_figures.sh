#!/usr/bin/env bash
# Regenerates docs/validation.md and its figures (docs/figures) from the built-in cases: a thin
# wrapper of scripts/validation_report.py (arguments are passed on, e.g. --jobs 2 or --smoke
# --out DIR). Needs a build (scripts/setup.sh) and Debian's python3-matplotlib.
set -euo pipefail
cd "$(dirname "$0")/.."
exec /usr/bin/python3 scripts/validation_report.py --bin build/rotorad --out docs "$@"
