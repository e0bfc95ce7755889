"""Independent check of the deflected stabilizer in a flexfly .rrd (the Rerun Python SDK): in
every 3-D frame of /aircraft/airframe, the stabilizer outline (its 4th strip) is turned about its
quarter chord by the exaggerated deflection of the CSV's surface column, leading edge up.

Usage: python tests/check_stabilizer_rrd.py RUN.rrd RUN.csv SURFACE_COLUMN EXAGGERATION
(the CSV written by the same `flexfly simulate` run, SURFACE_COLUMN in degrees).
"""
import csv
import math
import sys

from rerun.experimental import RrdReader


def main(rrd: str, csv_path: str, column: str, ex: str) -> None:
    ex = float(ex)
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    deflection = {round(float(r["t_s"]) * 1e6): math.radians(float(r[column])) for r in rows}
    store = RrdReader(rrd).stream().collect()
    tbl = store.reader(index="sim_time", contents="/aircraft/airframe").to_arrow_table()
    strips = tbl.column(next(c for c in tbl.column_names if c.endswith(":strips"))).to_pylist()
    times = tbl.column("sim_time").to_pylist()
    checked, worst, largest = 0, 0.0, 0.0
    for t, frame in zip(times, strips):
        if not frame:
            continue
        secs = t.total_seconds() if hasattr(t, "total_seconds") else t / 1e9
        d = deflection.get(round(secs * 1e6))
        if d is None:
            continue  # a frame between output samples
        le, te = frame[3][0], frame[3][2]
        chord = math.hypot(le[0] - te[0], le[2] - te[2])
        # Leading edge 0.25 chord ahead of the pivot, trailing edge 0.75 behind: z = (0.25,
        # -0.75) chord sin(ex delta).
        want_le, want_te = 0.25 * chord * math.sin(ex * d), -0.75 * chord * math.sin(ex * d)
        worst = max(worst, abs(le[2] - want_le) / chord, abs(te[2] - want_te) / chord)
        largest = max(largest, abs(ex * d))
        checked += 1
    print(f"check_stabilizer_rrd: {checked} frames, the stabilizer turned by up to {math.degrees(largest):.2f} deg (x{ex:g}), outline within {worst:.1e} chords")
    assert checked >= 10 and largest > math.radians(1.0), (checked, largest)
    # The strips are f32: 1e-6 of a chord is their rounding.
    assert worst < 1e-5, worst


if __name__ == "__main__":
    main(*sys.argv[1:])
