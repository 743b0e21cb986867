"""Campaigns (overtop.sweep): expansion, atomic per-case results, resume and faults on Dask.

The Dask tests share one LocalCluster of 2 worker processes. Unless a test says otherwise the
runner is overtop.sweep.dryrun.DryRunner (writes a small HDF5 file and sleeps, no engine);
test_real_engine_campaign runs the engine (overtop.simulate) and is skipped where it is not built.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import tomllib
from pathlib import Path

import pytest
from conftest import default_sigint
from hypothesis import given, settings
from hypothesis import strategies as st
from overtop.sweep import (
    CampaignBusyError,
    CampaignError,
    CampaignStore,
    CaseTask,
    ProgressBar,
    execute_case,
    load_campaign,
    local_workers,
    run_campaign,
)
from overtop.sweep.campaign import Campaign, case_hash
from overtop.sweep.cli import add_parser
from overtop.sweep.dryrun import DryRunner
from overtop.sweep.expressions import Expression, ExpressionSyntaxError
from overtop.sweep.progress import CampaignProgress
from overtop.sweep.runner import case_resources
from overtop.sweep.tomlw import dumps

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "cases" / "campaigns"
TANK_CAMPAIGN = EXAMPLES / "tank_dp" / "campaign.toml"
TANK = (EXAMPLES / "tank_dp" / "base.toml").read_text(encoding="utf-8")


def write_campaign(tmp_path: Path, body: str, name: str = "tiny") -> Path:
    """A campaign file in tmp_path over the tank base case, with ``body`` after [campaign]."""
    (tmp_path / "base.toml").write_text(TANK, encoding="utf-8")
    path = tmp_path / "campaign.toml"
    path.write_text(f'[campaign]\nname = "{name}"\nbase = "base.toml"\n{body}', encoding="utf-8")
    return path


def read_table(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def starts(counter: Path, name: str) -> int:
    """How many times the dry runner started case ``name``."""
    path = counter / f"{name}.runs"
    return len(path.read_text().splitlines()) if path.exists() else 0


def engine():
    """The real overtop package if its compiled engine imports, else None."""
    try:
        import overtop
        import overtop._core  # noqa: F401
    except ImportError:
        return None
    return overtop if hasattr(overtop, "simulate") else None


@pytest.fixture(scope="module")
def client():
    import dask
    from distributed import Client, LocalCluster

    with dask.config.set({"distributed.scheduler.worker-saturation": 1.0}):
        cluster = LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        )
    with cluster, Client(cluster) as c:
        yield c


# ============================================================== expansion of campaign files


def test_grid_expands_in_order_with_names(tmp_path):
    campaign = load_campaign(TANK_CAMPAIGN)
    assert campaign.name == "tank_dp" and len(campaign) == 4
    assert [c.name for c in campaign.cases] == [
        "tank_d0.04_dp0.01",
        "tank_d0.04_dp0.0075",
        "tank_d0.05_dp0.01",
        "tank_d0.05_dp0.0075",
    ]
    assert campaign.input_columns == ("fluid.region.0.level", "resolution.dp")
    last = campaign.cases[-1]
    assert last.inputs == {"fluid.region.0.level": 0.05, "resolution.dp": 0.0075}
    assert last.case["fluid"]["region"][0]["level"] == 0.05
    assert last.case["resolution"]["dp"] == 0.0075
    assert last.case["case"]["name"] == last.name
    assert campaign.base["resolution"]["dp"] == 0.01  # the base is not modified
    assert campaign.cases[0].case["wall"] == campaign.base["wall"]


def test_csv_rows_explicit_rows_grid_and_derived(tmp_path):
    (tmp_path / "rows.csv").write_text(
        "# a header comment, as in tests/data\nid,d_m,Z_m\nshallow,0.04,0.01\ndeep,1,0.02\n"
    )
    path = write_campaign(
        tmp_path,
        """
[table]
csv = "rows.csv"
columns = { "fluid.region.0.level" = "d_m", "var.Z" = "Z_m" }
name = "id"

[[case]]
name = "extra"
fluid.region.0.level = 0.06
"var.Z" = 0.0

[grid]
"resolution.dp" = [0.01, 0.005]

[derived]
"measure.gauges.0" = "{fluid.region.0.level} * 9.31 + {var.Z}"
"run.end_time" = "2 * sqrt({fluid.region.0.level} / 9.81)"

[naming]
pattern = "{row}_dp{resolution.dp:.3f}"
""",
    )
    campaign = load_campaign(path)
    assert [c.name for c in campaign.cases] == [
        "shallow_dp0.010",
        "shallow_dp0.005",
        "deep_dp0.010",
        "deep_dp0.005",
        "extra_dp0.010",
        "extra_dp0.005",
    ]
    deep = campaign.cases[2]
    level = deep.case["fluid"]["region"][0]["level"]
    assert level == 1.0 and isinstance(level, float)  # CSV "1" keeps the float type
    assert deep.inputs["var.Z"] == 0.02 and "var" not in deep.case  # variables stay out
    assert deep.case["measure"]["gauges"][0] == pytest.approx(9.33)
    assert campaign.cases[4].case["run"]["end_time"] == pytest.approx(2 * (0.06 / 9.81) ** 0.5)
    assert campaign.input_columns == (
        "fluid.region.0.level",
        "var.Z",
        "resolution.dp",
        "measure.gauges.0",
        "run.end_time",
    )
    assert all(c.error is None for c in campaign.cases)


def test_default_names_and_inline_base():
    campaign = Campaign.from_dict(
        {
            "campaign": {"name": "inline"},
            "base": {"case": {"name": "x"}, "resolution": {"dp": 0.01}},
            "grid": {"resolution": {"dp": [0.01, 0.02]}},  # unquoted dotted keys nest
        }
    )
    assert [c.name for c in campaign.cases] == ["inline_000", "inline_001"]
    assert campaign.cases[1].case["resolution"]["dp"] == 0.02


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ('nmae = "x"\n', "campaign.nmae: unknown key"),
        ('[grid]\n"wave.height" = 0.1\n', "grid.wave.height: must be a non-empty array"),
        ('[grid]\n"fluid.region.3.level" = [0.1]\n', "grid.fluid.region.3.level: "),
        (
            '[grid]\n"resolution.dp" = [0.01, 0.02]\n[naming]\npattern = "same"\n',
            "naming.pattern: cases 0 and 1 are both named 'same'",
        ),
        ('[derived]\n"run.end_time" = "__import__(\'os\')"\n', "derived.run.end_time: "),
        ('[derived]\n"run.end_time" = "{resolution.dp}.real"\n', "is not allowed"),
        ('[derived]\n"run.end_time" = "{nope.x} * 2"\n', "derived.run.end_time: nope.x: "),
        ('[naming]\npattern = "{nope}"\n', "naming.pattern: nope: the case has no key 'nope'"),
        (
            '[grid]\n"run.end_time" = [1.0]\n[derived]\n"run.end_time" = "1"\n',
            "grid.run.end_time: set by more than one",
        ),
        ('[grid]\n"case.name" = ["a", "b"]\n', "case.name: set by the campaign's naming"),
        ('[table]\ncsv = "missing.csv"\n', "table.csv: cannot read"),
        ("[surprise]\n", "surprise: unknown key"),
    ],
)
def test_campaign_errors_name_the_key(tmp_path, body, message):
    with pytest.raises(CampaignError, match=re.escape(message)):
        load_campaign(write_campaign(tmp_path, body))


def test_base_must_be_given_once(tmp_path):
    with pytest.raises(CampaignError, match=r"^campaign\.base: give the base case"):
        Campaign.from_dict({"campaign": {"name": "x"}})
    path = tmp_path / "c.toml"
    path.write_text('[campaign]\nname = "x"\nbase = "nothere.toml"\n')
    with pytest.raises(CampaignError, match=r"^campaign\.base: cannot read"):
        load_campaign(path)


def test_a_derived_value_that_cannot_be_computed_fails_only_its_case(tmp_path):
    body = '[grid]\n"fluid.region.0.level" = [0.04, 0.05]\n'
    body += '[derived]\n"run.end_time" = "sqrt({fluid.region.0.level} - 0.045)"\n'
    campaign = load_campaign(write_campaign(tmp_path, body))
    assert "derived.run.end_time: " in campaign.cases[0].error
    assert "math domain error" in campaign.cases[0].error
    assert campaign.cases[1].error is None


def test_expressions_are_whitelisted_arithmetic():
    assert Expression("1 + 2 * {a} ** 2 - max(1, {b}) / 4").evaluate({"a": 3, "b": 8}.get) == 17.0
    assert Expression("-{a} // 2 + 7 % 4 + pi * 0").evaluate({"a": 5}.get) == 0.0
    assert Expression(" {points} ").evaluate(lambda p: [[0, 1]]) == [[0, 1]]  # copied as is
    for text in ["x", "{a}.b", "(lambda: 1)()", "[1, 2]", "1 if 1 else 2", "open('f')", "{a}["]:
        with pytest.raises(ExpressionSyntaxError):
            Expression(text)


def test_case_hash_identifies_case_and_code_version():
    case = {"a": {"b": [1.0, 2.0]}, "c": "x"}
    same = {"c": "x", "a": {"b": [1.0, 2.0]}}
    assert case_hash(case, "v1") == case_hash(same, "v1")
    assert case_hash(case, "v1") != case_hash(case, "v2")
    assert case_hash(case, "v1") != case_hash({**case, "c": "y"}, "v1")


_keys = st.text(st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=6)
_scalars = (
    st.booleans()
    | st.integers(-(2**63), 2**63 - 1)
    | st.floats(allow_nan=False)
    | st.text(st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=8)
)
_values = st.recursive(
    _scalars, lambda inner: st.lists(inner, max_size=3) | st.dictionaries(_keys, inner, max_size=3)
)


@settings(max_examples=100, deadline=None)
@given(st.dictionaries(_keys, _values, max_size=5))
def test_toml_writer_round_trips(data):
    assert tomllib.loads(dumps(data)) == data


def test_toml_writer_on_a_resolved_case():
    case = load_campaign(TANK_CAMPAIGN).cases[3].case
    assert tomllib.loads(dumps(case)) == case


# ============================================================== the campaign directory


def test_publish_is_atomic_and_never_duplicates(tmp_path):
    store = CampaignStore(tmp_path)
    store.create()

    def publish(name, case_hash, status):
        attempt = store.new_attempt(name)
        (attempt / "result.h5").write_text(status)
        return store.publish(attempt, {"name": name, "hash": case_hash, "status": status})

    assert publish("a", "h1", "complete")
    assert not publish("a", "h1", "complete")  # a second attempt is discarded
    assert not publish("a", "h1", "failed")  # and never replaces a complete case
    assert store.read_record("a")["status"] == "complete"
    assert publish("b", "h1", "failed") and publish("b", "h1", "complete")  # a retry replaces
    assert store.read_record("b")["status"] == "complete"
    assert publish("a", "h2", "complete")  # a changed case replaces the stale one
    assert store.is_complete("a", "h2") and not store.is_complete("a", "h1")
    assert sorted(p.name for p in store.cases_dir.iterdir()) == ["a", "b"]
    store.new_attempt("c")
    assert [p.name[:9] for p in store.remove_orphans()] == [".attempt-"]


def test_one_driver_per_campaign_directory(tmp_path):
    store = CampaignStore(tmp_path)
    store.create()
    with store.lock():
        with pytest.raises(CampaignBusyError, match="is being run by pid"), store.lock():
            pass
    assert not (tmp_path / "campaign.lock").exists()
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    (tmp_path / "campaign.lock").write_text(
        json.dumps({"host": socket.gethostname(), "pid": int(dead.stdout)})
    )
    with store.lock():  # the lock of a process that is gone is taken over
        pass


class _FakeClient:
    def __init__(self, resources):
        self.resources = resources

    def scheduler_info(self):
        return {"workers": {"tcp://a": {"resources": self.resources}}}


def test_cores_resource_is_requested_only_where_workers_offer_it():
    assert case_resources(_FakeClient({"cores": 4}), threads=2) == {"cores": 2.0}
    assert case_resources(_FakeClient({}), threads=2) is None


# ============================================================== campaigns on a LocalCluster


def test_four_case_campaign_matches_single_runs(tmp_path, client):
    campaign = load_campaign(TANK_CAMPAIGN)
    runner = DryRunner(sleep=0.2, counter_dir=str(tmp_path / "counter"))
    seen: list[CampaignProgress] = []
    result = run_campaign(
        campaign, directory=tmp_path / "out", runner=runner, client=client, progress=seen.append
    )
    assert result.ok and result.complete == 4 and result.failed == 0 and result.skipped == 0
    assert seen[-1].done == 4 and seen[-1].running == seen[-1].queued == 0

    table = read_table(result.table)
    assert [row["name"] for row in table] == [c.name for c in campaign.cases]
    workers = set()
    for spec, row in zip(campaign.cases, table, strict=True):
        single = DryRunner()(spec.case, output=tmp_path / f"{spec.name}.h5", threads=1)
        assert row["status"] == "complete" and row["error"] == ""
        assert float(row["fluid.region.0.level"]) == spec.inputs["fluid.region.0.level"]
        assert float(row["resolution.dp"]) == spec.inputs["resolution.dp"]
        assert int(row["n_particles"]) == single["n_particles"]
        assert row["runup_max_m"] == row["overtopping_volume_L_per_m"] == "nan"
        assert float(row["wall_time_s"]) >= 0.2
        folder = result.directory / "cases" / spec.name
        assert sorted(p.name for p in folder.iterdir()) == [
            "case.toml",
            "log.txt",
            "record.json",
            "result.h5",
        ]
        assert tomllib.loads((folder / "case.toml").read_text()) == spec.case
        assert "complete" in (folder / "log.txt").read_text()
        workers.add(json.loads((folder / "record.json").read_text())["worker"])
    assert len(workers) == 2  # both workers took cases
    assert {p.name for p in (result.directory / "cases").iterdir()} == set(
        c.name for c in campaign.cases
    )
    # the table is rebuilt from what is on disk
    text = result.table.read_text()
    result.table.unlink()
    assert CampaignStore(result.directory).write_table().read_text() == text
    # a retried task of a case already complete returns the record without running again
    record = json.loads(
        (result.directory / "cases" / campaign.cases[0].name / "record.json").read_text()
    )
    spec = campaign.cases[0]
    task = CaseTask(
        name=spec.name,
        index=0,
        case=spec.case,
        inputs=spec.inputs,
        hash=record["hash"],
        code_version=record["code_version"],
        root=str(result.directory),
        threads=1,
        runner=runner,
    )
    assert execute_case(task)["published"] is False
    assert starts(tmp_path / "counter", spec.name) == 1


@pytest.mark.skipif(engine() is None, reason="the compiled engine (overtop._core) is not built")
def test_real_engine_campaign(tmp_path, client):
    """The same 4-case campaign with the real engine; the table equals single runs."""
    overtop = engine()
    campaign = load_campaign(TANK_CAMPAIGN)
    result = run_campaign(campaign, directory=tmp_path / "out", client=client, progress=False)
    assert result.ok, [row.get("error") for row in result.rows]
    for spec, row in zip(campaign.cases, result.rows, strict=True):
        single = overtop.simulate(spec.case, output=tmp_path / f"{spec.name}.h5", threads=1)
        expected = single.summary()
        assert row["n_particles"] == expected["n_particles"]
        for key in ("runup_max_m", "overtopping_volume_L_per_m"):
            assert row[key] == pytest.approx(expected[key], nan_ok=True)
        assert overtop.Run(result.directory / "cases" / spec.name / "result.h5").complete


@pytest.mark.parametrize("kind", ["dry", "engine"])
def test_invalid_case_is_reported_and_does_not_stop_the_others(tmp_path, client, kind):
    body = """
[[case]]
name = "ok1"
[[case]]
name = "ok2"
"resolution.dp" = 0.0075
[[case]]
name = "bad_dp"
"resolution.dp" = -0.01
[[case]]
name = "bad_derived"
"fluid.region.0.level" = 0.03
[derived]
"var.k" = "1 / ({fluid.region.0.level} - 0.03)"
[naming]
pattern = "{row}"
"""
    if kind == "engine" and engine() is None:
        pytest.skip("the compiled engine (overtop._core) is not built")
    counter = tmp_path / "counter"
    result = run_campaign(
        load_campaign(write_campaign(tmp_path, body)),
        directory=tmp_path / "out",
        runner=DryRunner(sleep=0.1, counter_dir=str(counter)) if kind == "dry" else None,
        client=client,
        progress=False,
    )
    status = {row["name"]: (row["status"], row["error"] or "") for row in read_table(result.table)}
    assert status["ok1"] == status["ok2"] == ("complete", "")
    assert status["bad_dp"][0] == "failed"
    error = "DryRunCaseError: resolution.dp: must be > 0 m" if kind == "dry" else "CaseError: "
    assert status["bad_dp"][1].startswith(error) and "resolution.dp" in status["bad_dp"][1]
    assert status["bad_derived"][0] == "failed"
    assert status["bad_derived"][1].startswith("CaseBuildError: derived.var.k: ")
    assert "division by zero" in status["bad_derived"][1]
    assert starts(counter, "bad_derived") == 0  # never sent to a worker
    assert not result.ok and result.complete == 2 and result.failed == 2
    assert "failed" in (result.directory / "campaign.log").read_text()


def test_lost_worker_case_is_retried_without_duplicates(tmp_path, client):
    campaign = load_campaign(TANK_CAMPAIGN)
    counter = tmp_path / "counter"
    killed: list[str] = []
    problems: list[BaseException] = []

    async def die() -> None:  # run on the worker's event loop: the process exits at once
        os._exit(1)

    def kill_a_busy_worker() -> None:
        try:
            deadline = time.monotonic() + 30.0
            while time.monotonic() < deadline and not killed:
                busy = [
                    w
                    for w, keys in client.processing().items()
                    if any(str(k).startswith("overtop-case-") for k in keys)
                ]
                if busy and any(counter.glob("*.runs")):
                    time.sleep(0.4)  # well inside its 1.5 s case
                    client.run(die, workers=[busy[0]], wait=False)
                    killed.append(busy[0])
                time.sleep(0.05)
        except BaseException as exc:  # reported by the test, not lost in the thread
            problems.append(exc)

    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    result = run_campaign(
        campaign,
        directory=tmp_path / "out",
        runner=DryRunner(sleep=1.5, counter_dir=str(counter)),
        client=client,
        progress=False,
    )
    killer.join()
    assert not problems and killed
    assert result.ok and result.complete == 4
    names = [row["name"] for row in read_table(result.table)]
    assert sorted(names) == sorted(c.name for c in campaign.cases)  # each exactly once
    assert sorted(p.name for p in (result.directory / "cases").iterdir()) == sorted(names)
    runs = {c.name: starts(counter, c.name) for c in campaign.cases}
    assert max(runs.values()) == 2 and sum(runs.values()) == 5, runs  # one case ran twice
    client.wait_for_workers(2, timeout=30)  # the nanny restarted the killed worker


def test_interrupted_campaign_resumes_without_recomputing(tmp_path, client):
    body = '[grid]\n"fluid.region.0.level" = [0.04, 0.05]\n"resolution.dp" = [0.01, 0.008, 0.006]\n'
    body += '[naming]\npattern = "d{fluid.region.0.level}_dp{resolution.dp}"\n'
    path = write_campaign(tmp_path, body)
    campaign = load_campaign(path)
    out, counter = tmp_path / "out", tmp_path / "counter"
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join(p for p in sys.path if p),
        "OVERTOP_DRYRUN_SLEEP": "1.0",
        "OVERTOP_DRYRUN_COUNTER": str(counter),
    }
    command = [sys.executable, "-m", "overtop.sweep", str(path), "-o", str(out), "-q"]
    command += ["--runner", "overtop.sweep.dryrun:dry_run", "--workers", "2"]
    proc = subprocess.Popen(command, env=env, cwd=tmp_path, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_sigint)
    try:
        deadline = time.monotonic() + 60.0
        while len(list(out.glob("cases/*/record.json"))) < 2 and time.monotonic() < deadline:
            assert proc.poll() is None, proc.stderr.read()
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    assert "interrupted" in stderr

    store = CampaignStore(out)
    before = {row["name"]: row for row in read_table(out / "campaign.csv")}
    done = [name for name, row in before.items() if row["status"] == "complete"]
    assert 2 <= len(done) < 6, before
    assert {row["status"] for name, row in before.items() if name not in done} == {"pending"}
    started = {name: store.read_record(name)["started_at"] for name in done}

    result = run_campaign(
        campaign,
        directory=out,
        runner=DryRunner(sleep=0.1, counter_dir=str(counter)),
        client=client,
        progress=False,
    )
    assert result.ok and result.skipped == len(done) and result.complete == 6 - len(done)
    for name in done:  # not recomputed
        assert starts(counter, name) == 1
        assert store.read_record(name)["started_at"] == started[name]
    assert [row["status"] for row in read_table(result.table)] == ["complete"] * 6
    assert not list((out / "cases").glob(".attempt-*"))  # the killed attempts are cleaned up


# ============================================================== command line and small parts


def test_cli_lists_cases_and_rejects_bad_files(tmp_path, capsys):
    import argparse

    parser = argparse.ArgumentParser(prog="overtop")
    add_parser(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["sweep", str(TANK_CAMPAIGN), "--list"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert out.count("tank_d0.0") == 4 and "resolution.dp = 0.0075" in out

    bad = write_campaign(tmp_path, '[grid]\n"resolution.dp" = 0.01\n')
    args = parser.parse_args(["sweep", str(bad)])
    assert args.func(args) == 2
    assert "grid.resolution.dp: must be a non-empty array" in capsys.readouterr().err
    args = parser.parse_args(["sweep", str(TANK_CAMPAIGN), "--runner", "nope"])
    assert args.func(args) == 2
    assert "--runner: expected MODULE:CALLABLE" in capsys.readouterr().err


def test_local_cluster_fits_cases_times_threads_to_cores():
    assert local_workers(threads_per_case=2, n_cases=10, cores=16) == 8
    assert local_workers(threads_per_case=4, n_cases=2, cores=16) == 2
    assert local_workers(threads_per_case=32, n_cases=5, cores=16) == 1


def test_progress_bar_prints_on_change():
    stream = io.StringIO()
    bar = ProgressBar(stream, width=10)
    p = CampaignProgress(
        total=4, skipped=1, done=1, failed=1, running=1, queued=0, elapsed_s=65.0, eta_s=30.0
    )
    bar(p)
    bar(p)
    bar.close()
    assert stream.getvalue() == (
        "[########..] 2/4 done (1 already done), 1 failed, 1 running, 0 queued, "
        "elapsed 00:01:05, ETA 00:00:30\n"
    )


def test_shipped_campaigns_expand():
    """The shipped Baldock et al. (2012) campaigns build their cases with the solitary-beach
    template: the same cases as `overtop validation baldock2012` (its 14 mm rows), names apart."""
    from overtop.validation import build_cases, load_rows

    runup = load_campaign(EXAMPLES / "baldock2012_runup" / "campaign.toml")
    assert len(runup) == 11 * 2  # every laboratory row at two particle spacings
    overtopping = load_campaign(EXAMPLES / "baldock2012_overtopping" / "campaign.toml")
    assert len(overtopping) == 10
    fine = [c for c in runup.cases if c.inputs["scene.resolution"] == 0.014]
    for campaign_cases, kind in ((overtopping.cases, "overtopping"), (fine, "runup")):
        for spec, case in zip(campaign_cases, build_cases(load_rows(kind), 0.014), strict=True):
            assert {**spec.case, "case": {}} == {**case, "case": {}}, spec.name
    case = next(c.case for c in overtopping.cases if c.name.startswith("d0.26_H0.106"))
    assert case["measure"]["overtopping"]["x"] == pytest.approx((0.26 + 0.091) / 0.1074,
                                                                rel=1e-5)
    overtop = engine()
    if overtop is not None:  # every shipped case must also pass the engine's validation
        for campaign in (load_campaign(TANK_CAMPAIGN), runup, overtopping):
            for spec in campaign.cases:
                assert overtop.validate(spec.case) == spec.name


def _scene_campaign(**extra):
    data = {"campaign": {"name": "beach", "scene": "solitary_beach"},
            "scene": {"depth": 0.26, "tan_beta": 0.1074, "resolution": 0.03},
            "case": [{"scene.height": 0.06}, {"scene.height": 0.1, "scene.freeboard": 0.09}],
            "naming": {"pattern": "H{scene.height}"}}
    for key, value in extra.items():
        data[key] = {**data.get(key, {}), **value} if isinstance(value, dict) else value
    return Campaign.from_dict(data)


def test_a_scene_campaign_builds_each_case_from_the_template():
    """Each row's scene values are the template's arguments; the rows' other values, and the
    derived ones, change the case the template built; derived scene values come first."""
    from overtop.scenes import solitary_beach

    campaign = _scene_campaign(
        case=[{"scene.height": 0.06, "numerics.coefsound": 10.0, "var.Z_over_d": 0.2},
              {"scene.height": 0.1, "var.Z_over_d": 0.35}],
        derived={"scene.freeboard": "{var.Z_over_d} * {scene.depth}",
                 "run.end_time": "{run.end_time} + 1"})
    first, truncated = (spec.case for spec in campaign.cases)
    assert first["numerics"]["coefsound"] == 10.0
    assert first["numerics"]["boundary"] == "mdbc"  # the template's physics stay
    assert "coefsound" not in truncated["numerics"]
    ref = solitary_beach(depth=0.26, height=0.1, tan_beta=0.1074, resolution=0.03,
                         freeboard=0.35 * 0.26)
    assert truncated["measure"]["overtopping"] == ref["measure"]["overtopping"]
    assert truncated["run"]["end_time"] == pytest.approx(ref["run"]["end_time"] + 1)
    assert [spec.name for spec in campaign.cases] == ["H0.06", "H0.1"]


@pytest.mark.parametrize(("extra", "message"), [
    ({"campaign": {"name": "beach", "scene": "flume"}}, "campaign.scene: unknown template"),
    ({"scene": {"slope": 0.1}}, "scene.slope: not an argument of the solitary_beach template"),
    ({"campaign": {"name": "b", "scene": "solitary_beach", "base": "x.toml"}},
     "campaign.scene: give either a base case"),
    ({"case": [{"scene.heigth": 0.06}]}, "case.scene.heigth: not an argument"),
    ({"case": [{"scene.height": 0.06}],
      "derived": {"run.end_time": "5", "scene.freeboard": "0.05"}},
     "derived.scene.freeboard: set after the case was built"),
])
def test_a_bad_scene_campaign_is_named(extra, message):
    with pytest.raises(CampaignError, match=re.escape(message)):
        _scene_campaign(**extra)


def test_a_row_the_template_refuses_is_a_failed_case():
    """A row whose scene the template cannot build (H/d above the limit) fails alone, with the
    template's reason; the others are built."""
    campaign = _scene_campaign(case=[{"scene.height": 0.06}, {"scene.height": 0.25}])
    good, bad = campaign.cases
    assert good.error is None and good.case["wave"]["height"] == 0.06
    assert bad.error is not None and bad.error.startswith("scene: height: H/d")


