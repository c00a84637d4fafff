#!/usr/bin/env bash
# The main job: installs what is missing, builds flexgraph (Release) and runs
# the paper's O-ring scenes (Section III): the optimised path, which seats the
# ring around the cylinder, and the plain straight path, which fails. For each
# run it writes output/oring_<case>/summary.json ("success" and its margins),
# VTK frames (ParaView: ring.pvd), the hands' force log, rendered snapshot
# frames (frames/frame_NNNNNN.png, off-screen OpenGL) with their labelled film
# strip (a)-(g) as in Fig. 3 (film_strip.png), and the matplotlib views
# (snapshots.png); output/fig5.png compares the vertical hand forces (Fig. 5).
# Then the ChompPlanner refines a sketched path for the beam ring and its plan
# is replayed in the straight path's world (output/oring_chomp/).
# Then the Section IV loop on the tetrahedral ring: the TrajectoryOptimizer
# plans the insertion (output/oring_tetra/plan.json and plan.report.json), the
# plan is replayed in dynamics, grasps released at 1.2 s, and the run reports
# whether the ring stays seated (output/oring_tetra/summary.json, its frames
# and film_strip.png).
set -euo pipefail
cd "$(dirname "$0")/.."

tools/install-deps.sh
cmake --preset release
cmake --build --preset release --target flexgraph

flexgraph=build/release/tools/flexgraph/flexgraph
# Prints one run's outcome: success and the RingPlacementCriterion's margins.
report_success() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
r = s["results"]["/root/ring/seated"]
print(f"{sys.argv[2]}: success = {str(s['success']).lower()}; margin below the top face "
      f"{1e3 * r['belowTopMargin']:.2f} mm, winding number {r['windingNumber']:.3f}; "
      f"{s['steps']} steps, {s['newtonIterations']['total']} Newton iterations, {s['wallTime']:.2f} s wall")
PY
}

for case in success failure; do
  output=output/oring_$case
  "$flexgraph" run scenes/paper/oring_beam_$case.xml --steps 450 --output "$output" \
    --snapshots "$output/frames" --at-times 0,0.75,1.5,2,2.5,3,4.5
  tools/film-strip.py --folder "$output/frames" --steps 0 75 150 200 250 300 450 --dt 0.01 --columns 4 \
    --title "O-ring, $case case (scenes/paper/oring_beam_$case.xml)" --output "$output/film_strip.png"
  tools/plot-snapshots.py "$output/ring.pvd" --times 0 1 2 3 4.5 --cylinder 0 0 -0.03 0.025 0.06 \
    --highlight 10 30 --title "O-ring, $case case (scenes/paper/oring_beam_$case.xml)" \
    --output "$output/snapshots.png"
  report_success "$output/summary.json" "$case"
done
tools/plot-hand-forces.py --run success=output/oring_success/hand_forces.csv \
  --run failure=output/oring_failure/hand_forces.csv --hand left --component fz --output output/fig5.png

# Section III's planner: CHOMP refines a coarse sketch (horizontal, then vertical)
# on the beam ring; its plan is replayed in the straight path's world.
output=output/oring_chomp
"$flexgraph" plan scenes/paper/oring_beam_chomp.xml --output "$output/plan.json" --quiet
"$flexgraph" run scenes/paper/oring_beam_failure.xml --steps 450 --trajectory "$output/plan.json" --output "$output" \
  --snapshots "$output/frames" --at-times 0,0.75,1.5,2,2.5,3,4.5
tools/film-strip.py --folder "$output/frames" --steps 0 75 150 200 250 300 450 --dt 0.01 --columns 4 \
  --title "O-ring, the CHOMP plan replayed (scenes/paper/oring_beam_chomp.xml)" --output "$output/film_strip.png"
report_success "$output/summary.json" "chomp plan"

# Section IV: plan the tetrahedral ring's insertion, replay the plan in dynamics.
output=output/oring_tetra
"$flexgraph" plan scenes/paper/oring_tetra_plan.xml --output "$output/plan.json" --quiet
/usr/bin/python3 - "$output/plan.report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
f = r["final"]
print(f"tetra plan: converged = {str(r['converged']).lower()} in {f['iteration']} Newton iterations, "
      f"{r['seconds']:.2f} s; largest penetration {1e6 * f['maxPenetration']:.2f} um")
PY
"$flexgraph" run scenes/paper/oring_tetra_replay.xml --steps 200 --trajectory "$output/plan.json" --output "$output" \
  --snapshots "$output/frames" --at-times 0,0.3,0.55,0.6,0.65,0.8,1.2,2
tools/film-strip.py --folder "$output/frames" --steps 0 30 55 60 65 80 120 200 --dt 0.01 --columns 4 \
  --title "Tetrahedral O-ring, the planned insertion replayed (scenes/paper/oring_tetra_replay.xml)" \
  --output "$output/film_strip.png"
report_success "$output/summary.json" "tetra replay"
