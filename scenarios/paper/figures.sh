#!/usr/bin/env bash
# Regenerates every figure of the paper's studies into assets/figures/ (PNG), from the
# scenarios in this directory:
#
#     bash scenarios/paper/figures.sh            # builds flexfly (release) if needed
#     FLEXFLY=/path/to/flexfly bash scenarios/paper/figures.sh
#
# Each line says which figure of Weisshaar & Zeiler (1983) it corresponds to.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/flexfly-target}"
if [ -z "${FLEXFLY:-}" ]; then
  cargo build --release --quiet
  FLEXFLY="$CARGO_TARGET_DIR/release/flexfly"
fi
P=scenarios/paper
OUT="${OUT:-assets/figures}"
mkdir -p "$OUT"
ff() { echo "flexfly $*" >&2; "$FLEXFLY" "$@" > /dev/null; }

# Fig. 3: root locus, case 1, x = 0.45 (coupled solid, uncoupled dashed).
ff locus $P/case1_x045.toml --from 0.05 --to 1.2 --steps 230 --plot $OUT/fig03_locus_case1_x045.png
# Fig. 4: the body-freedom flutter mode at x = 0.45, at the flutter speed.
ff modes $P/case1_x045.toml --speed-ratio 0.8669 --mode pitch --plot $OUT/fig04_flutter_mode_case1_x045.png
# Fig. 5: root locus, case 1, x = 0.33.
ff locus $P/case1_x033.toml --from 0.05 --to 1.2 --steps 230 --plot $OUT/fig05_locus_case1_x033.png
# Figs. 6 and 7: V_F/V_DC, omega_F/omega_0 and V_DA/V_DC against wing position, static margin.
ff sweep $P/case1_x045.toml --set 'name="Case 1 (Figs. 6, 7)"' --param aircraft.wing_position --from 0.25 --to 0.55 --steps 121 \
  --plot $OUT/fig06_07_wing_position_case1.png --csv $OUT/fig06_07_wing_position_case1.csv
# Fig. 8: V_DA/V_DC against static margin (varied by the stabilizer position) at three wing positions.
ff sweep $P/case2_x030.toml --set 'name="Case 2 (Fig. 8)"' --param aircraft.wing_position --from 0.25 --to 0.35 --steps 3 \
  --param2 aircraft.stabilizer_position --from2 -3.0 --to2 0.5 --steps2 141 --plot-static-margin --plot $OUT/fig08_divergence_vs_static_margin.png
# Fig. 9: root loci, case 2, x = 0.30, tail at d = -1.5 and d = -2.0.
ff locus $P/case2_x030.toml --from 0.05 --to 1.2 --steps 230 --plot $OUT/fig09a_locus_case2_x030_d-1.5.png
ff locus $P/case2_x030.toml --set aircraft.stabilizer_position=-2.0 --set 'name="Case 2, x = 0.30, tail d = -2.0 (Fig. 9)"' \
  --from 0.05 --to 1.2 --steps 230 --plot $OUT/fig09b_locus_case2_x030_d-2.0.png
# Figs. 10, 11, 12: instability speeds against stabilizer position, case 2 at x = 0.30, 0.25, 0.35.
for x in 030 025 035; do
  ff sweep $P/case2_x$x.toml --set "name=\"Case 2, x = 0.${x#0} (Figs. 10-12)\"" --param aircraft.stabilizer_position --from -3.0 --to 0.5 --steps 141 \
    --plot $OUT/fig10_12_tail_position_case2_x$x.png --csv $OUT/fig10_12_tail_position_case2_x$x.csv
done
# Beyond the paper: the critical instability over wing and stabilizer position together.
ff sweep $P/case2_x030.toml --set 'name="Case 2 map"' --param aircraft.wing_position --from 0.2 --to 0.55 --steps 71 \
  --param2 aircraft.stabilizer_position --from2 -3.0 --to2 0.5 --steps2 71 --plot $OUT/map_wing_by_tail_case2.png
# A perturbed flight: case 1 at 0.90 V_DC, body-freedom flutter growing from a 0.02 deg pitch.
ff simulate scenarios/case1_x045.toml --quiet --plot $OUT/sim_case1_x045_090.png
echo "figures in $OUT/" >&2

# Not the paper's: the canard flutter-suppression loop of scenarios/control/ (open and closed
# loci, loop margins, a closed-loop run at 1.1 V_F).
C=scenarios/control/case1_canard.toml
ff locus $C --open-loop --from 0.05 --to 1.4 --steps 270 --plot $OUT/control_locus_open.png --set 'name="Case 1, open loop"'
ff locus $C --from 0.05 --to 1.4 --steps 270 --plot $OUT/control_locus_closed.png --set 'name="Case 1, canard loop closed"'
ff margins $C --plot $OUT/control_margins.png
ff simulate $C -q --plot $OUT/control_sim_closed.png
