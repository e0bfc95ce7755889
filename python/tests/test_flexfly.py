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


def close(a, b, rel=1e-12, path="$"):
    """JSON values equal: same keys and lengths, numbers within `rel` (relative)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), f"{path}: keys {list(a)} vs {list(b)}"
        for k in a:
            close(a[k], b[k], rel, f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths"
        for i, (x, y) in enumerate(zip(a, b)):
            close(x, y, rel, f"{path}[{i}]")
    elif isinstance(a, (int, float)) and not isinstance(a, bool):
        assert abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), f"{path}: {a} vs {b}"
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
