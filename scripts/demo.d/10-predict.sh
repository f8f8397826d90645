# Sourced by scripts/demo: named pursuit scenarios, their JSON with trajectories under out/predict/.
# Prints the report's section on stdout. Expects $tool.
mkdir -p out/predict
echo
echo "## predict: ball pursuit (the paper's Algorithm 1)"
echo
echo "Ball at (0, 0) rolling along +y at 1.5 m/s (the paper's Fig. 6 case, 0.8 m/s for the last);"
echo "robot at rest. Default parameters. Each scenario's JSON, with the robot's planned trajectory"
echo "every 10 ms, is in out/predict/NAME.json."
while read -r name robot ball_vel mode; do
  "$tool" predict --json --trajectory --mode "$mode" --ball-pos 0,0 --ball-vel "$ball_vel" \
    --robot-pos "$robot" --robot-vel 0,0 >"out/predict/$name.json.tmp"
  mv "out/predict/$name.json.tmp" "out/predict/$name.json"
  echo
  echo "### $name: robot at ($robot), --mode $mode"
  echo '```'
  "$tool" predict --mode "$mode" --ball-pos 0,0 --ball-vel "$ball_vel" --robot-pos "$robot" --robot-vel 0,0
  echo '```'
done <<'SCENARIOS'
behind 0,-1 0,1.5 pursuit
in-front 0,1 0,1.5 pursuit
beside 1,0 0,1.5 pursuit
in-front-best 0,1 0,1.5 best
ball-stops-first -3,-3 0,0.8 pursuit
SCENARIOS
