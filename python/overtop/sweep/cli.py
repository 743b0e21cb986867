"""``overtop sweep``: run a campaign file (see docs/campaigns.md).

Exit status: 0 when every case is complete, 1 when some case failed, 2 for an invalid campaign
file or arguments, 130 when interrupted (the completed cases are kept; re-run to finish).
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from overtop.sweep.campaign import CampaignError, load_campaign

DESCRIPTION = """\
Expand a campaign file (a base case plus parameter rows, grids and derived values) into named
cases and run those that are not already complete, on a local Dask cluster sized so that
cases x threads per case fit the cores, or on the cluster at --scheduler. Results go to the
campaign directory (one folder per case, written atomically) and the table campaign.csv is
rebuilt from them. Re-running the same command resumes: complete cases are skipped, failed and
unfinished ones run again."""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Adds the ``sweep`` command to an ``argparse`` subparsers object."""
    p = subparsers.add_parser(
        "sweep",
        help="run a campaign of cases (local Dask cluster or --scheduler)",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _arguments(p)
    p.set_defaults(func=run)
    return p


def _arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("campaign", type=Path, help="campaign TOML file")
    p.add_argument(
        "-o",
        "--output",
        type=Path,
        metavar="DIR",
        help="campaign directory (default: [campaign] directory, else runs/<campaign name>)",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="connect to this Dask scheduler (tcp://host:8786) instead of a local cluster",
    )
    p.add_argument("--workers", type=int, metavar="N", help="worker processes of the local cluster")
    p.add_argument(
        "--threads-per-case",
        type=int,
        metavar="N",
        help="engine threads per case (default: [campaign] threads_per_case)",
    )
    p.add_argument(
        "--runner",
        metavar="MODULE:CALLABLE",
        help="run each case with this callable instead of overtop.simulate "
        "(e.g. overtop.sweep.dryrun:dry_run to test a campaign without the engine)",
    )
    p.add_argument(
        "--code-version",
        metavar="TEXT",
        help="code version entering each case's hash (default: the overtop version); give a "
        "new one, e.g. a commit id, to recompute cases made by another build",
    )
    p.add_argument("--dashboard", metavar="ADDRESS", help="dashboard of the local cluster (:8787)")
    p.add_argument("--list", action="store_true", help="print the cases and exit")
    p.add_argument(
        "--table-only",
        action="store_true",
        help="only rebuild campaign.csv from what is on disk",
    )
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")


def load_runner(spec: str) -> Any:
    """``"package.module:attribute"`` -> the callable it names."""
    module_name, _, attribute = spec.partition(":")
    if not module_name or not attribute:
        raise ValueError(f"--runner: expected MODULE:CALLABLE, got {spec!r}")
    try:
        target: Any = importlib.import_module(module_name)
    except ImportError as exc:
        raise ValueError(f"--runner: cannot import {module_name!r}: {exc}") from None
    for part in attribute.split("."):
        if not hasattr(target, part):
            raise ValueError(f"--runner: {module_name!r} has no attribute {attribute!r}")
        target = getattr(target, part)
    if not callable(target):
        raise ValueError(f"--runner: {spec!r} is not callable")
    return target


def run(args: argparse.Namespace) -> int:
    """Runs the ``sweep`` command; returns the exit status."""
    from overtop.sweep.runner import print_cases, run_campaign
    from overtop.sweep.store import CampaignBusyError, CampaignStore

    try:
        campaign = load_campaign(args.campaign)
        runner = None if args.runner is None else load_runner(args.runner)
    except (CampaignError, ValueError) as exc:
        print(f"overtop sweep: error: {exc}", file=sys.stderr)
        return 2
    if args.list:
        print_cases(campaign)
        return 0
    directory = args.output or campaign.directory or Path("runs") / campaign.name
    if args.table_only:
        try:
            print(CampaignStore(directory).write_table())
        except FileNotFoundError as exc:
            print(f"overtop sweep: error: {exc}", file=sys.stderr)
            return 2
        return 0
    console = logging.StreamHandler(sys.stderr)
    console.setLevel(logging.WARNING)
    logging.getLogger("overtop.sweep").addHandler(console)
    try:
        result = run_campaign(
            campaign,
            directory=directory,
            runner=runner,
            scheduler=args.scheduler,
            n_workers=args.workers,
            threads_per_case=args.threads_per_case,
            progress=not args.quiet,
            code_version=args.code_version,
            dashboard=args.dashboard,
        )
    except CampaignBusyError as exc:
        print(f"overtop sweep: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(
            "overtop sweep: interrupted; completed cases are kept, re-run to finish",
            file=sys.stderr,
        )
        return 130
    finally:
        logging.getLogger("overtop.sweep").removeHandler(console)
    print(result.table)
    failed = [row for row in result.rows if row["status"] != "complete"]
    for row in failed:
        print(f"  {row['name']}: {row['status']}: {row.get('error') or ''}", file=sys.stderr)
    return 0 if not failed else 1


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m overtop.sweep``: the sweep command on its own."""
    parser = argparse.ArgumentParser(
        prog="overtop sweep",
        description=DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _arguments(parser)
    return run(parser.parse_args(argv))
