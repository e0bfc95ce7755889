#!/usr/bin/env python3
"""Golden-output check: every flexfly command on every bundled scenario, against stored outputs.

Usage:
    python tests/golden/golden.py BIN            # run every case, compare with tests/golden/expected
    python tests/golden/golden.py BIN --record   # (re)write tests/golden/expected from BIN
Options: --only SUBSTR (repeatable; only cases whose name contains it), --jobs N (default 2),
--keep (leave the temporary run directory), --rtol X (default 1e-12; 0 demands equality),
--list (print the cases and exit).

Each case runs BIN in its own temporary directory holding the symlinks `scenarios` and `tests`
to the repository's, so every path the command sees or prints is relative and the same on
every machine. A case may first run setup steps (files written, or BIN runs whose outputs it
reads: the shards that `merge` joins, the CSV that `identify` reads); those are inputs, not
compared. For each case the check compares:
  - the exit code (exactly);
  - stdout and stderr: JSON (when the case passes --json or prints a sweep/merge JSON) as JSON,
    anything else as text;
  - every output file, and that no other file appears (a failing command must write nothing):
      .json  as JSON; .csv as CSV; .toml (export-model) as text;
      .npz   array by array (names, dtypes and shapes exact, values numerically);
      .rrd   decoded with the Rerun SDK (rerun.experimental.RrdReader) into, per entity path,
             its static components and its rows on every timeline, sorted by the timelines'
             values; stored decoded (tests/golden/expected/<case>/out/<name>.rrd.json.gz, gzipped) and
             compared as JSON: every scalar, transform, point, strip, color and text;
      .png/.svg plots: only produced, non-empty and of the right type (not stored).
Comparison rules:
  - JSON: the same keys in the same order, the same list lengths, the same value types; floats
    within rtol (relative, of the larger magnitude, plus an absolute floor ATOL = 1e-300 so that
    exact zeros compare); NaN equals only NaN, infinities only the same infinity; integers,
    booleans and null exactly; strings as text (below).
  - CSV: the header exactly, the same number of rows and of cells in each row; a cell that
    parses as a float (with a '.', an exponent, nan or inf) numerically as above, any other
    cell (integers included) as text.
  - Text (stdout, stderr, TOML, strings): split into numbers and the text between them. A
    number is a decimal float (digits with a '.' and/or an exponent, optionally signed) not
    glued to a preceding letter, digit, '_' or '.'; it compares numerically as above. Integers
    and all other text (words, identifiers like x045 or dop853, hex digests, whitespace,
    punctuation) compare byte for byte. Line by line: the same number of lines.
Normalizations (the only ones; found by running every case twice and diffing, then once more
with RAYON_NUM_THREADS=1 and =8: after them every output is bit for bit the same):
  N1. .rrd: the `log_time` timeline (wall clock at logging) is dropped from every row.
  N2. .rrd: the static component `RecordingInfo:start_time` of `/__properties` (wall clock at
      the recording's start) is dropped.
  N3. .rrd: the `rerun.controls.RowId` column (a fresh time-based id per row) is dropped after
      being used to keep rows of equal timeline values in logging order; the chunk structure
      (how rows are batched, an SDK detail) is not compared, only the rows.
  No normalization of stdout, stderr, CSV, JSON, TOML or npz is needed: no command prints an
  elapsed time, a wall-clock time, a thread count or an absolute path (the runs use relative
  paths, see above), and the progress bars are drawn only on a terminal.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
EXPECTED = os.path.join(HERE, "expected")
ATOL = 1e-300
RTOL = 1e-12
MAX_REPORTS_PER_FILE = 8
PLOT_EXT = (".png", ".svg")

# --------------------------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------------------------

# Scenario short names (case-name stems) -> path relative to the repository root.
TOP = ["bench_086", "case1_x033", "case1_x045", "case1_x045_unsteady", "case2_x025",
       "case2_x030_d-1.5", "case2_x030_d-2.0", "case2_x035", "dryden", "flight_080_decaying",
       "flight_088_flutter", "gust_1cos", "lag_section", "typical_section"]
PAPER = ["case1_x033", "case1_x045", "case2_x025", "case2_x030", "case2_x035"]
SCEN = {s: f"scenarios/{s}.toml" for s in TOP}
SCEN.update({f"paper-{s}": f"scenarios/paper/{s}.toml" for s in PAPER})
SCEN["control-case1_canard"] = "scenarios/control/case1_canard.toml"
# The model files themselves are not scenarios: every command refuses them (exit 2, a message).
MODELS = {f"models-{s}": f"scenarios/models/{s}.toml" for s in ["lag_section", "typical_section"]}
MODEL_SCEN = {"lag_section", "typical_section"}  # scenarios flying a model file
FT_JSON = {"case1_x045", "case1_x045_unsteady", "case2_x030_d-2.0", "lag_section", "typical_section", "models-lag_section"}
QUIET = {"compare", "turbulence", "sweep", "simulate"}  # commands with -q


def sweep_axis(stem):
    """A small 1-D sweep per scenario: wing position for the paper aircraft, density for a model."""
    if stem in MODEL_SCEN:
        return ["--param", "flight.density", "--from", "0.9", "--to", "1.5", "--steps", "4"]
    return ["--param", "aircraft.wing_position", "--from", "0.3", "--to", "0.5", "--steps", "4"]


def case(name, argv, files=(), setup=(), stdout=None, env=None):
    """argv: the flexfly arguments; files: output files the command writes (in its directory);
    setup: steps run first, each ("run", [args]) or ("write", name, text); stdout: "json" or
    "text" (default: json when --json is among the arguments or the command prints JSON);
    env: environment variables set for the command."""
    if stdout is None:
        stdout = "json" if "--json" in argv else "text"
    c = {"name": name, "argv": list(argv), "files": list(files), "setup": list(setup), "stdout": stdout}
    if env:
        c["env"] = dict(env)
    return c


# gust-loads-case2_x025-200hz: with 200 Hz output dopri5's stiffness test once stopped
# several gradients of case 2 at x = 0.25 (a stable aircraft; the test is off now).


# A scenario exercising every gust type not in the bundled scenarios (sharp-edged, sine chirp,
# von Karman, table) on the unsteady paper aircraft (Kussner gust lags), written by setup.
GUST_TABLE = "t,w_g\n0.0,0.0\n0.05,2.0\n0.1,-1.0\n0.2,0.5\n0.3,0.0\n"
GUST_SCENARIO = """name = "golden: every gust type on the unsteady case 1 at 0.80 V_DC"
units = "us"
[aircraft]
sweep_deg = -30.0
mass_ratio = 0.11
fuselage_gyration = 0.61
semichord = 0.1453
semi_span = 15.0
bending_frequency = 68.0
mass_per_area = 3.8
wing_position = 0.45
stabilizer_position = 0.3
stabilizer_effectiveness = 0.17
[flight]
speed_ratio = 0.8
[aerodynamics]
theory = "unsteady"
[[gust]]
type = "sharp_edged"
start = 0.1
amplitude = 3.0
duration = 0.2
[[gust]]
type = "sine"
start = 0.3
amplitude = 2.0
frequency = 10.0
frequency_end = 60.0
duration = 0.6
[[gust]]
type = "von_karman"
sigma = 2.0
seed = 7
[[gust]]
type = "table"
start = 0.5
file = "gust_table.csv"
[simulation]
duration = 1.0
output_rate = 100.0
"""
# A model-file scenario of the paper aircraft as export-model writes it (round trip).
EXPORTED_SCENARIO = """name = "golden: case 1 at 0.80 V_DC as an exported model file"
[model]
file = "{model}"
[flight]
speed_ratio = 0.8
[initial]
theta = 0.001
[simulation]
duration = 0.5
output_rate = 100.0
"""

# Short runs for the stored time histories: 1 s at 100 Hz (101 samples, 51 frames of the 3-D view).
SHORT = ["--set", "simulation.duration=1", "--set", "simulation.output_rate=100"]


def build_cases():
    cs = []
    everything = dict(SCEN)
    everything.update(MODELS)
    for stem, path in everything.items():
        q = lambda cmd: ["-q"] if cmd in QUIET else []
        # modes, stability, compare, validate, turbulence, simulate: text and --json at the
        # scenario's own settings (simulate: its full duration; the summary only).
        for cmd in ["modes", "stability", "compare", "validate", "turbulence", "simulate"]:
            cs.append(case(f"{cmd}-{stem}", [cmd, path] + q(cmd)))
            if cmd == "turbulence":
                # The PSDs on 100 frequencies, not 2000 (40 kB each): not on paper/*, which
                # fly the aircraft of the top-level case*_x* scenarios at the same speed.
                if not stem.startswith("paper-"):
                    cs.append(case(f"{cmd}-{stem}-json", [cmd, path, "-q", "--json", "--frequencies", "100"]))
                continue
            cs.append(case(f"{cmd}-{stem}-json", [cmd, path] + q(cmd) + ["--json"]))
        # locus: the text table on 60 intervals; JSON and CSV on 8.
        cs.append(case(f"locus-{stem}", ["locus", path, "--steps", "61"]))
        cs.append(case(f"locus-{stem}-json-csv", ["locus", path, "--steps", "9", "--json", "--csv", "locus.csv"],
                       files=["locus.csv"]))
        # gust-loads: the 33 default gradients at 200 Hz output for 3 s (text); 5 at the
        # scenario's own output rate for 2 s (JSON).
        cs.append(case(f"gust-loads-{stem}", ["gust-loads", path, "--set", "simulation.output_rate=200",
                                              "--set", "simulation.duration=3"]))
        cs.append(case(f"gust-loads-{stem}-json", ["gust-loads", path, "--steps", "5", "--json", "--set", "simulation.duration=2"]))
        # sweep (1-D, 4 values, 150 speed intervals): text; JSON to stdout with a CSV.
        sw = ["sweep", path] + sweep_axis(stem) + ["--speed-steps", "151", "-q"]
        cs.append(case(f"sweep-{stem}", sw))
        cs.append(case(f"sweep-{stem}-json-csv", sw + ["--json", "--csv", "sweep.csv"], files=["sweep.csv"]))
        # flight-test: three speeds, 3 s decays (JSON, 30 kB each, on a few scenarios).
        ft = ["flight-test", path, "--speeds", "0.4,0.55,0.7", "--duration", "3"]
        cs.append(case(f"flight-test-{stem}", ft))
        if stem.startswith("paper-"):  # no [initial]: a zero response (exit 1) unless disturbed
            cs.append(case(f"flight-test-{stem}-disturbed", ft + ["--set", "initial.pitch_deg=0.5"]))
        if stem in FT_JSON:
            cs.append(case(f"flight-test-{stem}-json", ft + ["--json"]))
        # export-model (the paper aircraft only: a model-file scenario is refused).
        cs.append(case(f"export-model-{stem}", ["export-model", path, "--out", "model.toml"], files=["model.toml"]))
        # simulate, short (0.5 s at 100 Hz): the JSON summary and the whole CSV.
        cs.append(case(f"simulate-{stem}-short-csv", ["simulate", path, "-q", "--json", "--csv", "sim.csv",
                                                       "--set", "simulation.duration=0.5", "--set", "simulation.output_rate=100"],
                       files=["sim.csv"]))
        # identify: a 2 s simulated record of the scenario, against the scenario's eigenvalues.
        if stem in MODELS:
            cs.append(case(f"identify-{stem}", ["identify", "tests/data/two_mode.csv", "--against", path, "--json"]))
        else:
            disturb = ["--set", "initial.pitch_deg=0.5"] if stem.startswith("paper-") else []
            rec = ("run", ["simulate", path, "-q", "--csv", "rec.csv", "--set", "simulation.duration=2"] + disturb)
            cs.append(case(f"identify-{stem}-json", ["identify", "rec.csv", "--against", path, "--json"], setup=[rec]))

    # margins: the bundled loop (text, JSON, figure), open loop refused, a given limit speed.
    C = SCEN["control-case1_canard"]
    cs.append(case("margins-control-case1_canard", ["margins", C, "--plot", "margins.png"], files=["margins.png"]))
    cs.append(case("margins-control-case1_canard-json", ["margins", C, "--steps", "5", "--json"]))
    cs.append(case("margins-control-case1_canard-limit", ["margins", C, "--limit-speed-ratio", "0.8", "--to", "1.0", "--steps", "6"]))
    cs.append(case("margins-control-case1_canard-open-loop", ["margins", C, "--open-loop"]))
    cs.append(case("stability-control-case1_canard-open-loop", ["stability", C, "--open-loop", "--json"]))
    P = SCEN["case1_x045"]
    U = SCEN["case1_x045_unsteady"]
    L = SCEN["lag_section"]
    TS = SCEN["typical_section"]
    P2 = SCEN["paper-case2_x030"]
    # modes: another speed, a mode plot, a recording (static and animated).
    cs.append(case("modes-case1_x045-flutter-plot-rrd",
                   ["modes", P, "--speed-ratio", "0.8669", "--mode", "pitch", "--plot", "mode.png", "--save", "modes.rrd"],
                   files=["mode.png", "modes.rrd"]))
    cs.append(case("modes-case1_x045-animate-rrd", ["modes", P, "--animate", "pitch", "--exaggerate", "3", "--save", "anim.rrd", "--json"],
                   files=["anim.rrd"]))
    cs.append(case("modes-lag_section-speed-svg-rrd", ["modes", L, "--speed", "30", "--plot", "mode.svg", "--animate", "pitch", "--save", "anim.rrd"],
                   files=["mode.svg", "anim.rrd"]))
    cs.append(case("modes-typical_section-speed-ratio-json", ["modes", TS, "--speed-ratio", "1.2995", "--json"]))
    # stability: p-k (paper aircraft only), a narrow range, a model file by continuation.
    for stem, path in [("case1_x045", P), ("case1_x045_unsteady", U), ("case2_x030_d-2.0", SCEN["case2_x030_d-2.0"]), ("lag_section", L)]:
        cs.append(case(f"stability-{stem}-pk", ["stability", path, "--method", "pk"]))
        cs.append(case(f"stability-{stem}-pk-json", ["stability", path, "--method", "pk", "--json"]))
    cs.append(case("stability-case1_x045-range", ["stability", P, "--from", "0.5", "--to", "1.5", "--steps", "51", "--json"]))
    cs.append(case("stability-lag_section-range", ["stability", L, "--from", "0.5", "--to", "2.0", "--steps", "41", "--json"]))
    cs.append(case("stability-case1_x045-set-wing", ["stability", P, "--set", "aircraft.wing_position=0.33"]))
    # compare: over a swept key, with plots.
    cs.append(case("compare-case1_x045-plot", ["compare", P, "-q", "--from", "0.5", "--to", "1.5", "--steps", "101", "--plot", "compare.png"],
                   files=["compare.png"]))
    cs.append(case("compare-case1_x045-sweep-json", ["compare", P, "-q", "--sweep", "aircraft.wing_position", "--sweep-from", "0.3",
                                                     "--sweep-to", "0.5", "--sweep-steps", "3", "--json", "--plot", "compare.svg"],
                   files=["compare.svg"]))
    cs.append(case("compare-case1_x045-fit", ["compare", P, "-q", "--set", 'aerodynamics.theory="unsteady"', "--set", 'aerodynamics.wagner="fit"']))
    # locus: plot and recordings.
    cs.append(case("locus-case1_x045-plot-rrd", ["locus", P, "--from", "0.05", "--to", "1.2", "--steps", "21", "--plot", "locus.png", "--save", "locus.rrd"],
                   files=["locus.png", "locus.rrd"]))
    cs.append(case("locus-lag_section-rrd-json", ["locus", L, "--steps", "16", "--save", "locus.rrd", "--json", "--plot", "locus.svg"],
                   files=["locus.rrd", "locus.svg"]))
    # validate: the flutter search, a recording, a tolerance it fails (exit 1).
    cs.append(case("validate-case1_x045-flutter-search-json", ["validate", P, "--flutter-search", "--json"]))
    cs.append(case("validate-lag_section-flutter-search", ["validate", L, "--flutter-search"]))
    cs.append(case("validate-lag_section-rrd", ["validate", L, "--save", "validate.rrd", "--margin", "0"], files=["validate.rrd"]))
    cs.append(case("validate-flight_080_decaying-window-json", ["validate", SCEN["flight_080_decaying"], "--window", "1", "--json"]))
    cs.append(case("validate-case1_x045-tight-tolerance", ["validate", P, "--tolerance", "1e-15"]))
    # identify: a record flexfly did not make (tests/data/two_mode.csv), every option.
    D = "tests/data/two_mode.csv"
    cs.append(case("identify-two_mode", ["identify", D]))
    cs.append(case("identify-two_mode-json", ["identify", D, "--json"]))
    cs.append(case("identify-two_mode-segments-plot-rrd", ["identify", D, "--segments", "3", "--plot", "stab.png", "--save", "ident.rrd"],
                   files=["stab.png", "ident.rrd"]))
    cs.append(case("identify-two_mode-options-json", ["identify", D, "--columns", "acc_a,acc_c", "--time", "time", "--max-order", "10",
                                                     "--window", "2000", "--decimate", "2", "--json"]))
    cs.append(case("identify-two_mode-svg", ["identify", D, "--max-order", "12", "--plot", "stab.svg"], files=["stab.svg"]))
    rec = ("run", ["simulate", SCEN["flight_080_decaying"], "-q", "--csv", "rec.csv", "--set", "measurement.noise=0.02",
                   "--set", "measurement.seed=5"])
    cs.append(case("identify-flight_080_decaying-noisy", ["identify", "rec.csv", "--columns", "plunge_ft,pitch_deg,tip_deflection_ft",
                                                          "--against", SCEN["flight_080_decaying"]], setup=[rec]))
    rec = ("run", ["simulate", SCEN["dryden"], "-q", "--csv", "rec.csv", "--set", "simulation.output_rate=200"])
    cs.append(case("identify-dryden-next-era-json", ["identify", "rec.csv", "--method", "next-era", "--columns", "pitch_deg,tip_deflection_ft",
                                                     "--window", "300", "--json"], setup=[rec]))
    cs.append(case("identify-missing-column", ["identify", D, "--columns", "nope"]))
    # flight-test: turbulence (NExT-ERA), noise, seed, plot.
    F = SCEN["flight_080_decaying"]
    cs.append(case("flight-test-flight_080_decaying-turbulence-json",
                   ["flight-test", F, "--speeds", "0.4,0.6,0.78", "--turbulence", "1", "--duration", "20", "--json"]))
    cs.append(case("flight-test-flight_080_decaying-noise-plot",
                   ["flight-test", F, "--speeds", "0.4,0.5,0.6,0.7,0.78", "--noise", "0.05", "--seed", "3", "--plot", "ft.png"],
                   files=["ft.png"]))
    cs.append(case("flight-test-lag_section-turbulence", ["flight-test", L, "--speeds", "0.5,0.7,0.9", "--turbulence", "0.5",
                                                          "--duration", "8", "--plot", "ft.svg"], files=["ft.svg"]))
    cs.append(case("flight-test-two-speeds", ["flight-test", F, "--speeds", "0.4,0.6"]))
    # gust-loads: options and plots.
    G = SCEN["gust_1cos"]
    cs.append(case("gust-loads-gust_1cos-options-json", ["gust-loads", G, "--from", "50", "--to", "300", "--steps", "4", "--fg", "0.5",
                                                         "--start", "0.2", "--json", "--plot", "gl.png"], files=["gl.png"]))
    cs.append(case("gust-loads-case2_x025-200hz", ["gust-loads", SCEN["case2_x025"], "--set", "simulation.output_rate=200"]))
    cs.append(case("gust-loads-lag_section-svg", ["gust-loads", L, "--steps", "4", "--plot", "gl.svg"], files=["gl.svg"]))
    # turbulence: spectra and options; Monte Carlo whole and in shards.
    DR = SCEN["dryden"]
    cs.append(case("turbulence-dryden-dryden-json", ["turbulence", DR, "-q", "--spectrum", "dryden", "--sigma", "5", "--scale", "1750",
                                                     "--frequencies", "100", "--json"]))
    cs.append(case("turbulence-dryden-design", ["turbulence", DR, "-q", "--fg", "0.5"]))
    cs.append(case("turbulence-dryden-u-sigma", ["turbulence", DR, "-q", "--u-sigma", "45"]))
    cs.append(case("turbulence-lag_section-dryden-json", ["turbulence", L, "-q", "--spectrum", "dryden", "--frequencies", "100", "--json"]))
    mc = ["turbulence", DR, "-q", "--monte-carlo", "4", "--seed", "3", "--duration", "10", "--settle", "2"]
    cs.append(case("turbulence-dryden-monte-carlo", mc))
    cs.append(case("turbulence-dryden-monte-carlo-json", mc + ["--json"]))
    cs.append(case("turbulence-dryden-monte-carlo-shard-1of2", mc + ["--shard", "1/2"], stdout="json"))
    cs.append(case("turbulence-dryden-monte-carlo-shard-2of2", mc + ["--shard", "2/2"], stdout="json"))
    shards = [("run", mc + ["--shard", "1/2"], "mc1.json"), ("run", mc + ["--shard", "2/2"], "mc2.json")]
    cs.append(case("merge-turbulence-monte-carlo", ["merge", "mc1.json", "mc2.json"], setup=shards))
    cs.append(case("merge-turbulence-monte-carlo-out", ["merge", "mc2.json", "mc1.json", "--out", "merged.json"], setup=shards,
                   files=["merged.json"]))
    mcl = ["turbulence", L, "-q", "--monte-carlo", "3", "--duration", "5", "--settle", "1", "--json"]
    cs.append(case("turbulence-lag_section-monte-carlo-json", mcl))
    # sweep: 1-D and 2-D, plots, shards and merge.
    s1 = ["sweep", P, "--param", "aircraft.wing_position", "--from", "0.3", "--to", "0.55", "--steps", "6", "-q"]
    cs.append(case("sweep-1d-case1_x045-out-plot", s1 + ["--out", "sweep.json", "--plot", "sweep.png"], files=["sweep.json", "sweep.png"]))
    cs.append(case("sweep-1d-case1_x045-shard-1of2", s1 + ["--shard", "1/2"], stdout="json"))
    cs.append(case("sweep-1d-case1_x045-shard-2of2", s1 + ["--shard", "2/2", "--out", "shard.json"], files=["shard.json"]))
    shards = [("run", s1 + ["--shard", "1/2"], "s1.json"), ("run", s1 + ["--shard", "2/2"], "s2.json")]
    cs.append(case("merge-sweep-1d", ["merge", "s1.json", "s2.json"], setup=shards, stdout="json"))
    cs.append(case("merge-sweep-1d-out-csv-plot", ["merge", "s2.json", "s1.json", "--out", "merged.json", "--csv", "merged.csv",
                                                   "--plot", "merged.png"], setup=shards, files=["merged.json", "merged.csv", "merged.png"]))
    cs.append(case("merge-sweep-1d-missing-shard", ["merge", "s1.json"], setup=shards[:1]))
    s2 = ["sweep", P2, "--param", "aircraft.wing_position", "--from", "0.25", "--to", "0.35", "--steps", "3",
          "--param2", "aircraft.stabilizer_position", "--from2", "-3.0", "--to2", "0.5", "--steps2", "5", "--speed-steps", "201", "-q"]
    cs.append(case("sweep-2d-paper-case2_x030", s2))
    cs.append(case("sweep-2d-paper-case2_x030-json-csv-plot", s2 + ["--json", "--csv", "map.csv", "--plot", "map.png"],
                   files=["map.csv", "map.png"]))
    cs.append(case("sweep-2d-paper-case2_x030-static-margin-plot", s2 + ["--plot-static-margin", "--plot", "sm.svg", "--out", "map.json"],
                   files=["sm.svg", "map.json"]))
    cs.append(case("sweep-2d-paper-case2_x030-shard-1of2", s2 + ["--shard", "1/2"], stdout="json"))
    cs.append(case("sweep-2d-paper-case2_x030-shard-2of2", s2 + ["--shard", "2/2"], stdout="json"))
    shards = [("run", s2 + ["--shard", "1/2"], "m1.json"), ("run", s2 + ["--shard", "2/2"], "m2.json")]
    cs.append(case("merge-sweep-2d", ["merge", "m1.json", "m2.json", "--csv", "map.csv"], setup=shards, stdout="json", files=["map.csv"]))
    s2m = ["sweep", L, "--param", "flight.density", "--from", "0.9", "--to", "1.5", "--steps", "3",
           "--param2", "flight.speed", "--from2", "20", "--to2", "30", "--steps2", "3", "-q"]
    cs.append(case("sweep-2d-lag_section-json-csv", s2m + ["--json", "--csv", "map.csv"], files=["map.csv"]))
    cs.append(case("sweep-2d-lag_section-plot-refused", s2m + ["--plot", "map.png"]))
    cs.append(case("sweep-case1_x045_unsteady-static-margin-plot", ["sweep", U, "--param", "aircraft.stabilizer_position", "--from", "0.0",
                                                                   "--to", "0.5", "--steps", "3", "--speed-steps", "151", "-q",
                                                                   "--plot-static-margin", "--plot", "sm.png"], files=["sm.png"]))
    cs.append(case("sweep-speed-range", ["sweep", P, "--param", "aircraft.sweep_deg", "--from", "-40", "--to", "-20", "--steps", "3",
                                         "--speed-from", "0.5", "--speed-to", "1.5", "--speed-steps", "101", "-q", "--json"]))
    # export-model: --npz, and the round trip (the exported model flown and analysed).
    cs.append(case("export-model-case1_x045-npz", ["export-model", P, "--out", "model.toml", "--npz", "model.npz"],
                   files=["model.toml", "model.npz"]))
    cs.append(case("export-model-case1_x045_unsteady-npz", ["export-model", U, "--out", "model.toml", "--npz", "model.npz"],
                   files=["model.toml", "model.npz"]))
    for kind, exp in [("toml", ["export-model", SCEN["flight_080_decaying"], "--out", "model.toml"]),
                      ("npz", ["export-model", SCEN["flight_080_decaying"], "--out", "model.toml", "--npz", "model.npz"])]:
        setup = [("run", exp), ("write", "exported.toml", EXPORTED_SCENARIO.format(model="model.toml"))]
        cs.append(case(f"export-model-roundtrip-{kind}-stability", ["stability", "exported.toml", "--json"], setup=setup))
        cs.append(case(f"export-model-roundtrip-{kind}-simulate", ["simulate", "exported.toml", "-q", "--json", "--csv", "sim.csv"],
                       setup=setup, files=["sim.csv"]))
    # simulate: every integration method on the paper aircraft (quasi-steady and unsteady) and on
    # the model file with lag states; CSV and recordings; gusts of every type; detection; noise.
    # (0.6 s at 100 Hz; the 1-cosine gust from 0.1 s.)
    for stem, path, more in [("case1_x045", P, []), ("case1_x045_unsteady", U, []), ("lag_section", L, []),
                             ("gust_1cos", G, ["--set", "gust.0.start=0.1"])]:
        for method in ["dopri5", "dop853", "rk4", "exact"]:
            cs.append(case(f"simulate-{stem}-{method}", ["simulate", path, "-q", "--json", "--csv", "sim.csv",
                                                          "--set", f'simulation.method="{method}"', "--set", "simulation.duration=0.6",
                                                          "--set", "simulation.output_rate=100"] + more, files=["sim.csv"]))
    cs.append(case("simulate-case1_x045-rk4-step", ["simulate", P, "-q", "--set", 'simulation.method="rk4"',
                                                     "--set", "simulation.step=0.0002"] + SHORT))
    cs.append(case("simulate-bench_086-dop853-tolerances", ["simulate", SCEN["bench_086"], "-q", "--json", "--set", "simulation.rtol=1e-6",
                                                             "--set", "simulation.atol=1e-9"]))
    cs.append(case("simulate-case1_x045-rrd", ["simulate", P, "-q", "--csv", "sim.csv", "--save", "sim.rrd", "--plot", "sim.png"] + SHORT,
                   files=["sim.csv", "sim.rrd", "sim.png"]))
    cs.append(case("simulate-lag_section-rrd", ["simulate", L, "-q", "--csv", "sim.csv", "--save", "sim.rrd", "--plot", "sim.svg",
                                                 "--exaggerate", "2"] + SHORT, files=["sim.csv", "sim.rrd", "sim.svg"]))
    cs.append(case("simulate-lag_section-exact-rrd", ["simulate", L, "-q", "--json", "--save", "sim.rrd", "--set", 'simulation.method="exact"'] + SHORT,
                   files=["sim.rrd"]))
    cs.append(case("simulate-case1_x045_unsteady-rrd", ["simulate", U, "-q", "--save", "sim.rrd"] + SHORT, files=["sim.rrd"]))
    cs.append(case("simulate-gust_1cos-rrd", ["simulate", G, "-q", "--json", "--save", "sim.rrd", "--csv", "sim.csv",
                                               "--set", "simulation.duration=1.5", "--set", "simulation.output_rate=100"],
                   files=["sim.rrd", "sim.csv"]))
    cs.append(case("simulate-dryden-rrd", ["simulate", DR, "-q", "--save", "sim.rrd", "--csv", "sim.csv"] + SHORT, files=["sim.rrd", "sim.csv"]))
    cs.append(case("simulate-dryden-exact", ["simulate", DR, "-q", "--json", "--csv", "sim.csv", "--set", 'simulation.method="exact"',
                                              "--set", "simulation.output_rate=100", "--set", "simulation.duration=2"], files=["sim.csv"]))
    cs.append(case("simulate-typical_section-exact-full", ["simulate", TS, "-q", "--set", 'simulation.method="exact"']))
    cs.append(case("simulate-typical_section-channels", ["simulate", TS, "-q", "--csv", "sim.csv", "--channels", "pitch,pitch_deg,gust"] + SHORT,
                   files=["sim.csv"]))
    cs.append(case("simulate-case1_x045-channels", ["simulate", P, "-q", "--csv", "sim.csv", "--channels", "pitch,load_factor"] + SHORT,
                   files=["sim.csv"]))
    gust_setup = [("write", "gust_table.csv", GUST_TABLE), ("write", "gusts.toml", GUST_SCENARIO)]
    for method in ["dopri5", "exact"]:
        cs.append(case(f"simulate-every-gust-type-{method}", ["simulate", "gusts.toml", "-q", "--json", "--csv", "sim.csv",
                                                                "--set", f'simulation.method="{method}"'],
                       setup=gust_setup, files=["sim.csv"]))
    cs.append(case("simulate-every-gust-type-rrd", ["simulate", "gusts.toml", "-q", "--save", "sim.rrd"], setup=gust_setup,
                   files=["sim.rrd"]))
    cs.append(case("simulate-flight_088_flutter-stop-on-growth", ["simulate", SCEN["flight_088_flutter"], "-q", "--json",
                                                                   "--set", "detection.stop_on_growth=true",
                                                                   "--set", "detection.window=0.4", "--set", "detection.confirm_windows=2"]))
    cs.append(case("simulate-flight_080_decaying-noise", ["simulate", F, "-q", "--csv", "sim.csv", "--set", "measurement.noise=0.02",
                                                           "--set", "measurement.seed=5"] + SHORT, files=["sim.csv"]))
    cs.append(case("simulate-case2_x030_d-2.0-limit", ["simulate", SCEN["case2_x030_d-2.0"], "-q", "--set", "simulation.limit_pitch_deg=5",
                                                        "--set", "flight.speed_ratio=1.1"]))
    cs.append(case("simulate-lag_section-unstable-limit", ["simulate", L, "-q", "--json", "--set", "flight.speed=60",
                                                            "--set", "simulation.limit.pitch_deg=10"]))
    # bad input (exit 2 with a message naming what is wrong).
    cs.append(case("error-unknown-set-key", ["stability", P, "--set", "aircraft.wingspan=3"]))
    cs.append(case("error-bad-set-value", ["simulate", P, "-q", "--set", "simulation.duration=-1"]))
    cs.append(case("error-speed-and-ratio", ["modes", P, "--set", "flight.speed=1000", "--set", "flight.speed_ratio=0.5"]))
    cs.append(case("error-missing-scenario", ["modes", "scenarios/no_such.toml"]))
    cs.append(case("error-bad-method", ["simulate", P, "-q", "--set", 'simulation.method="euler"']))
    cs.append(case("error-pk-model-file", ["stability", TS, "--method", "pk"]))
    cs.append(case("error-bad-shard", ["sweep"] + s1[1:] + ["--shard", "3/2"]))
    cs.append(case("error-flight-test-one-speed", ["flight-test", F, "--speeds", "0.5"]))
    return cs


# --------------------------------------------------------------------------------------------
# Running
# --------------------------------------------------------------------------------------------

def run_case(bin_path, c, root):
    """Runs case c in root/<name>; returns (exit code, stdout, stderr, its directory, the files
    the command wrote there (not the setup's), seconds)."""
    d = os.path.join(root, c["name"])
    os.makedirs(d)
    os.symlink(os.path.join(REPO, "scenarios"), os.path.join(d, "scenarios"))
    os.symlink(os.path.join(REPO, "tests"), os.path.join(d, "tests"))
    env = dict(os.environ)
    env.update(c.get("env", {}))
    t0 = time.monotonic()
    for step in c["setup"]:
        if step[0] == "write":
            with open(os.path.join(d, step[1]), "w") as f:
                f.write(step[2])
        else:
            p = subprocess.run([bin_path] + step[1], cwd=d, capture_output=True, timeout=300, env=env,
                               stdin=subprocess.DEVNULL)
            if p.returncode != 0:
                raise RuntimeError(f"{c['name']}: setup step {step[1]} exited {p.returncode}: {p.stderr.decode(errors='replace')}")
            if len(step) > 2:  # stdout saved as a file
                with open(os.path.join(d, step[2]), "wb") as f:
                    f.write(p.stdout)
    before = set(os.listdir(d))
    p = subprocess.run([bin_path] + c["argv"], cwd=d, capture_output=True, timeout=300, env=env,
                       stdin=subprocess.DEVNULL)
    secs = time.monotonic() - t0
    produced = sorted(set(os.listdir(d)) - before)
    return p.returncode, p.stdout, p.stderr, d, produced, secs


# --------------------------------------------------------------------------------------------
# Decoding
# --------------------------------------------------------------------------------------------

def decode_rrd(path):
    """An .rrd as plain data: {entity: {"static": {component: value}, "rows": [{...}]}}.
    Normalizations N1-N3 (see the module docstring) are applied here."""
    import pyarrow as pa
    from rerun.experimental import RrdReader

    def column(arr):
        t = arr.type
        if pa.types.is_timestamp(t) or pa.types.is_duration(t):
            arr = arr.cast(pa.int64())
        return [plain(v) for v in arr.to_pylist()]

    def plain(v):
        if isinstance(v, (bytes, bytearray)):
            return v.hex()
        if isinstance(v, list):
            return [plain(e) for e in v]
        if isinstance(v, dict):
            return {k: plain(e) for k, e in v.items()}
        if isinstance(v, (int, float, str, bool)) or v is None:
            return v
        raise TypeError(f"{path}: a value of type {type(v).__name__} in the recording: {v!r}")

    out = {}
    for ch in RrdReader(path).stream().to_chunks():
        rb = ch.to_record_batch()
        names = rb.schema.names
        cols = {n: column(rb.column(i)) for i, n in enumerate(names)}
        ent = out.setdefault(str(ch.entity_path), {"static": {}, "rows": []})
        row_ids = cols.pop("rerun.controls.RowId", [None] * rb.num_rows)  # N3
        cols.pop("log_time", None)  # N1
        if ch.is_static:
            for n, v in cols.items():
                if n == "RecordingInfo:start_time":  # N2
                    continue
                ent["static"][n] = v[-1]
        else:
            timelines = sorted(n for n in ch.timeline_names if n != "log_time")
            for i in range(rb.num_rows):
                row = {n: cols[n][i] for n in sorted(cols)}
                key = tuple(row.get(n) if row.get(n) is not None else -2**63 for n in timelines)
                ent["rows"].append((key, str(row_ids[i]), row))
    for name, ent in out.items():
        ent["rows"].sort(key=lambda r: (r[0], r[1]))
        ent["rows"] = [r[2] for r in ent["rows"]]
        ent["static"] = {k: ent["static"][k] for k in sorted(ent["static"])}
    return {k: out[k] for k in sorted(out)}


def to_json_text(obj):
    return json.dumps(obj, separators=(",", ":"), allow_nan=True) + "\n"


class Obj(list):
    """A JSON object as its ordered (key, value) pairs (key order is compared)."""


def load_json(text):
    return json.loads(text, object_pairs_hook=Obj)


# --------------------------------------------------------------------------------------------
# Comparison
# --------------------------------------------------------------------------------------------

NUM_RE = re.compile(r"(?<![A-Za-z0-9_.])[-+]?(?:\d+\.\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+)(?![A-Za-z0-9_.])")
FLOAT_CELL = re.compile(r"^\s*[-+]?(?:\d+\.\d*|\.\d+|\d+(?=[eE]))(?:[eE][-+]?\d+)?\s*$|^\s*[-+]?(?:nan|NaN|inf|Inf|infinity|Infinity)\s*$")


class Diff:
    def __init__(self, rtol):
        self.rtol = rtol
        self.msgs = []
        self.count = 0

    def add(self, where, exp, got):
        self.count += 1
        if self.count <= MAX_REPORTS_PER_FILE:
            self.msgs.append(f"{where}: expected {exp!r}, got {got!r}")

    def num(self, a, b):
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        if math.isinf(a) or math.isinf(b):
            return a == b
        return abs(a - b) <= self.rtol * max(abs(a), abs(b)) + ATOL

    def text(self, where, exp, got):
        """Text: numbers (NUM_RE) numerically, everything else byte for byte, line by line."""
        el, gl = exp.split("\n"), got.split("\n")
        if len(el) != len(gl):
            self.add(f"{where}: line count", len(el), len(gl))
        for i, (a, b) in enumerate(zip(el, gl)):
            if a == b:
                continue
            sa, sb = NUM_RE.split(a), NUM_RE.split(b)
            na, nb = NUM_RE.findall(a), NUM_RE.findall(b)
            loc = f"{where}: line {i + 1}"
            if sa != sb or len(na) != len(nb):
                self.add(loc, a, b)
                continue
            for k, (x, y) in enumerate(zip(na, nb)):
                if not self.num(float(x), float(y)):
                    self.add(f"{loc}, number {k + 1}", x, y)

    def json(self, where, a, b):
        ta, tb = kind(a), kind(b)
        if ta != tb:
            self.add(f"{where}: type", f"{ta} {short(a)}", f"{tb} {short(b)}")
        elif ta == "object":
            ka, kb = [k for k, _ in a], [k for k, _ in b]
            if ka != kb:
                self.add(f"{where}: keys", ka, kb)
                common = [k for k in ka if k in set(kb)]
            else:
                common = ka
            da, db = dict(a), dict(b)
            for k in common:
                self.json(f"{where}.{k}", da[k], db[k])
        elif ta == "array":
            if len(a) != len(b):
                self.add(f"{where}: length", len(a), len(b))
            for i, (x, y) in enumerate(zip(a, b)):
                self.json(f"{where}[{i}]", x, y)
        elif ta == "float":
            if not self.num(a, b):
                self.add(where, a, b)
        elif ta == "string":
            if a != b:
                self.text(where, a, b)
        elif a != b:
            self.add(where, a, b)

    def csv(self, where, exp, got):
        import csv
        import io
        ra, rb = list(csv.reader(io.StringIO(exp))), list(csv.reader(io.StringIO(got)))
        if not ra or not rb:
            if ra != rb:
                self.add(f"{where}: empty", len(ra), len(rb))
            return
        if ra[0] != rb[0]:
            self.add(f"{where}: header", ra[0], rb[0])
            return
        head = ra[0]
        if len(ra) != len(rb):
            self.add(f"{where}: row count", len(ra) - 1, len(rb) - 1)
        for i, (x, y) in enumerate(zip(ra[1:], rb[1:])):
            if x == y:
                continue
            if len(x) != len(y):
                self.add(f"{where}: row {i + 1}: cell count", len(x), len(y))
                continue
            for j, (u, v) in enumerate(zip(x, y)):
                if u == v:
                    continue
                col = head[j] if j < len(head) else f"#{j + 1}"
                loc = f"{where}: row {i + 1}, column {col}"
                if FLOAT_CELL.match(u) and FLOAT_CELL.match(v):
                    if not self.num(float(u), float(v)):
                        self.add(loc, u, v)
                else:
                    self.text(loc, u, v)

    def npz(self, where, exp_path, got_path):
        import numpy as np
        with np.load(exp_path, allow_pickle=False) as A, np.load(got_path, allow_pickle=False) as B:
            ka, kb = list(A.keys()), list(B.keys())
            if ka != kb:
                self.add(f"{where}: arrays", ka, kb)
            for k in [k for k in ka if k in set(kb)]:
                a, b = A[k], B[k]
                if a.dtype != b.dtype or a.shape != b.shape:
                    self.add(f"{where}[{k}]: dtype/shape", (str(a.dtype), a.shape), (str(b.dtype), b.shape))
                    continue
                if a.dtype.kind in "fc":
                    for part, x, y in ([("", a, b)] if a.dtype.kind == "f" else [(".re", a.real, b.real), (".im", a.imag, b.imag)]):
                        with np.errstate(invalid="ignore", over="ignore"):
                            bad = ~(((np.isnan(x) & np.isnan(y)) | (x == y) |
                                     (np.abs(x - y) <= self.rtol * np.maximum(np.abs(x), np.abs(y)) + ATOL)))
                        for idx in np.argwhere(bad)[:MAX_REPORTS_PER_FILE]:
                            self.add(f"{where}[{k}]{part}{[int(i) for i in idx]}", float(x[tuple(idx)]), float(y[tuple(idx)]))
                        self.count += max(0, int(bad.sum()) - MAX_REPORTS_PER_FILE)
                elif not np.array_equal(a, b):
                    idx = np.argwhere(a != b)[0]
                    self.add(f"{where}[{k}]{[int(i) for i in idx]}", a[tuple(idx)].item(), b[tuple(idx)].item())


def kind(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "bool"
    if isinstance(v, int):
        return "int"
    if isinstance(v, float):
        return "float"
    if isinstance(v, str):
        return "string"
    if isinstance(v, Obj):
        return "object"
    return "array"


def short(v):
    s = repr(v)
    return s if len(s) < 80 else s[:77] + "..."


# --------------------------------------------------------------------------------------------
# Record and check
# --------------------------------------------------------------------------------------------

def stored_name(f):
    return f + ".json.gz" if f.endswith(".rrd") else f


def gz(data):
    import gzip
    return gzip.compress(data, compresslevel=9, mtime=0)


def gunzip(data):
    import gzip
    return gzip.decompress(data)


def capture(bin_path, c, root):
    """Runs a case; returns its manifest and {stored file name: bytes or path} of what it made."""
    rc, out, err, d, produced, secs = run_case(bin_path, c, root)
    manifest = {"argv": c["argv"], "setup": [list(s) for s in c["setup"]], "env": c.get("env", {}), "exit_code": rc,
                "stdout": c["stdout"], "produced": produced}
    files = {}
    if c["stdout"] == "json" and out.strip():
        files["stdout.json"] = out
    else:
        files["stdout.txt"] = out
    files["stderr.txt"] = err
    for f in produced:
        p = os.path.join(d, f)
        if f.endswith(PLOT_EXT):
            continue
        if f.endswith(".rrd"):
            files["out/" + stored_name(f)] = gz(to_json_text(decode_rrd(p)).encode())
        else:
            with open(p, "rb") as fh:
                files["out/" + f] = fh.read()
    return manifest, files, d, secs


def compare_case(c, manifest, files, d, rtol):
    """Compares a fresh run against tests/golden/expected/<case>; returns (messages, files compared)."""
    name = c["name"]
    ed = os.path.join(EXPECTED, name)
    msgs = []
    if not os.path.isdir(ed):
        return [f"{name}: no expected outputs (new case? re-record with --record)"], 0
    with open(os.path.join(ed, "case.json")) as f:
        exp = json.load(f)
    if exp["argv"] != c["argv"] or exp["setup"] != [list(s) for s in c["setup"]] or exp["env"] != c.get("env", {}):
        return [f"{name}: the case's command changed since it was recorded (re-record with --record)"], 0
    if exp["exit_code"] != manifest["exit_code"]:
        msgs.append(f"{name}: exit code: expected {exp['exit_code']}, got {manifest['exit_code']}")
    if exp["produced"] != manifest["produced"]:
        msgs.append(f"{name}: files written: expected {exp['produced']}, got {manifest['produced']}")
    missing_declared = [f for f in c["files"] if f not in manifest["produced"]]
    if missing_declared and manifest["exit_code"] == 0:
        msgs.append(f"{name}: declared outputs not written: {missing_declared}")
    stored = sorted(os.path.relpath(os.path.join(dp, f), ed) for dp, _, fs in os.walk(ed) for f in fs if f != "case.json")
    for rel in stored:
        if rel not in files:
            msgs.append(f"{name}: {rel}: expected, but this run did not produce it")
    nfiles = 0
    for f in manifest["produced"]:
        if f.endswith(PLOT_EXT):
            nfiles += 1
            p = os.path.join(d, f)
            with open(p, "rb") as fh:
                head = fh.read(512)
            ok = os.path.getsize(p) > 0 and (head.startswith(b"\x89PNG\r\n\x1a\n") if f.endswith(".png") else b"<svg" in head or head.lstrip().startswith(b"<?xml"))
            if not ok:
                msgs.append(f"{name}: {f}: plot empty or not a {f[-3:].upper()}")
    for rel, data in files.items():
        nfiles += 1
        ep = os.path.join(ed, rel)
        if not os.path.exists(ep):
            msgs.append(f"{name}: {rel}: not in the expected outputs")
            continue
        diff = Diff(rtol)
        where = f"{name}: {rel}"
        if rel.endswith(".npz"):
            gp = os.path.join(d, rel[len("out/"):])
            diff.npz(where, ep, gp)
        else:
            with open(ep, "rb") as fh:
                edata = fh.read()
            if rel.endswith(".gz"):
                edata, data = gunzip(edata), gunzip(data)
            if edata != data:
                et, gt = edata.decode("utf-8", errors="surrogateescape"), data.decode("utf-8", errors="surrogateescape")
                if rel.endswith((".json", ".json.gz")):
                    try:
                        ej, gj = load_json(et), load_json(gt)
                    except ValueError as e:
                        diff.add(f"{where}: not JSON ({e})", "JSON", short(gt))
                    else:
                        diff.json(where + ": $", ej, gj)
                elif rel.endswith(".csv"):
                    diff.csv(where, et, gt)
                else:
                    diff.text(where, et, gt)
        msgs += diff.msgs
        if diff.count > len(diff.msgs):
            msgs.append(f"{where}: ... {diff.count - len(diff.msgs)} more differences")
    return msgs, nfiles


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("bin")
    ap.add_argument("--record", action="store_true")
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("--rtol", type=float, default=RTOL)
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--slowest", type=int, default=0, metavar="N", help="print the N slowest cases")
    args = ap.parse_args()
    cases = build_cases()
    names = [c["name"] for c in cases]
    dup = {n for n in names if names.count(n) > 1}
    assert not dup, f"duplicate case names {dup}"
    if args.list:
        for c in cases:
            print(c["name"], " ".join(c["argv"]))
        return 0
    if args.only:
        cases = [c for c in cases if any(s in c["name"] for s in args.only)]
    bin_path = os.path.abspath(args.bin)
    if not os.access(bin_path, os.X_OK):
        print(f"golden: {args.bin} is not an executable", file=sys.stderr)
        return 2
    root = tempfile.mkdtemp(prefix="flexfly-golden-")
    t0 = time.monotonic()
    failures = []
    nfiles = 0
    try:
        def job(c):
            try:
                manifest, files, d, secs = capture(bin_path, c, root)
            except (OSError, RuntimeError, subprocess.SubprocessError, ValueError, TypeError) as e:
                if args.record:
                    raise
                return c, None, None, [f"{c['name']}: could not run: {e}"], 0, 0.0
            if args.record:
                return c, manifest, files, [], 0, secs
            msgs, n = compare_case(c, manifest, files, d, args.rtol)
            return c, manifest, files, msgs, n, secs

        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            results = list(pool.map(job, cases))
        if args.record:
            if not args.only and os.path.isdir(EXPECTED):
                shutil.rmtree(EXPECTED)
            for c, manifest, files, _, _, _ in results:
                ed = os.path.join(EXPECTED, c["name"])
                if os.path.isdir(ed):
                    shutil.rmtree(ed)
                os.makedirs(os.path.join(ed, "out"))
                with open(os.path.join(ed, "case.json"), "w") as f:
                    f.write(json.dumps(manifest, indent=1) + "\n")
                for rel, data in files.items():
                    with open(os.path.join(ed, rel), "wb") as f:
                        f.write(data)
                if not os.listdir(os.path.join(ed, "out")):
                    os.rmdir(os.path.join(ed, "out"))
                nfiles += len(files) + sum(1 for f in manifest["produced"] if f.endswith(PLOT_EXT))
            size = sum(os.path.getsize(os.path.join(dp, f)) for dp, _, fs in os.walk(EXPECTED) for f in fs)
            print(f"golden: recorded {len(results)} cases, {nfiles} files, {size / 1e6:.2f} MB in "
                  f"{os.path.relpath(EXPECTED, REPO)} ({time.monotonic() - t0:.1f} s)")
            return 0
        for c, _, _, msgs, n, _ in results:
            failures += msgs
            nfiles += n
        for c, _, _, _, _, secs in sorted(results, key=lambda r: -r[5])[:args.slowest]:
            print(f"golden: {secs:6.2f} s {c['name']}", file=sys.stderr)
        if not args.only and os.path.isdir(EXPECTED):
            stale = sorted(set(os.listdir(EXPECTED)) - {c["name"] for c in cases})
            failures += [f"{s}: expected outputs of a case that no longer exists (re-record with --record)" for s in stale]
        elapsed = time.monotonic() - t0
        if failures:
            for m in failures:
                print(m)
            bad = len({m.split(":")[0] for m in failures})
            print(f"golden: {len(cases)} cases, {nfiles} files, {bad} case(s) differ")
            print(f"golden: {elapsed:.1f} s", file=sys.stderr)
            return 1
        print(f"golden: {len(cases)} cases, {nfiles} files, all equal")
        print(f"golden: {elapsed:.1f} s", file=sys.stderr)
        return 0
    finally:
        if args.keep:
            print(f"golden: runs kept in {root}", file=sys.stderr)
        else:
            shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
