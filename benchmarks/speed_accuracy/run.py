#!/usr/bin/env python3
"""Speed-accuracy study: Baldock et al. (2012) rows at several particle spacings and sound speeds.

Each point is one case of the validation campaign (overtop.validation, the same template and
physics as `overtop validation baldock2012`) run with 1 thread; its wall time and its error
against the laboratory value are appended to results.csv beside this script (with the commit, the
machine and its load average), and plot.png shows, per kind, the mean |error| over the rows
run at each spacing against their median wall time, one line per setting.

    python3 benchmarks/speed_accuracy/run.py --case runup:3 --dp 0.02 0.014 0.01 --coefsound 20 10
    python3 benchmarks/speed_accuracy/run.py --plot-only
    python3 benchmarks/speed_accuracy/run.py --from-campaign runs/baldock2012 \
        --note "overtop validation --resolution medium, two cases at a time" \
        --numerics wall_friction=log-law --boundary mdbc

Runs resume: a point already in the work folder (-o) with the same settings is read back.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import provenance  # noqa: E402  (benchmarks/provenance.py)

RESULTS = HERE / "results.csv"
FIELDS = ["commit", "machine", "load_before", "kind", "row", "d", "H", "Z", "dp", "coefsound",
          "boundary", "numerics", "n_particles", "wall_time_s", "lab", "sph", "error_pct",
          "R_strict_over_d", "R_highest_over_d", "H_toe", "status"]


def run_points(cases: list[str], dps: list[float], sounds: list[float], boundary: str,
               extra: dict[str, object], work: Path) -> None:
    from overtop.validation import run_validation

    commit, machine = provenance.commit(), provenance.machine()  # this checkout's
    for spec in cases:
        kind, _, index = spec.partition(":")
        for cs in sounds:
            for dp in dps:
                load = os.getloadavg()[0]
                numerics = {"coefsound": cs, "boundary": boundary, **extra}
                tag = "".join(f"_{k}-{v}" for k, v in sorted(extra.items()))
                folder = work / f"{kind}_{index}_dp{dp:g}_cs{cs:g}_{boundary}{tag}"
                (rec,) = run_validation([kind], dp, folder, jobs=1, threads=1,
                                        numerics=numerics, rows=[int(index)])
                row = {"commit": commit, "machine": machine, "load_before": f"{load:.2f}",
                       "kind": kind, "row": index, "coefsound": cs, "boundary": boundary,
                       "numerics": json.dumps(extra, sort_keys=True)}
                row.update({k: rec.get(k, "") for k in FIELDS if k not in row})
                _append(row)
                print(f"{spec} dp={dp:g} cs={cs:g}: error {rec.get('error_pct', float('nan')):+.1f}"
                      f" % in {rec.get('wall_time_s', float('nan')):.0f} s", flush=True)


def _append(row: dict[str, object]) -> None:
    new = not RESULTS.is_file()
    with RESULTS.open("a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        if new:
            w.writeheader()
        w.writerow(row)


def add_campaign(folder: Path, note: str, boundary: str, extra: dict[str, object]) -> None:
    """Appends the records of a finished `overtop validation baldock2012` campaign (its
    per-case JSON files in ``folder``) as points; ``note`` says how it was run."""
    from overtop.validation.baldock2012 import load_rows

    commit, machine = provenance.commit(), provenance.machine()
    records = [json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))]
    if not records:
        raise SystemExit(f"--from-campaign: no case records (*.json) in {folder}")
    for rec in records:
        rows = load_rows(rec["kind"])
        (index,) = [i for i, r in enumerate(rows)
                    if r.d == rec["d"] and r.H == rec["H"] and r.Z == rec.get("Z")]
        row: dict[str, object] = {
            "commit": commit, "machine": machine, "load_before": "campaign",
            "kind": rec["kind"], "row": index, "coefsound": 20.0, "boundary": boundary,
            "numerics": json.dumps(extra, sort_keys=True)}
        row.update({k: rec.get(k, "") for k in FIELDS if k not in row})
        row["status"] = f"campaign record ({note}; engine {rec['engine']}): {rec['status']}"
        _append(row)
        print(f"{rec['case']}: error {rec['error_pct']:+.1f} % in {rec['wall_time_s']:.0f} s")


def plot() -> Path:
    """plot.png: per kind (run-up, overtopping), one line per setting (sound speed, walls, other
    numerics) through its spacings: the mean |error| over the rows run at that spacing against
    their median wall time, each point labelled with dp and the number of rows."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with RESULTS.open() as f:
        rows = [r for r in csv.DictReader(f) if r["error_pct"] and r["wall_time_s"]]
    kinds = ("runup", "overtopping")
    fig, axes = plt.subplots(1, 2, figsize=(13.0, 5.2))
    for ax, kind in zip(axes, kinds, strict=True):
        groups: dict[str, dict[float, list[dict[str, str]]]] = {}
        for r in rows:
            if r["kind"] != kind:
                continue
            extra = json.loads(r.get("numerics") or "{}")
            if "wall function v1" in r["status"]:  # superseded version, kept apart
                extra["version"] = "v1"
            more = ", ".join(f"{k} {v}" for k, v in sorted(extra.items()))
            setting = f"c {float(r['coefsound']):g}, {r['boundary']}"
            setting += f", {more}" if more else ""
            groups.setdefault(setting, {}).setdefault(round(float(r["dp"]), 4), []).append(r)
        for setting, by_dp in sorted(groups.items()):
            pts = sorted(
                (statistics.median(float(r["wall_time_s"]) for r in rs),
                 statistics.fmean(abs(float(r["error_pct"])) for r in rs), dp, len(rs))
                for dp, rs in by_dp.items())
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=setting)
            for t, e, dp, n in pts:
                ax.annotate(f"{dp * 1000:.3g} mm ({n})", (t, e), fontsize=7, xytext=(3, 3),
                            textcoords="offset points")
        ax.set_xscale("log")
        ax.set_ylim(bottom=0.0)
        ax.set_xlabel("median wall time per case, 1 thread (s)")
        ax.set_ylabel("mean |error| against the laboratory (%)")
        ax.set_title(f"{'run-up' if kind == 'runup' else 'overtopping'}: "
                     "label = dp (rows averaged)")
        ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=1)
    fig.suptitle("Baldock et al. (2012): error against wall time (benchmarks/speed_accuracy)")
    fig.tight_layout()
    out = HERE / "plot.png"
    fig.savefig(out, dpi=120)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", nargs="+", default=["runup:3"], help="KIND:ROW (row index)")
    ap.add_argument("--dp", nargs="+", type=float, default=[0.02, 0.014, 0.01])
    ap.add_argument("--coefsound", nargs="+", type=float, default=[20.0, 10.0])
    ap.add_argument("--boundary", default="dbc")
    ap.add_argument("--numerics", action="append", default=[], metavar="KEY=VALUE",
                    help="another [numerics] setting, e.g. wall_friction=log-law (repeatable)")
    ap.add_argument("-o", "--work", type=Path, default=Path("runs/speed_accuracy"))
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--from-campaign", type=Path, metavar="DIR",
                    help="append the records of a finished validation campaign in DIR instead "
                         "of running points (with --note, --boundary, --numerics as it ran)")
    ap.add_argument("--note", default="", help="how the campaign was run (--from-campaign)")
    a = ap.parse_args()
    from overtop.cli import _numerics_overrides

    if a.from_campaign is not None:
        add_campaign(a.from_campaign, a.note, a.boundary, _numerics_overrides(a.numerics))
    elif not a.plot_only:
        run_points(a.case, a.dp, a.coefsound, a.boundary, _numerics_overrides(a.numerics), a.work)
    print(plot())


if __name__ == "__main__":
    main()
