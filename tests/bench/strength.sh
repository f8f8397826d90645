#!/usr/bin/env bash
# Issue #19, point 5: the ssltool AI's strength on the built-in simulator (a benchmark, not a ctest
# test). Plays, with build/bin/ssltool run-ai --matches N --duration 120 --seed 1 --jobs 0:
#   ssltool (blue) against chaser in Division B and in Division A, and ssltool against itself (B),
# and prints for each: wins/draws/losses with the win rate and its 95 % interval, goals, blue's fouls
# by kind, its passes and shots (completed/attempted), the possession shares, and whether issue
# #19's targets hold: >= 90 % wins against chaser with no foul of ours of point 3's kinds, a win
# rate of 50 +- 15 % against itself, >= 60 % of the passes completed.
# Usage: tests/bench/strength.sh [N (default 50)] [ssltool binary (default build/bin/ssltool)]
# Needs python3 (for the JSON). Exit 0 whatever the figures: they are what the README quotes.
set -euo pipefail
N="${1:-50}"
TOOL="${2:-build/bin/ssltool}"
[ -x "$TOOL" ] || { echo "strength.sh: no $TOOL (build first)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "strength.sh: needs python3" >&2; exit 2; }

run() {  # run LABEL DIVISION YELLOW TARGET (chaser: 0.9 wins; self: 0.5 +- 0.15)
  local label="$1" division="$2" yellow="$3" target="$4" t0=$SECONDS
  "$TOOL" run-ai --blue ssltool --yellow "$yellow" --division "$division" --duration 120 --seed 1 \
    --matches "$N" --jobs 0 --json |
    python3 "$(dirname "$0")/strength_summary.py" "$label" "$target"
  echo "  wall $((SECONDS - t0)) s"
}

run "ssltool v chaser, Division B" B chaser chaser
run "ssltool v chaser, Division A" A chaser chaser
run "ssltool v ssltool, Division B" B ssltool self
