# Sourced by scripts/demo: one match on the built-in simulator with its referee (issue #19): the
# ssltool AI (blue) against chaser (yellow), 60 s, Division B -> out/run-ai/. Prints the report's
# section. Expects $tool.
mkdir -p out/run-ai
echo
echo "## run-ai: a match on the built-in simulator"
echo
echo "ssltool (blue) against chaser (yellow), 60 s, seed 1, Division B, the built-in referee; each team"
echo "sees the match through its own tracker fed by the simulated vision."
echo
echo '```'
"$tool" run-ai --blue ssltool --yellow chaser --duration 60 --seed 1 --division B \
  --record out/run-ai/match.log.gz --report out/run-ai/report.json --plot out/run-ai/match.png
echo '```'
echo
echo "Files: out/run-ai/report.json (score, possession, passes and shots, fouls by kind, the AIs' frame times,"
echo "every kick), out/run-ai/match.png (the paths, passes, shots and goals), out/run-ai/match.log.gz"
echo "(vision and referee as a team's receiver logs them; \`ssltool log info\`, \`possession --log\` read it)."
