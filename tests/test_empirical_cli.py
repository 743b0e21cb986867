"""The `overtop formulas` sub-command (python/overtop/formulas_cli.py)."""

from __future__ import annotations

import argparse
import json
import subprocess
import sys

import pytest
from overtop import formulas_cli

BASE = ["--Hm0", "2", "--Tm-1,0", "5", "--Rc", "3", "--slope", "1:3"]


def rows_by_set(doc: dict, kind: str) -> dict[str, dict]:
    return {r["coefficients"]: r for r in doc[kind]}


def test_table(capsys: pytest.CaptureFixture[str]) -> None:
    assert formulas_cli.main(BASE) == 0
    out = capsys.readouterr().out
    for text in ("Owen1980", "Besley1999", "VdMJ1995-mean", "HedgesReis-OWECscript-unverified",
                 "TAW2002-design", "EurOtop2007-det", "EurOtop2018-design",
                 "Yamamoto & Horikawa (1992)", "Shiigai & Kono (1970)", "Run-up"):
        assert text in out
    assert "18.96" in out and "20.19" in out and "11.99" in out and "12.52" in out
    assert "Tp = 1.107*Tm-1,0 = 5.535 s assumed" in out


def test_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert formulas_cli.main([*BASE, "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    q = rows_by_set(doc, "overtopping")
    assert q["TAW2002-design"]["value"] == pytest.approx(0.01896, rel=1e-3)
    assert q["EurOtop2018-mean"]["value"] == pytest.approx(0.01252, rel=1e-3)
    assert q["EurOtop2018-mean"]["groups"]["xi"] == pytest.approx(1.473, rel=1e-3)
    assert q["VdMJ1995-mean"]["notes"][0].startswith("Tp = 1.107")
    assert doc["derived"]["Tp"] == pytest.approx(5.535)
    r = rows_by_set(doc, "runup")
    assert r["TAW2002-design"]["value"] == pytest.approx(5.154, rel=1e-3)
    sk = [x for x in doc["overtopping"] if x["method"] == "Shiigai & Kono (1970)"][0]
    assert sk["applicable"] is False and "--sk-m" in sk["reason"]


def test_given_periods_and_shiigai_kono(capsys: pytest.CaptureFixture[str]) -> None:
    args = [*BASE, "--Tp", "5.5", "--Tm", "4.5", "--sk-m", "0.6", "--sk-k", "2.0", "--json"]
    assert formulas_cli.main(args) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["period_notes"] == []
    sk = [x for x in doc["overtopping"] if x["method"] == "Shiigai & Kono (1970)"][0]
    assert sk["applicable"] and sk["value"] > 0


def test_strict_periods_skips_methods(capsys: pytest.CaptureFixture[str]) -> None:
    assert formulas_cli.main([*BASE, "--strict-periods", "--json"]) == 0
    q = rows_by_set(json.loads(capsys.readouterr().out), "overtopping")
    assert q["Owen1980"]["applicable"] is False and "Tm" in q["Owen1980"]["reason"]
    assert q["TAW2002-mean"]["applicable"]


def test_vertical_wall(capsys: pytest.CaptureFixture[str]) -> None:
    args = ["--Hm0", "2", "--Tm-1,0", "6", "--Rc", "1", "--slope", "vertical", "--h", "3",
            "--json"]
    assert formulas_cli.main(args) == 0
    q = json.loads(capsys.readouterr().out)["overtopping"]
    by = {(r["method"], r["coefficients"]): r for r in q}
    assert by[("EurOtop (2018) vertical wall", "EurOtop2018-mean")]["value"] == pytest.approx(
        0.1404, rel=1e-3)
    assert by[("EurOtop (2007) vertical wall", "EurOtop2007-vertical")]["value"] == (
        pytest.approx(0.2419, rel=1e-3))
    assert not by[("Owen (1980)", "")]["applicable"]


def test_bad_input(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        formulas_cli.main(["--Hm0", "2", "--Tm-1,0", "5", "--Rc", "3", "--slope", "3:1"])
    assert exc.value.code == 2
    assert "1:n" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        formulas_cli.main(["--Hm0", "-2", "--Tm-1,0", "5", "--Rc", "3", "--slope", "1:3"])
    assert formulas_cli.main([*BASE, "--sk-m", "0.6"]) == 2
    assert formulas_cli.main([*BASE, "--beta", "120"]) == 2


def test_add_parser_for_the_main_cli(capsys: pytest.CaptureFixture[str]) -> None:
    parser = argparse.ArgumentParser(prog="overtop")
    sub = parser.add_subparsers(dest="command")
    formulas_cli.add_parser(sub)
    args = parser.parse_args(["formulas", *BASE, "--Rc", "-0.5"])
    assert args.func is formulas_cli.run and args.Rc == -0.5
    assert formulas_cli.run(args) == 0
    assert "negative freeboard" in capsys.readouterr().out


def test_module_entry_point() -> None:
    proc = subprocess.run([sys.executable, "-m", "overtop.formulas_cli", *BASE, "--json"],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["inputs"]["slope"] == "1:3"
