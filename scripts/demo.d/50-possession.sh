# Sourced by scripts/demo: ball possession of the built-in example state (a Fig. 7-like frame, 11 v 11)
# and the timeline of the sample log, under out/possession/. Prints the report's section on stdout. Expects $tool.
mkdir -p out/possession
echo
echo "## possession: which team gets the ball (the paper's Fig. 7)"
echo
echo "The built-in example state (\`ssltool possession --example\`): 11 v 11 in Division A, blue ours, a"
echo "ball passed through midfield; the opponent profile \`default\` (our limits, no reaction delay)."
echo
echo '```'
"$tool" possession --example --frame-plot 0 out/possession/frame.png
"$tool" possession --example --frame-plot 0 out/possession/frame.svg >/dev/null
"$tool" possession --example --json --all-robots >out/possession/verdict.json.tmp &&
  mv out/possession/verdict.json.tmp out/possession/verdict.json
echo '```'
echo
echo "Against a slower team that only intercepts and reacts 0.15 s late (\`--opponent slow-intercept\`):"
echo
echo '```'
"$tool" possession --example --opponent slow-intercept
echo '```'
echo
echo "The sample log (data/logs/sample.log.gz, 15 s of 11 v 11), blue ours, through the tracker"
echo "(\`possession --log\`); the verdict per tracked frame, the timeline and the frame at t = 5 s:"
echo
echo '```'
"$tool" possession --team blue --log data/logs/sample.log.gz --output out/possession/sample-verdicts.jsonl \
  --timeline out/possession/timeline.csv --timeline-plot out/possession/timeline.png --frame-plot 5 out/possession/sample-frame.png
echo '```'
echo
echo "Figures: out/possession/frame.png (and .svg), out/possession/timeline.png, out/possession/sample-frame.png;"
echo "the example's verdict with every robot's times in out/possession/verdict.json; the timeline in"
echo "out/possession/timeline.csv."
