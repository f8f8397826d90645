# Sourced by scripts/demo: the built-in simulator offline on a scripted scene (data/sim/scene.json,
# scene.jsonl: blue 0 dribbles and kicks to yellow 3, whose dribbler catches the ball, yellow 3 chips
# it back, blue 1 and yellow 4 drive about) -> out/sim/. Prints the report's section. Expects $tool.
mkdir -p out/sim
echo
echo "## sim: the built-in simulator offline"
echo
echo "Scene: data/sim/scene.json (placement) and data/sim/scene.jsonl (timed commands), 8 s, seed 1,"
echo "referee off; 4 cameras at 75 Hz with the camera model's noise and faults."
echo
echo '```'
"$tool" sim --place data/sim/scene.json --commands data/sim/scene.jsonl --duration 8 \
  --log out/sim/scene.log.gz --truth out/sim/truth.jsonl --plot out/sim/paths.png
"$tool" sim --place data/sim/scene.json --commands data/sim/scene.jsonl --duration 8 --json >out/sim/summary.json.tmp
mv out/sim/summary.json.tmp out/sim/summary.json
"$tool" log info out/sim/scene.log.gz
echo '```'
echo
echo "Files: out/sim/scene.log.gz (vision, as a receiver logs it), out/sim/truth.jsonl (the true state"
echo "at every capture, log export's schema plus the ball's z), out/sim/paths.png (the paths on the field)."
