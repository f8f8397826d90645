# Sourced by scripts/demo: the paper's Fig. 6 pursuit-time maps under out/heatmap/.
# Prints the report's section on stdout. Expects $tool.
echo
echo "## heatmap: pursuit-time maps (the paper's Fig. 6)"
echo
echo "Ball at (0, 0) rolling along +y at 0.5 and 1.5 m/s, robot at rest in every cell; lighter = shorter."
echo
echo '```'
"$tool" heatmap --out out/heatmap
echo '```'
echo
echo "Figures: out/heatmap/pursuit_vx0.00_vy0.50.png and out/heatmap/pursuit_vx0.00_vy1.50.png (and .svg, .csv, .json)."
