#!/usr/bin/python3
"""Every 3-D case through the real ralign binary, judged by check_alignment.py against the
exact surfaces and by issue 25's targets:

    ralign align --mesh cube.msh --surfaces <case>_<level>.json --out <case>_<level>.vtu

  aligned      check_alignment.py says so (on-surface nodes on the exact surface, no crossing
               tetrahedron, the faces of each surface a manifold with its topology)
  inverted     none
  quality      min >= 0.2 when the cube starts above 0.4, and the mean at most 0.02 below the
               cube's

    align_cases.py [--ralign build/core/cli/ralign] [--cases-dir examples/meshes/tets]
                   [--cases sphere ...] [--levels coarse] [--out-dir DIR] [--json PATH]

The cases are those of --cases-dir (made by examples/meshes/make_tet_cases.py; the repository
holds the h = 0.1 cube and the coarse surfaces; make the fine ones with --levels fine into
another folder). Exit 0 when every case meets the targets, 1 otherwise, 77 while the binary
cannot align tetrahedral meshes (its align has no --surfaces).
"""

import argparse
import contextlib
import io
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import check_alignment  # noqa: E402

MIN_QUALITY, START_ABOVE, MEAN_DROP = 0.2, 0.4, 0.02


def can_align_tets(binary):
    try:
        out = subprocess.run([binary, "align", "--help"], capture_output=True, text=True, timeout=60)
    except OSError:
        return False
    return "--surfaces" in out.stdout + out.stderr


def checked(argv):
    """check_alignment's exit code and summary."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = check_alignment.main(argv + ["--json"])
    return code, json.loads(out.getvalue()) if code in (0, 1) else None


def run_case(args, cube, start, name, level, out_dir):
    document = os.path.join(args.cases_dir, f"{name}_{level}.json")
    out = os.path.join(out_dir, f"{name}_{level}.vtu")
    began = time.perf_counter()
    run = subprocess.run([args.ralign, "align", "--mesh", cube, "--surfaces", document, "--out", out,
                          "--report", os.path.join(out_dir, f"{name}_{level}.json")],
                         capture_output=True, text=True)
    row = {"case": name, "level": level, "seconds": time.perf_counter() - began,
           "ralign_exit": run.returncode, "problems": []}
    if not os.path.exists(out):
        row["problems"].append(f"ralign align wrote nothing (exit {run.returncode}): {run.stderr.strip()[-300:]}")
        return row
    code, summary = checked(["--mesh", out, "--surfaces", document])
    if summary is None:
        row["problems"].append(f"check_alignment could not read {out}")
        return row
    row["check"] = summary
    row["problems"] += summary["problems"]
    q = summary["quality"]
    if start["min"] > START_ABOVE and q["min"] < MIN_QUALITY:
        row["problems"].append(f"min quality {q['min']:.3f} < {MIN_QUALITY} (the cube starts at {start['min']:.3f})")
    if q["mean"] < start["mean"] - MEAN_DROP:
        row["problems"].append(f"mean quality {q['mean']:.3f}, more than {MEAN_DROP} below the cube's "
                               f"{start['mean']:.3f}")
    if run.returncode != 0:
        row["problems"].append(f"ralign align exit {run.returncode}")
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ralign", default=os.path.join(REPO, "build", "core", "cli", "ralign"))
    ap.add_argument("--cases-dir", default=os.path.join(REPO, "examples", "meshes", "tets"))
    ap.add_argument("--cases", nargs="+", help="default: every case with a document in --cases-dir")
    ap.add_argument("--levels", nargs="+", default=["coarse"], choices=["coarse", "fine"])
    ap.add_argument("--out-dir", help="keep the aligned meshes here (default: a temporary folder)")
    ap.add_argument("--json", help="write every case's figures here")
    args = ap.parse_args()
    if not can_align_tets(args.ralign):
        print(f"skipped: {args.ralign} cannot align tetrahedral meshes (no align --surfaces)")
        return 77
    cube = os.path.join(args.cases_dir, "cube.msh")
    code, start = checked(["--mesh", cube, "--case", "sphere", "--h", "0.1"])
    start = start["quality"]
    names = args.cases or sorted({f.rsplit("_", 1)[0] for f in os.listdir(args.cases_dir)
                                  if f.endswith(".json") and "_" in f})
    rows = []
    with contextlib.ExitStack() as stack:
        out_dir = args.out_dir or stack.enter_context(tempfile.TemporaryDirectory(prefix="ralign-cases-"))
        os.makedirs(out_dir, exist_ok=True)
        for name in names:
            for level in args.levels:
                if os.path.exists(os.path.join(args.cases_dir, f"{name}_{level}.json")):
                    rows.append(run_case(args, cube, start, name, level, out_dir))
    print(f"cube: quality min {start['min']:.3f} mean {start['mean']:.3f}")
    print(f"{'case':12} {'level':7} {'time':>7} {'min q':>6} {'mean q':>6} {'inv':>4} {'cross':>5} "
          f"{'max dist/h':>10} {'area':>6}  verdict")
    for r in rows:
        c = r.get("check")
        if c:
            surfaces = c["surfaces"]
            cross = sum(s["crossing_tets"] for s in surfaces)
            dist = max((s["max_distance"] or 0) for s in surfaces) / c["h"]
            area = min(s["area_fraction"] for s in surfaces)
            print(f"{r['case']:12} {r['level']:7} {r['seconds']:6.2f}s {c['quality']['min']:6.3f} "
                  f"{c['quality']['mean']:6.3f} {c['inverted']:4d} {cross:5d} {dist:10.2e} {area:6.3f}  "
                  f"{'ok' if not r['problems'] else 'FAILED'}")
        else:
            print(f"{r['case']:12} {r['level']:7} {r['seconds']:6.2f}s  FAILED")
        for p in r["problems"]:
            print(f"    {p}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"start": start, "cases": rows}, f, indent=1)
    failed = sum(bool(r["problems"]) for r in rows)
    print(f"{len(rows) - failed} of {len(rows)} cases meet the targets")
    return 1 if failed or not rows else 0


if __name__ == "__main__":
    sys.exit(main())
