#!/usr/bin/env python3
"""Sums up one run-ai --matches --json series for tests/bench/strength.sh (issue #19, point 5).

Usage: strength_summary.py LABEL chaser|self < series.json
"""
import json
import math
import sys

RULES = ["stop_speed", "stop_ball_distance", "free_kick_distance", "defender_in_defense_area", "ball_speed", "crash"]


def main() -> None:
    label, target = sys.argv[1], sys.argv[2]
    d = json.load(sys.stdin)
    s = d["summary"]
    n = len(d["matches"])
    fouls = {k: 0 for k in RULES}
    pa = pc = sa = sc = 0
    pos_b = pos_y = 0.0
    for m in d["matches"]:
        for k in RULES:
            fouls[k] += m["fouls"]["blue"][k]
        pa += m["passes"]["blue"]["attempted"]
        pc += m["passes"]["blue"]["completed"]
        sa += m["shots"]["blue"]["attempted"]
        sc += m["shots"]["blue"]["completed"]
        pos_b += m["possession"]["blue"]
        pos_y += m["possession"]["yellow"]
    ours = sum(fouls.values())
    rate = s["win_rate"]
    lo, hi = s["win_rate_ci95"]
    passes = pc / pa if pa else math.nan
    wins, draws, losses = s["wins"], s["draws"], s["losses"]
    print(f"{label}: {n} matches of 120 s: {wins} wins, {draws} draws, {losses} losses; "
          f"win rate {rate:.2f} [{lo:.2f}, {hi:.2f}]; goals {s['goals_for']} : {s['goals_against']}")
    print("  blue fouls: " + ", ".join(f"{k} {v}" for k, v in fouls.items()))
    print(f"  blue passes {pc}/{pa} completed ({100 * passes:.0f} %), shots {sc}/{sa} scored; "
          f"possession blue {100 * pos_b / n:.0f} %, yellow {100 * pos_y / n:.0f} %")
    if target == "chaser":
        met = rate >= 0.9 and ours == 0
        print(f"  target (>= 90 % wins, no foul of ours): {'met' if met else 'NOT met'}")
    else:
        # Against itself most matches are draws: the rate that can be 50 % is that of the decided ones.
        decided = wins / (wins + losses) if wins + losses else math.nan
        met = abs(decided - 0.5) <= 0.15
        print(f"  blue wins {100 * decided:.0f} % of the {wins + losses} decided matches")
        print(f"  target (blue's win rate 50 +- 15 % of the decided matches): {'met' if met else 'NOT met'}")
    print(f"  target (>= 60 % of passes completed): {'met' if passes >= 0.6 else 'NOT met'}")


if __name__ == "__main__":
    main()
