"""Robustness end to end: signals, unstable runs, output failures, determinism, absurd cases.

Each test runs the installed engine (``overtop-run`` or ``overtop.simulate``) on a tiny case and
checks what a user sees: the exit status, the message, the exception and its attributes, and the
output file (opened with h5py). docs/robustness.md describes the behaviour tested here.
"""

from __future__ import annotations

import copy
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import overtop
import pytest
from conftest import default_sigint, still_tank


def _exe() -> str:
    exe = shutil.which("overtop-run")
    assert exe, "overtop-run is not on PATH (pip install . puts it there)"
    return exe


def _toml(case: dict[str, Any]) -> str:
    """A case dict as TOML (inline tables), for the compiled CLI."""
    import json
    import math

    def value(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, float) and not math.isfinite(v):
            return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf")
        if isinstance(v, int | float):
            return repr(v)
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, dict):
            return "{ " + ", ".join(f'"{k}" = {value(x)}' for k, x in v.items()) + " }"
        return "[" + ", ".join(value(x) for x in v) + "]"

    return "".join(f'"{k}" = {value(v)}\n' for k, v in case.items())


def _write_case(tmp_path: Path, case: dict[str, Any], name: str = "case.toml") -> Path:
    path = tmp_path / name
    path.write_text(_toml(case), encoding="utf-8")
    return path


def _cli(*args: str | Path, **kw: Any) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [_exe(), *map(str, args)], capture_output=True, text=True, check=False, timeout=120, **kw
    )


def _tank(**run: Any) -> dict[str, Any]:
    case = still_tank("robust", dp=0.005, end_time=0.05)
    case["run"].update({"threads": 1, **run})
    return case


def _snapshot_count(path: Path) -> int:
    try:
        with h5py.File(path, "r", locking=False) as f:
            return len(f["snapshots"])
    except (OSError, KeyError):  # not created yet, or caught between two writes
        return 0


# ---- signals --------------------------------------------------------------------------------


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_signal_stops_the_run_and_keeps_every_snapshot(tmp_path: Path, sig: int) -> None:
    # ~70 s of wall time if left alone; stopped after 2 snapshots (about 1 s)
    case = _write_case(tmp_path, _tank(end_time=5.0, output_interval=0.05))
    out = tmp_path / "sig.h5"
    partial = tmp_path / "sig.h5.partial"
    proc = subprocess.Popen(
        [_exe(), str(case), "-o", str(out), "-q"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 60
        while _snapshot_count(partial) < 2:
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "no second snapshot within 60 s"
            time.sleep(0.1)
        before = _snapshot_count(partial)
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, stderr
    assert stdout.strip() == str(out)
    assert signal.Signals(sig).name in stderr and "complete = 0" in stderr
    assert out.is_file() and not partial.exists()
    with h5py.File(out, "r") as f:
        assert f.attrs["complete"] == 0
        assert str(f.attrs["status"]).startswith("interrupted")
        names = sorted(f["snapshots"])
        assert len(names) >= before >= 2
        n = int(f.attrs["n_particles"])
        for name in names:  # every snapshot intact: full arrays, finite
            g = f["snapshots"][name]
            assert g["x"].shape == (n,) and np.isfinite(g["x"][()]).all()
        times = [f["snapshots"][k].attrs["time"] for k in names]
        assert np.all(np.diff(times) > 0)
        assert f["series/time"][-1] == pytest.approx(times[-1])
    run = overtop.Run(out)
    assert not run.complete and run.n_snapshots == len(names)


PY_RUN = """
import sys, overtop
overtop.simulate(sys.argv[1], output=sys.argv[2])
"""


def _start_python_run(tmp_path: Path) -> tuple[subprocess.Popen[str], Path]:
    case = _write_case(tmp_path, _tank(end_time=5.0, output_interval=0.05))
    out = tmp_path / "py.h5"
    proc = subprocess.Popen(
        [sys.executable, "-c", PY_RUN, str(case), str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_sigint,
    )
    deadline = time.monotonic() + 60
    while _snapshot_count(out.with_name("py.h5.partial")) < 2:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "no second snapshot within 60 s"
        time.sleep(0.1)
    return proc, out


def test_sigint_in_python_finishes_the_file_and_raises_keyboard_interrupt(tmp_path: Path) -> None:
    proc, out = _start_python_run(tmp_path)
    try:
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode in (-signal.SIGINT, 130, 1) and "KeyboardInterrupt" in stderr
    with h5py.File(out, "r") as f:  # renamed from .partial: finished
        assert f.attrs["complete"] == 0 and str(f.attrs["status"]).startswith("interrupted")
        assert len(f["snapshots"]) >= 2


def test_sigterm_in_python_finishes_the_file(tmp_path: Path) -> None:
    proc, out = _start_python_run(tmp_path)
    try:
        proc.send_signal(signal.SIGTERM)
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 128 + signal.SIGTERM, stderr  # SystemExit(143)
    assert not out.with_name("py.h5.partial").exists()
    with h5py.File(out, "r") as f:  # renamed from .partial: finished
        assert f.attrs["complete"] == 0 and str(f.attrs["status"]).startswith("interrupted")
        assert len(f["snapshots"]) >= 2


def test_a_sigterm_handler_of_the_caller_is_left_alone(tmp_path: Path) -> None:
    seen: list[int] = []
    previous = signal.signal(signal.SIGTERM, lambda signum, frame: seen.append(signum))
    try:
        overtop.simulate(_tank(end_time=0.01, output_interval=0.01), output=tmp_path / "h.h5")
        assert signal.getsignal(signal.SIGTERM) is not signal.SIG_DFL
    finally:
        signal.signal(signal.SIGTERM, previous)
    assert signal.getsignal(signal.SIGTERM) == previous and not seen


# ---- restart ----------------------------------------------------------------------------------


def _dam(end_time: float = 0.1) -> dict[str, Any]:
    """A 0.1 m water column collapsing in a 0.3 m tank, gauges and an overtopping section."""
    return {
        "case": {"name": "dam"},
        "fluid": {"region": [{"polygon": [[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.0, 0.1]]}]},
        "resolution": {"dp": 0.005},
        "domain": {"x": [-0.05, 0.35], "y": [-0.05, 0.25]},
        "wall": [{"points": [[0.0, 0.2], [0.0, 0.0], [0.3, 0.0], [0.3, 0.2]]}],
        "measure": {"gauges": [0.05, 0.2], "overtopping": {"x": 0.2}},
        "run": {"end_time": end_time, "output_interval": 0.01, "threads": 1},
    }


def _same_runs(a: Path, b: Path) -> None:
    """Every series and every snapshot array of b equals a's, bit for bit."""
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        assert sorted(fa["series"]) == sorted(fb["series"])
        for k in fa["series"]:
            np.testing.assert_array_equal(fa["series"][k][()], fb["series"][k][()], err_msg=k)
        assert sorted(fa["snapshots"]) == sorted(fb["snapshots"])
        for name in fa["snapshots"]:
            ga, gb = fa["snapshots"][name], fb["snapshots"][name]
            assert ga.attrs["time"] == gb.attrs["time"]
            for field in ("x", "y", "u", "v", "rho", "p", "type", "id", "free_surface"):
                np.testing.assert_array_equal(ga[field][()], gb[field][()], err_msg=name + field)


def test_restart_continues_bit_for_bit(tmp_path: Path) -> None:
    """0.05 s, then a restart to 0.1 s, is the 0.1 s run: every series and snapshot identical
    (symplectic, same threads), the new file holding the first part too."""
    full = overtop.simulate(_dam(0.1), output=tmp_path / "full.h5")
    first = overtop.simulate(_dam(0.1), output=tmp_path / "first.h5", end_time=0.05)
    assert first.complete
    second = overtop.simulate(_dam(0.1), output=tmp_path / "second.h5", restart=first.path)
    assert second.complete and full.complete
    _same_runs(tmp_path / "full.h5", tmp_path / "second.h5")
    with h5py.File(tmp_path / "second.h5", "r") as f:
        assert f.attrs["restarted_from"] == str(first.path)
        assert f.attrs["restart_time"] == pytest.approx(0.05, abs=1e-3)


def test_restart_of_a_killed_cli_run_from_its_partial_file(tmp_path: Path) -> None:
    """SIGKILL leaves RUN.h5.partial; overtop-run --restart continues it from its last snapshot
    and gives what the uninterrupted run gives."""
    case = _write_case(tmp_path, _tank(end_time=5.0, output_interval=0.05))
    partial = tmp_path / "killed.h5.partial"
    proc = subprocess.Popen([_exe(), str(case), "-o", str(tmp_path / "killed.h5"), "-q"])
    try:
        deadline = time.monotonic() + 60
        while _snapshot_count(partial) < 2:
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
    finally:
        proc.kill()
        proc.wait()
    assert partial.exists() and not (tmp_path / "killed.h5").exists()
    end = "0.3"
    p = _cli(case, "-o", tmp_path / "restarted.h5", "-q", "--restart", partial, "--end-time", end)
    assert p.returncode == 0, p.stderr
    p = _cli(case, "-o", tmp_path / "straight.h5", "-q", "--end-time", end)
    assert p.returncode == 0, p.stderr
    _same_runs(tmp_path / "straight.h5", tmp_path / "restarted.h5")


def test_restart_refuses_another_case_or_the_same_file(tmp_path: Path) -> None:
    first = overtop.simulate(_dam(0.02), output=tmp_path / "first.h5")
    other = _dam(0.04)
    other["resolution"]["dp"] = 0.004
    with pytest.raises(overtop.CaseError, match=r"differs from the case.*\[resolution\]"):
        overtop.simulate(other, output=tmp_path / "x.h5", restart=first.path)
    with pytest.raises(overtop.CaseError, match="already reached"):
        overtop.simulate(_dam(0.02), output=tmp_path / "y.h5", restart=first.path)
    with pytest.raises(overtop.OutputError, match="another file"):
        overtop.simulate(_dam(0.04), output=first.path, overwrite=True, restart=first.path)
    assert not list(tmp_path.glob("[xy].h5*"))


# ---- unstable runs --------------------------------------------------------------------------

UNSTABLE = {
    "dt_fixed far too large": ({"dt_fixed": 0.005}, "fluid density out of bounds"),
    "coefsound tiny": ({"coefsound": 0.5}, "fluid density out of bounds"),
    "dt below its guard": ({"dt_min": 1.0}, "fell below its guard"),
}


@pytest.mark.parametrize("numerics,cause", UNSTABLE.values(), ids=UNSTABLE.keys())
def test_unstable_run_raises_simulation_error(
    tmp_path: Path, numerics: dict[str, float], cause: str
) -> None:
    case = _tank(end_time=0.2, output_interval=0.05)
    case["numerics"] = numerics
    out = tmp_path / "unstable.h5"
    with pytest.raises(overtop.SimulationError) as info:
        overtop.simulate(case, output=out)
    e = info.value
    assert isinstance(e, RuntimeError)
    assert cause in e.cause and cause in str(e)
    assert e.time >= 0 and e.step >= 0
    assert f"t = {e.time:g} s" in str(e) and f"step {e.step}" in str(e)
    assert len(e.ids) == len(e.positions)
    if "guard" not in cause:  # the particles that went wrong, named in the message
        assert len(e.ids) > 0
        assert f"id {e.ids[0]} at" in str(e)
    with h5py.File(out, "r") as f:
        assert f.attrs["complete"] == 0
        assert str(f.attrs["status"]) == "failed: " + str(e)
        last = f["snapshots"][sorted(f["snapshots"])[-1]]
        assert last.attrs["time"] == pytest.approx(e.time)  # the diagnostic snapshot
        ids = last["id"][()]
        for i, (x, y) in zip(e.ids, e.positions, strict=True):
            k = int(np.flatnonzero(ids == i)[0])
            assert (last["x"][k], last["y"][k]) == pytest.approx((x, y), nan_ok=True)


def test_unstable_run_cli_exits_1_with_the_cause(tmp_path: Path) -> None:
    case = _tank(end_time=0.2, output_interval=0.05)
    case["numerics"] = {"dt_fixed": 0.005}
    out = tmp_path / "unstable.h5"
    p = _cli(_write_case(tmp_path, case), "-o", out, "-q")
    assert p.returncode == 1
    assert "overtop-run: error: simulation failed at t = " in p.stderr
    assert "fluid density out of bounds" in p.stderr and "particles id " in p.stderr
    assert "diagnostic snapshot" in p.stderr
    with h5py.File(out, "r") as f:
        assert f.attrs["complete"] == 0 and str(f.attrs["status"]).startswith("failed: ")


# ---- determinism ----------------------------------------------------------------------------


def test_same_case_same_threads_identical_results(tmp_path: Path) -> None:
    """Bit-for-bit: the same case with the same thread count gives the same series and particles
    (1 and 2 threads, each run twice, through the CLI; passive OpenMP waits so that 2 threads on
    a busy machine do not spin)."""
    case = _tank(end_time=0.03, output_interval=0.015)
    case["measure"] = {"gauges": [0.05, 0.15]}
    case["fluid"]["region"] = [{"polygon": [[0.0, 0.0], [0.08, 0.0], [0.08, 0.1], [0.0, 0.1]]}]
    toml = _write_case(tmp_path, case)
    env = {**os.environ, "OMP_WAIT_POLICY": "PASSIVE"}
    for threads in (1, 2):
        outs = [tmp_path / f"t{threads}_{k}.h5" for k in range(2)]
        for out in outs:
            p = _cli(toml, "-o", out, "-q", "--threads", str(threads), env=env)
            assert p.returncode == 0, p.stderr
        with h5py.File(outs[0], "r") as a, h5py.File(outs[1], "r") as b:
            assert a.attrs["threads"] == b.attrs["threads"] == threads
            assert set(a["series"]) == set(b["series"])
            for name in a["series"]:
                np.testing.assert_array_equal(a["series"][name], b["series"][name], err_msg=name)
            assert sorted(a["snapshots"]) == sorted(b["snapshots"])
            for snap in a["snapshots"]:
                for field in ("x", "y", "u", "v", "rho", "p", "id"):
                    np.testing.assert_array_equal(
                        a["snapshots"][snap][field], b["snapshots"][snap][field], err_msg=field
                    )


# ---- overtopping: exactly zero above the run-up ---------------------------------------------


def test_no_overtopping_of_a_crest_above_the_run_up(tmp_path: Path) -> None:
    """A solitary wave (H/d = 0.3) on a 1:9.31 beach that ends in a crest 0.5 d above still
    water: the run-up stays below the crest, so the overtopped volume is exactly 0 at every
    sample (benchmarks/stability: the same at d/dp = 6, and finite volumes for a crest at
    still-water level)."""
    d, H, dp, rc = 0.1, 0.03, 0.02, 0.05
    k = (3 * H / (4 * d * d * (d + H))) ** 0.5
    half = float(np.arccosh(20**0.5)) / k
    x_left, x_crest = -2 * half - dp / 2, (d + rc) * 9.31
    case = {
        "case": {"name": "crest_above_runup"},
        "fluid": {"region": [{"level": d, "x": [x_left, d * 9.31]}]},
        "resolution": {"dp": dp},
        "domain": {"x": [x_left - 4 * dp, x_crest + 2 * d + 2 * dp], "y": [-4 * dp, 0.3]},
        "wall": [
            {
                "points": [
                    [x_left, 2 * d],
                    [x_left, 0.0],
                    [0.0, 0.0],
                    [x_crest, d + rc],
                    [x_crest + 2 * d, d + rc],
                ]
            }
        ],
        "wave": {"type": "solitary", "height": H, "crest_x": -half},
        "measure": {
            "overtopping": {"x": x_crest},
            "runup": {"slope": [[0.0, 0.0], [x_crest, d + rc]]},
        },
        "run": {"end_time": 2.2, "output_interval": 0.22, "threads": 1},
    }
    run = overtop.simulate(case, output=tmp_path / "crest.h5")
    assert run.complete
    assert run.runup_max < rc
    v = run.series["overtopping_volume"]
    assert len(v) > 100 and np.all(v == 0.0)
    assert run.attrs["overtopped_volume"] == 0.0
    assert run.series["n_retired"][-1] == 0


# ---- output: existing, not writable, disk full ----------------------------------------------


def test_existing_output_is_refused_and_left_alone(tmp_path: Path) -> None:
    case = _write_case(tmp_path, _tank())
    out = tmp_path / "r.h5"
    for existing in (out, tmp_path / "r.h5.partial"):
        existing.write_bytes(b"precious")
        p = _cli(case, "-o", out, "-q")
        assert p.returncode == 1
        assert f"output file exists: {existing} (use --overwrite)" in p.stderr
        assert existing.read_bytes() == b"precious"
        with pytest.raises(overtop.OutputError, match="exists"):
            overtop.simulate(_tank(), output=out)
        assert existing.read_bytes() == b"precious"
        existing.unlink()
    assert _cli(case, "-o", out, "-q").returncode == 0
    assert _cli(case, "-o", out, "-q", "--overwrite").returncode == 0
    assert overtop.Run(out).complete


def _unwritable_dirs(tmp_path: Path) -> list[Path]:
    """Directories nobody can create a file in, root included: below a regular file (ENOTDIR);
    as root also /proc/self (procfs refuses new files, and access(W_OK) says so even to root),
    otherwise a directory without write permission (chmod does not stop root)."""
    regular = tmp_path / "a_file"
    regular.write_text("x")
    dirs = [regular / "sub"]
    if os.geteuid() == 0:
        if sys.platform.startswith("linux"):
            dirs.append(Path("/proc/self"))
    else:
        ro = tmp_path / "read_only"
        ro.mkdir()
        ro.chmod(0o500)
        dirs.append(ro)
    return dirs


def test_unwritable_output_directory_fails_before_the_run(tmp_path: Path) -> None:
    case = _write_case(tmp_path, _tank())
    for d in _unwritable_dirs(tmp_path):
        out = d / "r.h5"
        p = _cli(case, "-o", out, "-q")
        assert p.returncode == 1, d
        assert f"overtop-run: error: output: cannot create output file {out}" in p.stderr, d
        with pytest.raises(overtop.OutputError, match="cannot create output file"):
            overtop.simulate(_tank(), output=out)
    missing = tmp_path / "no" / "such" / "dir" / "r.h5"
    p = _cli(case, "-o", missing, "-q")
    assert p.returncode == 1 and "directory does not exist" in p.stderr
    assert not missing.parent.exists()


def test_output_that_cannot_fit_on_the_disk_is_refused_before_the_run(tmp_path: Path) -> None:
    # 999 000 snapshots of ~21 000 particles: at least 0.75 TB
    case = still_tank("huge_output", dp=0.001, end_time=999.0)
    case["run"].update({"output_interval": 0.001, "threads": 1})
    free = shutil.disk_usage(tmp_path).free
    if free > 7e11:
        pytest.skip(f"{free / 1e12:.1f} TB free: the output would fit")
    t0 = time.monotonic()
    p = _cli(_write_case(tmp_path, case), "-o", tmp_path / "big.h5", "-q")
    assert p.returncode == 1
    assert "would need about" in p.stderr and "are free on its disk" in p.stderr
    assert time.monotonic() - t0 < 60  # refused before stepping
    assert not list(tmp_path.glob("big.h5*"))


# A file-size limit stands in for a full disk: writes and posix_fallocate beyond it fail with
# EFBIG as they would with ENOSPC. 400 kB is reached at the fourth snapshot of this run.
FILE_SIZE_LIMIT = 400_000


def _limit_file_size() -> None:
    resource.setrlimit(resource.RLIMIT_FSIZE, (FILE_SIZE_LIMIT, FILE_SIZE_LIMIT))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)


def _check_kept_after_output_error(out: Path) -> None:
    """The file has its final name, opens, says complete = 0 with the error in `status`, and
    holds full snapshots and the series up to the failure."""
    assert out.is_file() and not out.with_name(out.name + ".partial").exists()
    with h5py.File(out, "r") as f:
        assert f.attrs["complete"] == 0
        assert str(f.attrs["status"]).startswith("failed: output error: no room on the disk")
        names = sorted(f["snapshots"])
        assert len(names) >= 2
        n = int(f.attrs["n_particles"])
        for name in names:
            assert f["snapshots"][name]["x"].shape == (n,)
        assert f["series/time"][-1] >= f["snapshots"][names[-1]].attrs["time"]
    run = overtop.Run(out)
    assert not run.complete and run.n_snapshots == len(names)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="RLIMIT_FSIZE, Linux")
def test_disk_full_during_the_run_fails_cleanly(tmp_path: Path) -> None:
    """A snapshot that the disk cannot hold stops the run with exit status 1 and the reason,
    before it is written: the file keeps everything written so far and says why it stopped."""
    case = _write_case(tmp_path, _tank(end_time=0.2, output_interval=0.01))
    out = tmp_path / "full.h5"
    p = _cli(case, "-o", out, "-q", preexec_fn=_limit_file_size)
    assert p.returncode == 1, p.stderr
    assert "overtop-run: error: output: no room on the disk for snapshot" in p.stderr
    assert "File too large" in p.stderr and "keeps everything written before" in p.stderr
    _check_kept_after_output_error(out)


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="RLIMIT_FSIZE, Linux")
def test_disk_full_in_python_raises_output_error_and_exits_cleanly(tmp_path: Path) -> None:
    case = _write_case(tmp_path, _tank(end_time=0.2, output_interval=0.01))
    out = tmp_path / "full.h5"
    code = (
        "import sys, overtop\n"
        "try:\n"
        "    overtop.simulate(sys.argv[1], output=sys.argv[2])\n"
        "except overtop.OutputError as e:\n"
        "    print('OutputError', e)\n"
    )
    p = subprocess.run(
        [sys.executable, "-c", code, str(case), str(out)],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
        preexec_fn=_limit_file_size,
    )
    assert "OutputError" in p.stdout and "no room on the disk" in p.stdout, p.stdout + p.stderr
    assert p.returncode == 0, f"exit status {p.returncode}: {p.stderr}"
    _check_kept_after_output_error(out)


# ---- memory and absurd values ---------------------------------------------------------------


def test_memory_estimate_refuses_a_case_too_big_for_the_machine(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    case = still_tank("big", dp=0.0005)  # ~80 000 particles: ~0.09 GB by the estimate
    overtop.validate(case)
    monkeypatch.setenv("OVERTOP_MEMORY_GB", "0.05")
    with pytest.raises(overtop.CaseError) as info:
        overtop.validate(case)
    msg = str(info.value)
    assert msg.startswith("resolution.dp: dp = 0.0005 m needs an estimated ")
    assert " GB of memory (about " in msg and "particles" in msg
    assert "more than the 0.05 GB available (OVERTOP_MEMORY_GB)" in msg
    p = _cli(_write_case(tmp_path, case), "-q", "-o", tmp_path / "big.h5")
    assert p.returncode == 1 and "needs an estimated" in p.stderr
    assert not list(tmp_path.glob("big.h5*"))
    monkeypatch.setenv("OVERTOP_MEMORY_GB", "lots")
    with pytest.raises(overtop.CaseError, match='OVERTOP_MEMORY_GB: .* got "lots"'):
        overtop.validate(case)


def _mem_available() -> float | None:
    """MemAvailable, or less where a cgroup limits this process (as the parser reads them)."""
    avail = None
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                avail = float(line.split()[1]) * 1024
    except OSError:
        return None
    for limit, usage in (
        ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"),
        (
            "/sys/fs/cgroup/memory/memory.limit_in_bytes",
            "/sys/fs/cgroup/memory/memory.usage_in_bytes",
        ),
    ):
        try:
            lim, use = float(Path(limit).read_text()), float(Path(usage).read_text())
        except (OSError, ValueError):
            continue
        if 0 < lim < 1e18 and avail is not None:
            avail = min(avail, max(0.0, lim - use))
    return avail


def test_memory_estimate_uses_the_machine_by_default(monkeypatch: pytest.MonkeyPatch) -> None:
    """Without OVERTOP_MEMORY_GB the limit is the memory available (MemAvailable, or a cgroup's
    limit): a case of 4.45e7 particles (19.3 GB by the estimate, 431 B each) passes where that
    much is free and is refused where it is not."""
    monkeypatch.delenv("OVERTOP_MEMORY_GB", raising=False)
    avail = _mem_available()
    if avail is None or 18.5e9 < avail < 20e9:
        pytest.skip("no MemAvailable, or too close to the estimate to tell")
    case = {
        "case": {"name": "machine"},
        "fluid": {"region": [{"level": 0.99, "x": [0.0, 1.0]}]},
        "resolution": {"dp": 1.5e-4},
        "domain": {"x": [-0.01, 1.01], "y": [-0.01, 1.01]},
        "wall": [{"points": [[0.0, 1.0], [0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]}],
        "run": {"end_time": 1e-3, "output_interval": 1e-3},
    }
    if avail >= 20e9:
        overtop.validate(case)
    else:
        with pytest.raises(overtop.CaseError, match="needs an estimated .* GB of memory"):
            overtop.validate(case)


def _with(case: dict[str, Any], path: str, value: Any) -> dict[str, Any]:
    """A copy of `case` with the value at `path` ("a.b.0.c") replaced."""
    out = copy.deepcopy(case)
    node: Any = out
    keys = path.split(".")
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
    last = keys[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return out


ABSURD = {
    "1e30 particles": ("resolution.dp", 1e-16, "resolution.dp", "would need about 7.5e+30 part"),
    "far from the origin": ("domain.y", [1e17, 1e17 + 1e3], "domain.y", "lose their precision"),
    "zero gravity, no sound speed": ("fluid.gravity", 0.0, "fluid.gravity", "is 0, so the sound"),
    "NaN in a polyline": (
        "wall.0.points.1",
        [float("nan"), 0.0],
        "wall[0].points[1][0]",
        "must be a finite number, got nan",
    ),
    "inf in a polyline": (
        "wall.0.points.2",
        [0.2, float("inf")],
        "wall[0].points[2][1]",
        "must be a finite number, got inf",
    ),
    "NaN level": ("fluid.region.0.level", float("nan"), "fluid.region[0].level", "finite"),
    "sound speed 1e25 m/s": ("numerics.c0", 1e25, "numerics.c0", "must be at most 10000 m/s"),
    "5e11 snapshots": (
        "run.output_interval",
        1e-13,
        "run.output_interval",
        "snapshots, more than the limit 1000000",
    ),
    "huge domain": ("domain.x", [-1e300, 1e300], "resolution.dp", "particles"),
    "negative spacing": ("resolution.dp", -0.01, "resolution.dp", "must be > 0, got -0.01"),
    "integer overflow": ("run.threads", 2**62, "run.threads", "must be in [0, 1024]"),
    "name as a path": ("case.name", "../../etc/passwd", "case.name", "only letters, digits"),
}


@pytest.mark.parametrize("path,value,key,reason", ABSURD.values(), ids=ABSURD.keys())
def test_absurd_values_are_rejected_with_key_and_reason(
    path: str, value: Any, key: str, reason: str
) -> None:
    case = _with(still_tank(), path, value)
    for form in (case, _toml(case)):  # the dict door and the TOML door
        with pytest.raises(overtop.CaseError) as info:
            overtop.validate(form)
        assert str(info.value).startswith(key + ": "), str(info.value)
        assert reason in str(info.value)


def test_fluid_behind_a_wall_is_refused_before_building(tmp_path: Path) -> None:
    """A one-sided plate standing in the water leaves water on its solid side, against its
    particles; a polygon drawn through the tank wall would be cut off there. Both are refused,
    from both doors, with the region and a place."""
    plate = _tank()
    plate["wall"].append({"points": [[0.1, 0.0], [0.1, 0.15]]})  # fluid on its left only
    through = _tank()
    through["fluid"]["region"].append(
        {"polygon": [[0.15, 0.0], [0.245, 0.0], [0.245, 0.05], [0.15, 0.05]]}
    )
    for case, key, reason in (
        (plate, "fluid.region[0]", "behind wall[1]"),
        (through, "fluid.region[1].polygon", "reaches through a wall"),
    ):
        with pytest.raises(overtop.CaseError, match=re.escape(key) + ".*" + re.escape(reason)):
            overtop.describe(case)
        p = _cli(_write_case(tmp_path, case), "-o", tmp_path / "x.h5", "-q")
        assert p.returncode == 1 and key in p.stderr and reason in p.stderr, p.stderr
        assert not list(tmp_path.glob("x.h5*"))


def test_zero_gravity_with_a_sound_speed_is_a_valid_case(tmp_path: Path) -> None:
    case = _with(_with(_tank(), "fluid.gravity", 0.0), "numerics.c0", 10.0)
    run = overtop.simulate(case, output=tmp_path / "g0.h5")
    assert run.complete
    np.testing.assert_array_equal(run.series["potential_energy"], 0.0)


def test_a_wall_with_too_many_particles_is_rejected_before_building() -> None:
    """The particle limit counts wall particles too: a zigzag wall 5.6 km long in a 1 m box (the
    domain-area estimate alone, 2.7e7, would let it through: 8.4e7 wall particles)."""
    case = still_tank()
    case["domain"] = {"x": [-0.05, 1.05], "y": [-0.05, 1.05]}
    zigzag = [[1.0 if k % 2 else 0.3, 0.05 + 0.9 * k / 8000] for k in range(8001)]
    case["wall"].append({"points": zigzag})
    case["resolution"]["dp"] = 2e-4
    t0 = time.monotonic()
    with pytest.raises(overtop.CaseError) as info:
        overtop.validate(case)
    assert str(info.value).startswith("resolution.dp: dp = 0.0002 would need about ")
    assert "wall), more than the limit 5e+07" in str(info.value)
    assert time.monotonic() - t0 < 10


def test_a_polyline_with_too_many_points_is_rejected() -> None:
    case = still_tank()
    case["wall"][0]["points"] = [[0.0, 0.15]] + [[0.2 * k / 10001, 0.0] for k in range(10001)]
    with pytest.raises(overtop.CaseError, match=r"wall\[0\]\.points: 10002 points, more than"):
        overtop.validate(case)


# ---- case files are data --------------------------------------------------------------------


def test_case_files_cannot_name_paths_or_run_code(tmp_path: Path) -> None:
    """A case names nothing on disk but its label, and that label cannot hold a path; unknown
    keys (an "include", a "script") are refused, not ignored; strings stay strings."""
    for key, value in (("include", "/etc/passwd"), ("script", "import os")):
        with pytest.raises(overtop.CaseError, match=f"{key}: unknown key"):
            overtop.validate({**still_tank(), key: value})
    for name in ("a/b", "../x", "/tmp/x", "x\\y", "$(touch pwned)", "", "a b"):
        with pytest.raises(overtop.CaseError, match="case.name"):
            overtop.validate(_with(still_tank(), "case.name", name))
    # a wall label that looks like a path or a command is only a label
    case = _with(_tank(), "wall.0.name", "$(touch pwned); /etc/passwd")
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    p = _cli(_write_case(tmp_path, case), "-q", cwd=cwd)
    assert p.returncode == 0, p.stderr
    written = sorted(str(f.relative_to(cwd)) for f in cwd.rglob("*"))
    assert written == ["runs", "runs/robust.h5", "runs/robust.xmf"]
