"""Independent check of a flexfly .rrd with the official Rerun Python SDK.

Usage: python tests/check_rrd.py RUN.rrd RUN.csv [SIGNAL CSV_COLUMN 3D_ROOT]
Asserts: the recording loads, /signals/SIGNAL on sim_time equals the CSV's CSV_COLUMN column,
and entities under 3D_ROOT exist (default: pitch, pitch_deg, /aircraft: the paper aircraft;
a model file: e.g. pitch_deg pitch_deg /geometry).
"""
import csv
import sys

from rerun.experimental import RrdReader


def main(rrd: str, csv_path: str, signal: str = "pitch", column: str = "pitch_deg", root: str = "/aircraft") -> None:
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    t_csv = [float(r["t_s"]) for r in rows]
    pitch_csv = [float(r[column]) for r in rows]

    store = RrdReader(rrd).stream().collect()
    tbl = store.reader(index="sim_time", contents=f"/signals/{signal}").to_arrow_table()
    cols = {name: tbl.column(name).to_pylist() for name in tbl.column_names}
    pitch_col = next(c for c in cols if c.startswith(f"/signals/{signal}:") and c.endswith("scalars"))
    times = cols["sim_time"]
    got = {}
    for t, cell in zip(times, cols[pitch_col]):
        if cell is None or len(cell) == 0:
            continue
        secs = t.total_seconds() if hasattr(t, "total_seconds") else t / 1e9
        got[round(secs * 1e6)] = cell[0]
    assert len(got) == len(t_csv), f"{len(got)} pitch samples in the .rrd, {len(t_csv)} rows in the CSV"
    worst = 0.0
    for t, p in zip(t_csv, pitch_csv):
        g = got[round(t * 1e6)]
        worst = max(worst, abs(g - p))
    assert worst <= 1e-12 * max(1.0, max(abs(p) for p in pitch_csv)), f"pitch differs by {worst}"

    everything = store.reader(index="sim_time", contents=f"{root}/**").to_arrow_table()
    names = everything.column_names
    assert any(n.startswith(f"{root}/") for n in names), names
    print(f"check_rrd: {len(t_csv)} {signal} samples match the CSV column {column} (max diff {worst:.3g}); {root} entities present")


if __name__ == "__main__":
    main(*sys.argv[1:])
