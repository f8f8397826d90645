# Sourced by scripts/demo: the trackline experiment (Fig. 5) and a calibration of a generated log,
# under out/imu/. Prints the report's section on stdout. Expects $tool.
mkdir -p out/imu
echo
echo "## imu-calib: IMU-to-vision yaw calibration and the trackline experiment (the paper's Fig. 5)"
echo
echo "Trackline (parameters: the trackline section of data/params):"
echo '```'
"$tool" imu-calib --trackline-sim --plot out/imu/trackline.png
"$tool" imu-calib --trackline-sim --plot out/imu/trackline.svg >/dev/null
echo '```'
echo
echo "A generated 60 s log of three robots (out/imu/log.csv) with its truth, then its calibration:"
echo '```'
"$tool" imu-calib --generate-log out/imu/log.csv
"$tool" imu-calib --input out/imu/log.csv --plot out/imu/delta.png --write-params out/imu/calib.json
echo '```'
echo
echo "Figures: out/imu/trackline.png, out/imu/delta.png; calibration for flash: out/imu/calib.json."
