# Sourced by scripts/demo: the pass and shot point fields (the paper's CUDA module, issue #18) of the
# built-in 11 v 11 example state (data/states/pass_state.json), under out/pass/. Prints the report's
# section on stdout. Expects $tool.
mkdir -p out/pass
echo
echo "## pass: pass, shot and dribble point fields (the paper's CUDA module)"
echo
echo "The example state (data/states/pass_state.json): 11 v 11 in Division A, blue ours attacking +x,"
echo "robot 6 with the ball in midfield. The 10 cm fields of the playing area; each cell scores in"
echo "[0, 1] (0: excluded or infeasible), the best point of each area marked. Against the"
echo "\`slow-intercept\` profile (2 m/s, 2 m/s², 0.15 s reaction delay) the pass field has feasible lanes;"
echo "against \`default\` (our own limits, no delay) the cheap bounds find none in this crowded frame."
echo
echo '```'
"$tool" heatmap --function pass --state data/states/pass_state.json --opponent slow-intercept --out out/pass
"$tool" heatmap --function shoot --state data/states/pass_state.json --out out/pass
"$tool" heatmap --function dribble --state data/states/pass_state.json --opponent slow-intercept --out out/pass
echo '```'
echo
echo "The pass field's best points (\`--best-points\`):"
echo
echo '```'
"$tool" heatmap --function pass --state data/states/pass_state.json --opponent slow-intercept --out out/pass --best-points
echo '```'
echo
echo "Figures: out/pass/pass.png, out/pass/shoot.png, out/pass/dribble.png (and .svg); the cells with"
echo "their parts in out/pass/{pass,shoot,dribble}.csv; the sidecars (with the best points) in .json."
