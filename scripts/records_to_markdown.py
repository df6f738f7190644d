"""Prints a reproduction's records.json as a Markdown table (used for docs/reproductions/)."""
import json
import sys


def number(value):
    return "—" if value is None else f"{value:.6g}"


def main(path):
    with open(path) as f:
        records = json.load(f)
    print("| quantity | published | ours | rel. diff | unit | tolerance | note |")
    print("|---|---|---|---|---|---|---|")
    for r in records:
        published, computed = r["published"], r["computed"]
        diff = "—"
        if published not in (None, 0) and computed is not None:
            diff = f"{100 * (computed - published) / abs(published):+.2f} %"
        tolerance = "—" if r["tolerance"] is None else f"{100 * r['tolerance']:g} %"
        print(f"| {r['quantity']} | {number(published)} | {number(computed)} | {diff} "
              f"| {r['unit']} | {tolerance} | {r['note']} |")


if __name__ == "__main__":
    main(sys.argv[1])
