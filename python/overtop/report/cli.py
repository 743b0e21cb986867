"""``overtop report``: comparison reports of SPH runs against the formulas.

``overtop report RUN.h5`` writes ``RUN_report.html`` / ``.md`` / ``.csv`` beside the run (or in
``-o DIR``). Several runs, or a folder of runs, give one campaign report (``--name``, default
``campaign``) in ``-o DIR`` (default the current folder); ``--each`` adds every run's own report.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any


def _run_files(paths: list[str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(p.glob("*.h5"))
            if not found:
                raise FileNotFoundError(f"no run files (*.h5) in {p}")
            files.extend(found)
        else:
            files.append(p)
    return files


def _window(args: argparse.Namespace) -> tuple[float, float] | None:
    if args.start is None and args.end is None:
        return None
    return (args.start if args.start is not None else 0.0,
            args.end if args.end is not None else float("inf"))


def _cmd_report(args: argparse.Namespace) -> int:
    from .campaign import write_campaign_report
    from .single import write_report

    files = _run_files(args.runs)
    window = _window(args)
    written: list[Path] = []
    if len(files) == 1 and not args.campaign and not Path(args.runs[0]).is_dir():
        written += list(write_report(files[0], args.output, gauge=args.gauge, window=window))
    else:
        out = Path(args.output) if args.output is not None else Path.cwd()
        written += list(write_campaign_report(files, out, name=args.name, gauge=args.gauge,
                                              window=window))
        if args.each:
            for f in files:
                try:
                    written += list(write_report(f, out, gauge=args.gauge, window=window))
                except (ValueError, KeyError, OSError) as exc:
                    print(f"overtop report: {f}: skipped ({exc})", file=sys.stderr)
    for p in written:
        print(p)
    return 0


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Adds the ``report`` sub-command to the ``overtop`` CLI."""
    p = subparsers.add_parser(
        "report",
        help="compare SPH runs with the empirical formulas (HTML, Markdown, CSV)",
        description="Derive the incident waves from a run's toe gauge, take the SPH run-up and "
        "overtopping, evaluate the applicable formulas and write a self-contained HTML report "
        "with Markdown and CSV tables. One run: a single-run report; several runs or a folder: "
        "a campaign report.",
    )
    p.add_argument("runs", nargs="+", help="run files (.h5) or folders of them")
    p.add_argument("-o", "--output", help="output folder (default: beside a single run, the "
                   "current folder for a campaign)")
    p.add_argument("--gauge", type=int, help="gauge index to analyse (default: the gauge "
                   "nearest the toe of the run-up slope)")
    p.add_argument("--start", type=float, help="start of the analysis window (s)")
    p.add_argument("--end", type=float, help="end of the analysis window (s)")
    p.add_argument("--campaign", action="store_true", help="a campaign report even for one run")
    p.add_argument("--name", default="campaign", help="campaign report file name (no suffix)")
    p.add_argument("--each", action="store_true", help="with a campaign, also write each run's "
                   "own report")
    p.set_defaults(func=_cmd_report)
    return p
