"""Checks what `mintime reproduce <paper> --out DIR --json FILE` wrote: the records' schema, that
every record with a tolerance meets it, the CSV headers and the figures.

Usage: check_reproduction.py RECORDS.json DIR MIN_FIGURES [HEADER|any]"""
import json
import math
import os
import sys

FIELDS = {"quantity", "published", "computed", "unit", "tolerance", "note"}


def main(json_path, out_dir, min_figures, header=None):
    with open(json_path) as f:
        records = json.load(f)
    assert isinstance(records, list) and records, "records must be a non-empty list"
    for r in records:
        assert set(r) == FIELDS, f"record fields {sorted(r)}"
        if r["tolerance"] is not None:
            p, c = r["published"], r["computed"]
            assert p is not None and c is not None, r["quantity"]
            assert abs(c - p) <= r["tolerance"] * abs(p), f"{r['quantity']}: {c} vs {p}"
    with open(os.path.join(out_dir, "records.json")) as f:
        assert json.load(f) == records, "records.json differs from --json output"
    csvs = [n for n in os.listdir(out_dir) if n.endswith(".csv")]
    assert csvs, "no CSV written"
    for name in csvs:
        with open(os.path.join(out_dir, name)) as f:
            columns = f.readline().strip().split(",")
            assert columns and all(columns), f"{name}: empty column name"
            if header not in (None, "any"):
                assert ",".join(columns) == header, name
            else:
                assert columns[0] in ("t", "eps") or header == "any", f"{name}: {columns[0]}"
            row = [float(v) for v in f.readline().split(",")]
            assert len(row) == len(columns), f"{name}: {len(row)} values, {len(columns)} columns"
            # Curve tables hold NaN where a curve does not exist; responses are finite throughout.
            finite = [math.isfinite(v) for v in row]
            assert any(finite) if header == "any" else all(finite), name
    pngs = [n for n in os.listdir(out_dir) if n.endswith(".png")]
    assert len(pngs) >= min_figures, f"only {len(pngs)} figures"
    for name in pngs:
        with open(os.path.join(out_dir, name), "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", name
    print(f"{len(records)} records, {len(csvs)} CSV files, {len(pngs)} figures: ok")


if __name__ == "__main__":
    # An optional fourth argument names the CSV header every file must have ("any": not checked,
    # NaN allowed); without it every CSV starts with a t or eps column and holds finite numbers.
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), *sys.argv[4:5])
