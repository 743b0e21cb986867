"""A stand-in runner that does not run the engine: for testing campaigns, clusters and plumbing.

``overtop sweep campaign.toml --runner overtop.sweep.dryrun:dry_run`` expands and "runs" every
case in a fraction of a second: it checks a few parameters the way the engine would
(``resolution.dp`` > 0, ``wave.height`` > 0 and H/d < 0.78), writes a small HDF5 file shaped like
a result, and returns a summary whose run-up is Synolakis's (1987) law for a solitary wave on a
plane beach, ``R/d = 2.831 sqrt(cot β) (H/d)^(5/4)`` (J. Fluid Mech. 185), so that tables look
plausible. Nothing it returns is a simulation result, and results of a dry run never count as
results of a real run: the runner's name enters each case's hash.
"""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np


class DryRunCaseError(ValueError):
    """An invalid case, as the engine's CaseError would report it ("key.path: reason")."""


def _get(case: Mapping[str, Any], *keys: str | int, default: Any = None) -> Any:
    node: Any = case
    for key in keys:
        try:
            node = node[key]
        except (KeyError, IndexError, TypeError):
            return default
    return node


@dataclass(frozen=True)
class DryRunner:
    """``runner(case, *, output, threads)`` that sleeps ``sleep`` seconds instead of simulating.

    counter_dir: if set, each call first appends a line (pid, time) to ``<counter_dir>/<case
    name>.runs``, so tests can count how often a case was started. cot_beta: beach slope used for
    the made-up run-up.
    """

    sleep: float = 0.0
    counter_dir: str | None = None
    cot_beta: float = 9.31

    @classmethod
    def from_env(cls) -> DryRunner:
        """Configured by OVERTOP_DRYRUN_SLEEP (s) and OVERTOP_DRYRUN_COUNTER (a folder)."""
        return cls(
            sleep=float(os.environ.get("OVERTOP_DRYRUN_SLEEP", "0")),
            counter_dir=os.environ.get("OVERTOP_DRYRUN_COUNTER") or None,
        )

    def summary(self, case: Mapping[str, Any]) -> dict[str, Any]:
        """The made-up summary of a case (see the module docstring); validates it first."""
        dp = _get(case, "resolution", "dp")
        if not isinstance(dp, (int, float)) or not dp > 0:
            raise DryRunCaseError(f"resolution.dp: must be > 0 m, got {dp!r}")
        regions = _get(case, "fluid", "region", default=[]) or []
        depth = float(_get(regions, 0, "level", default=math.nan))
        area = sum(
            float(r.get("level", 0.0)) * float(np.ptp(r.get("x", [0.0, 0.0]))) for r in regions
        )
        runup = math.nan
        if "wave" in case:
            height = _get(case, "wave", "height")
            if not isinstance(height, (int, float)) or not height > 0:
                raise DryRunCaseError(f"wave.height: must be > 0 m, got {height!r}")
            if depth > 0 and height / depth >= 0.78:
                raise DryRunCaseError(
                    f"wave.height: H/d = {height / depth:.3f} is above the limiting 0.78"
                )
            runup = 2.831 * depth * math.sqrt(self.cot_beta) * (height / depth) ** 1.25
        crest = _get(case, "measure", "overtopping", "crest_level", default=None)
        volume = math.nan
        if crest is not None and runup > crest:
            volume = 1000.0 * 0.1 * (runup - crest) ** 2  # L/m, a smooth made-up function
        return {
            "runup_max_m": runup,
            "overtopping_volume_L_per_m": volume,
            "n_particles": int(round(area / dp**2)),
            "dp_m": float(dp),
        }

    def __call__(self, case: Mapping[str, Any], *, output: Path, threads: int) -> dict[str, Any]:
        name = str(_get(case, "case", "name", default="case"))
        if self.counter_dir is not None:
            counter = Path(self.counter_dir)
            counter.mkdir(parents=True, exist_ok=True)
            with open(counter / f"{name}.runs", "a", encoding="utf-8") as f:
                f.write(f"{os.getpid()} {time.time():.6f}\n")
        t0 = time.perf_counter()
        summary = self.summary(case)
        time.sleep(self.sleep)
        end_time = float(_get(case, "run", "end_time", default=1.0))
        t = np.linspace(0.0, end_time, 11)
        runup = summary["runup_max_m"] * np.sin(0.5 * np.pi * t / end_time)
        with h5py.File(output, "w") as f:
            f.attrs["case_name"] = name
            f.attrs["code"] = "overtop.sweep.dryrun (not a simulation)"
            f.attrs["case_json"] = json.dumps(case, sort_keys=True, default=str)
            f.attrs["threads"] = threads
            f.create_dataset("series/time", data=t).attrs["unit"] = "s"
            f.create_dataset("series/runup", data=runup).attrs["unit"] = "m"
        summary["wall_time_s"] = time.perf_counter() - t0
        return summary


#: The dry runner configured from the environment (``--runner overtop.sweep.dryrun:dry_run``).
dry_run = DryRunner.from_env()
