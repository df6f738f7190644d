#!/usr/bin/env bash
# The main job: builds mintime, reproduces paper 003 (flexible-arm time-optimal PD) and writes its
# table, records (JSON), responses (CSV) and figures (PNG) to results/fanni/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MINTIME_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh"
cd "$root"
"$build/apps/mintime/mintime" reproduce fanni --out results/fanni --json results/fanni.json
