"""Shared fixtures: paths to the shipped cases and data, and a tiny case builder."""

from __future__ import annotations

import signal
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data"
CASES = ROOT / "cases"


def default_sigint() -> None:
    """preexec_fn of a child process a test stops with SIGINT: Ctrl-C's default action in it.
    A test runner started in the background by a shell without job control (`pytest &`,
    `nohup`) ignores SIGINT, and a child inherits that, so without this the signal would not
    reach it, and Python would not turn it into KeyboardInterrupt."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.fixture
def cases_dir() -> Path:
    return CASES


@pytest.fixture
def data_dir() -> Path:
    return DATA


def still_tank(name: str = "tank", dp: float = 0.01, end_time: float = 0.05) -> dict:
    """A small still tank (0.1 m of water, 0.2 m wide) as a case dict."""
    return {
        "case": {"name": name},
        "fluid": {"region": [{"level": 0.1, "x": [0.0, 0.2]}]},
        "resolution": {"dp": dp},
        "domain": {"x": [-0.05, 0.25], "y": [-0.05, 0.2]},
        "wall": [{"points": [[0.0, 0.15], [0.0, 0.0], [0.2, 0.0], [0.2, 0.15]]}],
        "run": {"end_time": end_time, "output_interval": end_time / 2},
    }
