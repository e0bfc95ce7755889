#!/usr/bin/env bash
# Regenerates every committed figure in assets/figures/ from the bundled scenarios with the CLI
# (docs/gallery.md lists them with the command that makes each):
#
#     bash assets/figures/make_gallery.sh              # builds flexfly (release) if needed
#     FLEXFLY=/path/to/flexfly bash assets/figures/make_gallery.sh
#     OUT=/tmp/gallery bash assets/figures/make_gallery.sh   # somewhere else, to compare
#
# The paper's studies (Figs. 3-12, the map, the canard loop) are scenarios/paper/figures.sh,
# run from here with the same OUT; this script adds the figures of the other analyses.
set -euo pipefail
cd "$(dirname "$0")/../.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/flexfly-target}"
if [ -z "${FLEXFLY:-}" ]; then
  cargo build --release --quiet
  FLEXFLY="$CARGO_TARGET_DIR/release/flexfly"
fi
export FLEXFLY
OUT="${OUT:-assets/figures}"
export OUT
mkdir -p "$OUT"
ff() { echo "flexfly $*" >&2; "$FLEXFLY" "$@" > /dev/null; }

bash scenarios/paper/figures.sh

# compare: quasi-steady against unsteady loci, and the three theories over the wing position.
ff compare scenarios/case1_x045.toml --plot "$OUT/compare_case1.png"
ff compare scenarios/case1_x045.toml --sweep aircraft.wing_position --sweep-from 0.2 --sweep-to 0.6 \
  --sweep-steps 21 --plot "$OUT/compare_sweep_case1.png"
# identify: the stabilization diagram of a noisy free decay at 0.8 V_DC (the record is an input,
# made in a temporary directory and removed).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ff simulate scenarios/flight_080_decaying.toml --csv "$tmp/run.csv" -q --set measurement.noise=0.02
ff identify "$tmp/run.csv" --columns plunge_ft,pitch_deg,tip_deflection_ft \
  --against scenarios/flight_080_decaying.toml --plot "$OUT/stabilization_case1.png"
# flight-test: free decays, then turbulence records (NExT-ERA).
ff flight-test scenarios/flight_080_decaying.toml --speeds 0.4,0.5,0.6,0.7,0.78 \
  --plot "$OUT/flight_test_case1.png"
ff flight-test scenarios/case1_x045.toml --speeds 0.4334,0.5201,0.6068,0.6935,0.7802 --turbulence 5 \
  --seed 3 --duration 600 --plot "$OUT/flight_test_turbulence.png"
# margins: the canard loop's return ratio at six speeds, Bode and Nyquist.
ff margins scenarios/control/case1_canard.toml --steps 6 --bode "$OUT/control_bode.png" \
  --nyquist "$OUT/control_nyquist.png"
# gust-loads: the CS-25 tuned discrete gust over 30 .. 350 ft.
ff gust-loads scenarios/gust_1cos.toml --plot "$OUT/gust_loads_case1.png"
echo "gallery in $OUT/" >&2
