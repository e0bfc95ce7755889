"""The Python package against the CLI (the same library: equal to 1e-12) and against
independent numerics (numpy eigenvalues, python-control's simulation of the state space)."""

import csv
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import flexfly

ROOT = Path(__file__).resolve().parents[2]
CASE1 = ROOT / "scenarios" / "case1_x045.toml"
TYPICAL = ROOT / "scenarios" / "typical_section.toml"


def cli(*args):
    """Runs the flexfly binary (FLEXFLY_BIN, else the release build) in the repository."""
    target = os.environ.get("CARGO_TARGET_DIR", str(ROOT / "target"))
    exe = os.environ.get("FLEXFLY_BIN", os.path.join(target, "release", "flexfly"))
    out = subprocess.run([exe, *map(str, args)], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out.stdout


def close(a, b, rel=1e-12, path="$", abs_tol=0.0):
    """JSON values equal: same keys and lengths, numbers within `rel` (relative) or `abs_tol`."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), f"{path}: keys {list(a)} vs {list(b)}"
        for k in a:
            close(a[k], b[k], rel, f"{path}.{k}", abs_tol)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths"
        for i, (x, y) in enumerate(zip(a, b)):
            close(x, y, rel, f"{path}[{i}]", abs_tol)
    elif isinstance(a, (int, float)) and not isinstance(a, bool):
        tol = max(rel * max(abs(a), abs(b), 1e-300), abs_tol)
        assert abs(a - b) <= tol, f"{path}: {a} vs {b}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


@pytest.mark.parametrize("scenario", [CASE1, TYPICAL])
def test_stability_equals_the_cli_json(scenario):
    got = flexfly.stability(flexfly.Scenario.load(scenario))
    want = json.loads(cli("stability", scenario, "--json"))
    close(got, want)
    assert got["flutter"], "case 1 and the typical section flutter"


def test_modes_equal_the_cli_and_numpy():
    sc = flexfly.Scenario.load(CASE1)
    m = flexfly.modes(sc, speed_ratio=0.8)
    close(m.json, json.loads(cli("modes", CASE1, "--speed-ratio", "0.8", "--json")))
    assert m.shapes.shape == (3, len(m.eigenvalues))
    assert set(m.labels) >= {"pitch", "bending"}
    # Independent: numpy's eigenvalues of the first-order A at that speed.
    a, _, _, _ = flexfly.state_space(sc, speed_ratio=0.8)
    lam = np.linalg.eigvals(a)
    for s in m.eigenvalues:
        assert np.min(np.abs(lam - s)) <= 1e-9 * max(abs(s), 1.0), s


def test_simulate_equals_the_cli_csv(tmp_path):
    sc = flexfly.Scenario.load(CASE1).set("simulation.duration", 1.5)
    run = flexfly.simulate(sc)
    path = tmp_path / "run.csv"
    cli("simulate", CASE1, "-q", "--set", "simulation.duration=1.5", "--csv", path)
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    assert header == ["t_s"] + run.columns
    np.testing.assert_allclose(run.time, data[:, 0], rtol=0, atol=0)
    for j, name in enumerate(run.channels):
        col = data[:, j + 1]
        scale = max(np.max(np.abs(col)), 1e-300)
        assert np.max(np.abs(run.channels[name] - col)) <= 1e-12 * scale, name
    assert run.units["pitch"] == "deg" and run.units["plunge"] == "ft"
    assert run.report["stop"]["reason"] in ("completed", "amplitude_limit")


def test_state_space_simulates_like_python_control():
    """A 1-cosine gust through python-control's forced response of (A, B, C, D) against
    flexfly's exact discretization of the same system."""
    control = pytest.importorskip("control")
    sc = flexfly.Scenario.load(ROOT / "scenarios" / "gust_1cos.toml").set(
        "simulation.method", "exact"
    ).set("simulation.duration", 2.0)
    run = flexfly.simulate(sc)
    a, b, c, d = flexfly.state_space(sc)
    assert c.shape[0] == len(run.channels) and flexfly.channel_names(sc) == list(run.channels)
    sys = control.ss(a, b, c, d)
    w = run.channels["gust"]
    # The run starts at rest; its gust is the input.
    resp = control.forced_response(sys, T=run.time, U=w, X0=np.zeros(a.shape[0]))
    for i, name in enumerate(run.channels):
        y = run.channels[name]
        scale = max(np.max(np.abs(y)), 1e-300)
        # forced_response holds the input linear between samples; the 1-cosine is smooth.
        assert np.max(np.abs(resp.outputs[i] - y)) <= 1e-4 * scale, name


def test_from_toml_equals_load_and_set_checks_like_the_cli():
    text = CASE1.read_text()
    a = flexfly.Scenario.from_toml(text, path=CASE1)
    b = flexfly.Scenario.load(CASE1)
    close(flexfly.stability(a), flexfly.stability(b), rel=0)
    with pytest.raises(flexfly.FlexflyError, match="aircraft.mass_ratio"):
        b.set("aircraft.mass_ratio", -1.0)
    with pytest.raises(flexfly.FlexflyError, match="nonexistent"):
        flexfly.Scenario.load(ROOT / "nonexistent.toml")
    with pytest.raises(ValueError):
        flexfly.modes(b, speed=-3.0)
    # set returns a copy: the original is unchanged.
    c = b.set("flight.speed_ratio", 0.5)
    assert abs(c.speed / c.reference_speed - 0.5) < 1e-15
    assert abs(b.speed / b.reference_speed - 0.9) < 1e-15


def test_save_writes_a_recording_the_sdk_reads(tmp_path):
    experimental = pytest.importorskip("rerun.experimental")
    path = tmp_path / "run.rrd"
    sc = flexfly.Scenario.load(CASE1).set("simulation.duration", 0.5)
    run = flexfly.simulate(sc, save=path)
    store = experimental.RrdReader(str(path)).stream().collect()
    tbl = store.reader(index="sim_time", contents="/signals/pitch").to_arrow_table()
    col = next(n for n in tbl.column_names if n.startswith("/signals/pitch:") and n.endswith("scalars"))
    got = [c[0] for c in tbl.column(col).to_pylist() if c]
    np.testing.assert_allclose(got, run.channels["pitch"], rtol=1e-12, atol=1e-15)
    aircraft = store.reader(index="sim_time", contents="/aircraft/**").to_arrow_table()
    assert any(n.startswith("/aircraft/") for n in aircraft.column_names)


def test_to_pandas_has_the_csv_columns():
    pd = pytest.importorskip("pandas")
    run = flexfly.simulate(flexfly.Scenario.load(CASE1).set("simulation.duration", 0.2))
    df = run.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == run.columns and df.index.name == "t_s"
    np.testing.assert_array_equal(df["pitch_deg"].to_numpy(), run.channels["pitch"])


def test_model_from_arrays_equals_the_model_file():
    """The typical section from NumPy arrays against the same model read from its file:
    equal roots and crossings (no outputs: the arrays carry the dynamics only)."""
    import tomllib

    path = ROOT / "scenarios" / "models" / "typical_section.toml"
    t = tomllib.loads(path.read_text())
    arr = flexfly.Model.from_arrays(
        mass=np.array(t["structure"]["mass"]),
        stiffness=np.array(t["structure"]["stiffness"]),
        A0=np.array(t["aero"]["A0"]),
        A1=np.array(t["aero"]["A1"]),
        G0=np.array(t["gust"]["G0"]),
        reference_length=t["reference_length"],
        reference_speed=t["reference_speed"],
        dofs=t["dofs"],
        units="si",
    )
    assert arr.dofs == ["plunge", "pitch"]
    a = flexfly.Scenario.from_model(arr, density=1.225, speed_ratio=0.8)
    f = flexfly.Scenario.from_model(flexfly.Model.load(path), density=1.225, speed_ratio=0.8)
    np.testing.assert_array_equal(flexfly.modes(a).eigenvalues, flexfly.modes(f).eigenvalues)
    sa, sf = flexfly.stability(a), flexfly.stability(f)
    close(sa["flutter"], sf["flutter"], rel=0)
    close(sa["divergence"], sf["divergence"], rel=0)
    # And against the bundled scenario's CLI answer (same model, its file path).
    cli_st = json.loads(cli("stability", ROOT / "scenarios" / "typical_section.toml", "--json"))
    close(sa["flutter"], cli_st["flutter"], rel=1e-12)
    with pytest.raises(flexfly.FlexflyError, match="stiffness"):
        flexfly.Model.from_arrays(mass=np.eye(2), stiffness=np.eye(3), reference_length=1.0)
    with pytest.raises(flexfly.FlexflyError, match="mass"):
        flexfly.Model.from_arrays(mass=-np.eye(2), stiffness=np.eye(2), reference_length=1.0)


def test_margins_of_the_bundled_canard_loop_and_its_open_loop():
    """The bundled suppression law meets +-6 dB / +-45 deg below the open loop's flutter speed
    (0.8669 V_DC, the paper's 0.86); the open loop has no loop to break."""
    import flexfly
    path = Path(__file__).resolve().parents[2] / "scenarios" / "control" / "case1_canard.toml"
    sc = flexfly.Scenario.load(str(path))
    m = flexfly.margins(sc, to_ratio=0.86, steps=8)
    assert abs(m["limit_speed"] / m["reference_speed"] - 0.8669) < 1e-3
    assert len(m["points"]) == 8 and all(p["meets"] for p in m["points"])
    assert all(p["gain_margin_up_db"] >= 6.0 for p in m["points"])
    with pytest.raises(flexfly.FlexflyError, match="no control loop"):
        flexfly.margins(sc.set("control.closed", False))


def test_a_law_set_from_numpy_equals_the_cli_set():
    """A gain matrix, a sensor list and an actuator table set from Python give the CLI's
    `--set` result; a value with no TOML form is refused naming the key."""
    sets = {
        "control.law.sensors": (["pitch_rate", "tip_rate"], '["pitch_rate", "tip_rate"]'),
        "control.law.gain": (np.array([[0.3, 0.05]]), "[[0.3, 0.05]]"),
        "control.surface.0.actuator": ({"natural_frequency": 90.0, "damping": 0.5},
                                       "{ natural_frequency = 90.0, damping = 0.5 }"),
    }
    sc = flexfly.Scenario.load(CANARD).set({k: v for k, (v, _) in sets.items()})
    args = [a for k, (_, text) in sets.items() for a in ("--set", f"{k}={text}")]
    want = json.loads(cli("stability", CANARD, "--json", *args))
    got = flexfly.stability(sc)
    close(got, want)
    # One at a time, a law's sensors and gain cannot pass the check apart.
    with pytest.raises(flexfly.FlexflyError, match="control.law.gain"):
        flexfly.Scenario.load(CANARD).set("control.law.sensors", ["pitch_rate", "tip_rate"])
    # The law changed: the bundled one's flutter onset is 1.175 V_DC (divergence).
    base = json.loads(cli("stability", CANARD, "--json"))
    assert got["critical_speed"] != base["critical_speed"]
    with pytest.raises(flexfly.FlexflyError, match="^set control.law.gain: expected"):
        sc.set("control.law.gain", [[object()]])


def test_gust_load_alleviation_equals_the_cli_json():
    sets = ["flight.speed_ratio=0.8", "simulation.duration=3"]
    sc = flexfly.Scenario.load(CANARD).set({k: float(v) for k, v in (x.split("=") for x in sets)})
    got = flexfly.gust_loads(sc, steps=9, alleviation=True)
    want = json.loads(cli("gust-loads", CANARD, "--steps", "9", "--alleviation", "--json",
                          *[a for x in sets for a in ("--set", x)]))
    close(got, want)
    moment = next(c for c in got["channels"] if c["channel"] == "root_bending_moment")
    assert moment["reduction_percent"] > 10.0


def test_turbulence_alleviation_equals_the_cli_json_and_refuses_monte_carlo():
    sc = flexfly.Scenario.load(CANARD).set("flight.speed_ratio", 0.8)
    got = flexfly.turbulence(sc, alleviation=True)
    want = json.loads(cli("turbulence", CANARD, "--alleviation", "--json",
                          "--set", "flight.speed_ratio=0.8"))
    close(got, want)
    with pytest.raises(flexfly.FlexflyError, match="^monte_carlo"):
        flexfly.turbulence(sc, alleviation=True, monte_carlo=3)


def test_design_equals_the_cli_json_and_its_law_flies():
    ideal = ROOT / "scenarios" / "control" / "case1_ideal_canard.toml"
    weights = {"plunge": 1.0, "pitch": 1.0, "tip_deflection": 10.0}
    got = flexfly.design(flexfly.Scenario.load(ideal), weights)
    want = json.loads(cli("design", ideal, "--json",
                          *[a for k, w in weights.items() for a in ("--weight", f"{k}={w}")]))
    toml = got.pop("toml")
    close(got, want)
    # The law flown: the scenario without its [control] tables, plus the designed ones.
    text = ideal.read_text().split("[[control.surface]]")[0] + toml
    flown = flexfly.modes(flexfly.Scenario.from_toml(text, path=str(ideal)))
    roots = np.array([complex(re, im) for re, im in got["closed_roots"]])
    for r in roots:
        assert np.min(np.abs(flown.eigenvalues - r)) <= 1e-8 * np.abs(roots).max(), r
    with pytest.raises(flexfly.FlexflyError, match="weights"):
        flexfly.design(flexfly.Scenario.load(ideal), {"no_such_output": 1.0})


def test_gust_loads_equal_the_cli_json_and_refuse_bad_options():
    gust = ROOT / "scenarios" / "gust_1cos.toml"
    sc = flexfly.Scenario.load(gust)
    got = flexfly.gust_loads(sc, from_gradient=50.0, to_gradient=300.0, steps=4, fg=0.5, start=0.2)
    want = json.loads(cli("gust-loads", gust, "--from", "50", "--to", "300", "--steps", "4",
                          "--fg", "0.5", "--start", "0.2", "--json"))
    close(json.loads(json.dumps(got, sort_keys=True)), want)  # the CLI prints keys sorted
    assert np.allclose([r["gradient"] for r in got["runs"]], np.linspace(50.0, 300.0, 4), rtol=1e-12)
    for kwargs, key in [({"steps": 1}, "steps"), ({"fg": 0.0}, "fg"),
                        ({"from_gradient": 200.0, "to_gradient": 100.0}, "from_gradient"),
                        ({"start": float("nan")}, "start")]:
        with pytest.raises(flexfly.FlexflyError, match=key):
            flexfly.gust_loads(sc, **kwargs)


DRYDEN = ROOT / "scenarios" / "dryden.toml"
CANARD = ROOT / "scenarios" / "control" / "case1_canard.toml"
TWO_MODE = ROOT / "tests" / "data" / "two_mode.csv"


def sorted_json(v):
    """A JSON value with its keys sorted, as the CLI prints them."""
    return json.loads(json.dumps(v, sort_keys=True))


def test_turbulence_equals_the_cli_json():
    sc = flexfly.Scenario.load(DRYDEN)
    got = sorted_json(flexfly.turbulence(sc, frequencies=400))
    want = json.loads(cli("turbulence", DRYDEN, "--frequencies", "400", "--json"))
    close(got, want)
    assert got["spectrum"] == "dryden" and got["sigma"] == 5.0 and got["scale_length"] == 1750.0
    assert got["source"] == "the scenario's gust[0]" and len(got["frequencies"]) == 400
    # Given options: `source` names them as each front end spells them, the rest is equal.
    got = sorted_json(flexfly.turbulence(sc, spectrum="von-karman", sigma=2.0, fg=0.5,
                                         frequencies=300))
    want = json.loads(cli("turbulence", DRYDEN, "--spectrum", "von-karman", "--sigma", "2",
                          "--fg", "0.5", "--frequencies", "300", "--json"))
    assert got.pop("source") == "the scenario's gust[0] with spectrum, sigma"
    assert want.pop("source") == "the scenario's gust[0] with --spectrum, --sigma"
    close(got, want)
    assert got["scale_length"] == 2500.0, "von Karman's default L, not the Dryden gust's"
    got = sorted_json(flexfly.turbulence(sc, u_sigma=42.5, frequencies=200))
    want = json.loads(cli("turbulence", DRYDEN, "--u-sigma", "42.5", "--frequencies", "200",
                          "--json"))
    assert (got["design"].pop("source"), want["design"].pop("source")) == ("u_sigma", "--u-sigma")
    close(got, want)
    assert got["design"]["u_sigma"] == 42.5


def test_turbulence_monte_carlo_equals_the_cli_json():
    sc = flexfly.Scenario.load(DRYDEN)
    got = sorted_json(flexfly.turbulence(sc, monte_carlo=6, duration=4.0, settle=1.0, seed=3,
                                         frequencies=200))
    want = json.loads(cli("turbulence", DRYDEN, "--monte-carlo", "6", "--duration", "4",
                          "--settle", "1", "--seed", "3", "--frequencies", "200", "-q", "--json"))
    close(got, want)
    mc = got["monte_carlo"]
    assert mc["runs"] == 6 and mc["per_run"]["seeds"] == [3, 4, 5, 6, 7, 8]
    assert all(o["ci_low"] <= o["rms"] <= o["ci_high"] for o in mc["outputs"])


@pytest.mark.parametrize("kwargs, arg", [
    ({"frequencies": 10}, "frequencies"), ({"fg": 1.5}, "fg"), ({"sigma": 0.0}, "sigma"),
    ({"scale": -1.0}, "scale"), ({"u_sigma": float("inf")}, "u_sigma"),
    ({"monte_carlo": 1}, "monte_carlo"), ({"monte_carlo": 2, "duration": 0.0}, "duration"),
    ({"monte_carlo": 2, "settle": -1.0}, "settle"), ({"spectrum": "pink"}, "spectrum"),
])
def test_turbulence_refuses_bad_options_naming_the_argument(kwargs, arg):
    with pytest.raises(flexfly.FlexflyError, match=f"^{arg}: expected"):
        flexfly.turbulence(flexfly.Scenario.load(DRYDEN), **kwargs)


def two_mode_record():
    """tests/data/two_mode.csv as numpy reads it: the times and the channels by name."""
    with open(TWO_MODE) as f:
        rows = list(csv.reader(f))
    data = np.array(rows[1:], dtype=float)
    return data[:, 0], {name: data[:, j + 1] for j, name in enumerate(rows[0][1:])}


def test_identify_equals_the_cli_json_on_the_same_record():
    t, channels = two_mode_record()
    want = json.loads(cli("identify", TWO_MODE, "--json"))
    got = sorted_json(flexfly.identify(channels, time=t))
    close(got, want)
    assert got["channels"] == ["acc_a", "acc_b", "acc_c"] and len(got["modes"]) >= 2
    # The same samples as a 2-D array with names, against a scenario's eigenvalues, in segments.
    array = np.column_stack(list(channels.values()))
    got = sorted_json(flexfly.identify(array, time=t, names=list(channels), segments=3,
                                       max_order=16, against=flexfly.Scenario.load(CASE1)))
    want = json.loads(cli("identify", TWO_MODE, "--segments", "3", "--max-order", "16",
                          "--against", CASE1, "--json"))
    close(got, want)
    assert got["against"] and all(m["segments"]["segments"] == 3 for m in got["modes"])


def test_identify_with_dt_equals_the_cli_on_a_csv_it_writes(tmp_path):
    """A record made here (two decaying modes, sampled every dt) written as CSV for the CLI and
    given to Python as an array with its times (equal to 1e-12) or with `dt` (the CLI takes dt
    as the median step of the printed times, an ulp off: equal to 1e-9, noise-level spreads
    to 1e-12 absolute)."""
    dt, n = 0.004, 1500
    t = np.arange(n) * dt
    y = np.column_stack([
        np.exp(-0.3 * t) * np.cos(9.0 * t) + 0.4 * np.exp(-0.8 * t) * np.sin(23.0 * t),
        0.7 * np.exp(-0.3 * t) * np.sin(9.0 * t + 0.2) - np.exp(-0.8 * t) * np.cos(23.0 * t),
    ])
    path = tmp_path / "rec.csv"
    with open(path, "w") as f:
        f.write("t_s,y0,y1\n")
        for k in range(n):
            f.write(f"{float(t[k])!r},{float(y[k, 0])!r},{float(y[k, 1])!r}\n")
    for method in ["era", "next-era"]:
        want = json.loads(cli("identify", path, "--method", method, "--max-order", "8", "--json"))
        got = sorted_json(flexfly.identify(y, time=t, method=method, max_order=8))
        close(got, want, rel=1e-12)
        got = sorted_json(flexfly.identify(y, dt=dt, method=method, max_order=8))
        close(got, want, rel=1e-9, abs_tol=1e-12)
    got = flexfly.identify(y, dt=dt, max_order=8)
    freqs = sorted(m["frequency"] for m in got["modes"])
    assert min(abs(f - 9.0) for f in freqs) < 1e-6 and min(abs(f - 23.0) for f in freqs) < 1e-6


@pytest.mark.parametrize("kwargs, arg", [
    ({"max_order": 2}, "max_order"), ({"segments": 1}, "segments"), ({"window": 5}, "window"),
    ({"decimate": 0}, "decimate"), ({"method": "prony"}, "method"),
    ({"dt": 0.002, "time": np.arange(3000) * 0.002}, "dt"), ({"time": None}, "dt"),
    ({"time": np.arange(3000)[::-1] * 0.002}, "time"), ({"time": np.arange(2999) * 0.002}, "time"),
    ({"dt": -1.0, "time": None}, "dt"), ({"names": ["a"]}, "names"),
])
def test_identify_refuses_bad_input_naming_the_argument(kwargs, arg):
    t, channels = two_mode_record()
    args = {"time": t, **kwargs}
    data = np.column_stack(list(channels.values())) if "names" in kwargs else channels
    with pytest.raises(flexfly.FlexflyError, match=f"^{arg}"):
        flexfly.identify(data, **args)


def test_identify_refuses_bad_data_naming_it():
    t, channels = two_mode_record()
    with pytest.raises(flexfly.FlexflyError, match="^data: expected at least 50 samples"):
        flexfly.identify({"a": channels["acc_a"][:20]}, dt=0.002)
    bad = channels["acc_a"].copy()
    bad[7] = np.nan
    with pytest.raises(flexfly.FlexflyError, match="^data: expected finite numbers, found NaN at sample 7"):
        flexfly.identify({"a": bad}, time=t)
    with pytest.raises(flexfly.FlexflyError, match="^data: expected channels of one length"):
        flexfly.identify({"a": bad, "b": bad[:100]}, time=t)
    with pytest.raises(flexfly.FlexflyError, match="^data: expected a 2-D array"):
        flexfly.identify("samples", dt=0.002)


def test_sweep_equals_the_cli_json():
    sc = flexfly.Scenario.load(CASE1)
    got = flexfly.sweep(sc, "aircraft.wing_position", 0.3, 0.5, steps=3, speed_steps=151)
    want = json.loads(cli("sweep", CASE1, "--param", "aircraft.wing_position", "--from", "0.3",
                          "--to", "0.5", "--steps", "3", "--speed-steps", "151", "-q", "--json"))
    close(sorted_json(got), want)
    assert [p["value"] for p in got["points"]] == [0.3, 0.4, 0.5]
    # A 2-D map with overrides set on the scenario (the CLI's --set), second key fastest.
    sc2 = sc.set("aircraft.stabilizer_effectiveness", 0.2)
    got = flexfly.sweep(sc2, "aircraft.wing_position", 0.35, 0.45, steps=2,
                        param2="aircraft.sweep_deg", from_value2=-35.0, to_value2=-25.0, steps2=3,
                        speed_from=0.1, speed_to=2.5, speed_steps=101)
    want = json.loads(cli("sweep", CASE1, "--set", "aircraft.stabilizer_effectiveness=0.2",
                          "--param", "aircraft.wing_position", "--from", "0.35", "--to", "0.45",
                          "--steps", "2", "--param2", "aircraft.sweep_deg", "--from2", "-35",
                          "--to2", "-25", "--steps2", "3", "--speed-from", "0.1",
                          "--speed-to", "2.5", "--speed-steps", "101", "-q", "--json"))
    close(sorted_json(got), want)
    assert [(p["value"], p["value2"]) for p in got["points"]][:3] == [
        (0.35, -35.0), (0.35, -30.0), (0.35, -25.0)]


def test_sweep_of_a_model_file_equals_the_cli_json():
    got = flexfly.sweep(flexfly.Scenario.load(TYPICAL), "flight.density", 0.8, 1.2, steps=3,
                        speed_steps=101)
    want = json.loads(cli("sweep", TYPICAL, "--param", "flight.density", "--from", "0.8",
                          "--to", "1.2", "--steps", "3", "--speed-steps", "101", "-q", "--json"))
    close(sorted_json(got), want)
    assert all(p["flutter"] for p in got["points"])


@pytest.mark.parametrize("kwargs, arg", [
    ({"steps": 0}, "param"), ({"to_value": float("nan")}, "param"),
    ({"speed_steps": 2}, "speed_steps"), ({"speed_from": 2.0, "speed_to": 1.0}, "speed_from"),
    ({"param2": "aircraft.wing_position", "from_value2": 0.3, "to_value2": 0.4}, "param2"),
    ({"param2": "aircraft.sweep_deg"}, "param2"), ({"from_value2": 1.0}, "from_value2"),
    ({"steps": 10_000, "param2": "aircraft.sweep_deg", "from_value2": -30.0, "to_value2": -20.0,
      "steps2": 10_000}, "steps/steps2"),
])
def test_sweep_refuses_bad_options_naming_the_argument(kwargs, arg):
    args = {"param": "aircraft.wing_position", "from_value": 0.3, "to_value": 0.5, **kwargs}
    with pytest.raises(flexfly.FlexflyError, match=f"^{arg}"):
        flexfly.sweep(flexfly.Scenario.load(CASE1), **args)


LONG_CALLS = {
    # Stable turbulence flown by rk4 at 1000 steps per sample for 1e5 s: half an hour of work.
    "simulate": "flexfly.simulate(flexfly.Scenario.load(DRYDEN).set('simulation.duration', 1e5)"
                ".set('simulation.method', 'rk4').set('simulation.output_rate', 100.0)"
                ".set('simulation.step', 1e-5))",
    "monte_carlo": "flexfly.turbulence(flexfly.Scenario.load(DRYDEN), monte_carlo=100000, "
                   "duration=1000.0)",
    "sweep": "flexfly.sweep(sc, 'aircraft.wing_position', 0.3, 0.5, steps=20000, "
             "speed_steps=100001)",
    # The eigenvalues of a 60-mode model (120 states) at 200001 speeds.
    "stability": "flexfly.stability(big(60), from_ratio=0.1, to_ratio=2.0, steps=200001)",
    # 2000 gradients, each flown for 1e4 s.
    "gust_loads": "flexfly.gust_loads(flexfly.Scenario.load(DRYDEN)"
                  ".set('simulation.duration', 1e4), steps=2000)",
    # The canard loop broken at 200000 speeds.
    "margins": "flexfly.margins(flexfly.Scenario.load(CANARD), steps=200000)",
    # Order-200 ERA on the whole record and on each of its 100 segments (2.5 s each).
    "identify": "flexfly.identify(np.random.default_rng(0).standard_normal((400_000, 2)), "
                "dt=1e-3, max_order=200, segments=100, decimate=1)",
}

CHILD_PRELUDE = """\
import sys, time, flexfly
import numpy as np


def big(n):
    \"\"\"A stable n-mode model with a weak random aerodynamic coupling.\"\"\"
    rng = np.random.default_rng(1)
    model = flexfly.Model.from_arrays(
        mass=np.eye(n), stiffness=np.diag((1.0 + np.arange(n)) ** 2),
        damping=0.01 * np.eye(n), A0=1e-3 * rng.standard_normal((n, n)),
        reference_length=1.0, reference_speed=100.0)
    return flexfly.Scenario.from_model(model, density=1.225, speed=50.0)
"""


@pytest.mark.parametrize("call", sorted(LONG_CALLS))
def test_ctrl_c_interrupts_a_long_call(call):
    """SIGINT to a Python process inside a long call: KeyboardInterrupt, promptly (the call
    alone would take minutes)."""
    import signal
    import sys
    import time

    child = (
        CHILD_PRELUDE
        + f"DRYDEN = {str(DRYDEN)!r}\n"
        f"CANARD = {str(CANARD)!r}\n"
        f"sc = flexfly.Scenario.load({str(CASE1)!r})\n"
        "print('ready', flush=True)\n"
        "t0 = time.monotonic()\n"
        "try:\n"
        f"    {LONG_CALLS[call]}\n"
        "except KeyboardInterrupt:\n"
        "    print(f'interrupted after {time.monotonic() - t0:.2f} s', flush=True)\n"
        "    sys.exit(3)\n"
        "print('finished', flush=True)\n"
    )
    p = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "ready", p.stderr.read()
        time.sleep(1.0)
        assert p.poll() is None, "the long call ended by itself"
        sent = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=20)
        waited = time.monotonic() - sent
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert p.returncode == 3, (p.returncode, out, err)
    assert out.startswith("interrupted after"), out
    assert waited < 20.0, waited


def test_interruptible_calls_run_from_another_thread_too():
    """Off the main thread no signal handler runs: the call just waits for its worker and
    gives what the main thread's call gives."""
    import threading

    sc = flexfly.Scenario.load(CASE1)
    args = ("aircraft.wing_position", 0.3, 0.5)
    kw = {"steps": 3, "speed_steps": 151}
    out = {}
    th = threading.Thread(target=lambda: out.update(r=flexfly.sweep(sc, *args, **kw)))
    th.start()
    th.join()
    assert out["r"] == flexfly.sweep(sc, *args, **kw)
    run = flexfly.simulate(sc.set("simulation.duration", 0.5))
    got = []
    th = threading.Thread(target=lambda: got.append(flexfly.simulate(sc.set("simulation.duration", 0.5))))
    th.start()
    th.join()
    np.testing.assert_array_equal(got[0].channels["pitch"], run.channels["pitch"])
