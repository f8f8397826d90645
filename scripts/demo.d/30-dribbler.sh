# Sourced by scripts/demo: the paper's Fig. 2 and the metrics table under out/dribbler/.
# Prints the report's section on stdout. Expects $tool.
mkdir -p out/dribbler
echo
echo "## dribbler-sim: the 2-DOF dribbler model (the paper's Fig. 2, Table 1)"
echo
echo '```'
"$tool" dribbler-sim --plot out/dribbler/fig2.png --csv out/dribbler/fig2.csv
"$tool" dribbler-sim --plot out/dribbler/fig2.svg >/dev/null
"$tool" dribbler-sim --json >out/dribbler/metrics.json.tmp && mv out/dribbler/metrics.json.tmp out/dribbler/metrics.json
echo '```'
echo
echo "Figure: out/dribbler/fig2.png (and .svg); every step in out/dribbler/fig2.csv; metrics in out/dribbler/metrics.json."
