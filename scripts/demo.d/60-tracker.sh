# Sourced by scripts/demo: the sample log (data/logs/sample.log.gz) summarised and tracked into
# world states, under out/tracker/. Prints the report's section on stdout. Expects $tool.
mkdir -p out/tracker
echo
echo "## log and the tracker: from camera detections to world states"
echo
echo "The sample log (the scripted scene of issue #8 through 4 cameras at 75 Hz, referee and geometry):"
echo '```'
"$tool" log info data/logs/sample.log.gz
echo '```'
echo
echo "Tracked into one world state a frame (out/tracker/states.jsonl, the schema possession reads),"
echo "and the raw detections (out/tracker/raw.jsonl):"
echo '```'
"$tool" log export data/logs/sample.log.gz --jsonl --output out/tracker/states.jsonl 2>&1
"$tool" log export data/logs/sample.log.gz --jsonl --raw --output out/tracker/raw.jsonl 2>&1
echo '```'
