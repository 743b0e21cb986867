"""Common machinery of overtop.empirical: slope parsing, input checks, validity warnings, result
types, vectorisation."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from overtop.empirical import (
    OvertoppingResult,
    ValidityWarning,
    format_slope,
    iribarren,
    owen1980,
    parse_slope,
    taw2002,
    wave_steepness,
)
from overtop.empirical.common import ValidityReport, broadcast, check_cot, check_positive


@pytest.mark.parametrize(
    ("text", "cot"),
    [
        ("1:3", 3.0),
        (" 1 : 2.5 ", 2.5),
        ("1:0.5", 0.5),
        ("1:0", 0.0),
        ("vertical", 0.0),
        ("cot=4", 4.0),
        ("COT 4", 4.0),
        ("tan=0.25", 4.0),
        ("deg=45", 1.0),
        ("45deg", 1.0),
        ("90°", 0.0),
    ],
)
def test_parse_slope_accepts(text: str, cot: float) -> None:
    assert parse_slope(text) == pytest.approx(cot, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize(
    "text",
    ["3", "3:1", "2:3", "1:-3", "tan=0", "tan=-1", "deg=0", "deg=95", "cot=-2", "abc", "1:3:4",
     ""],
)
def test_parse_slope_rejects_wrongly_written_slopes(text: str) -> None:
    with pytest.raises(ValueError, match="slope"):
        parse_slope(text)


def test_parse_slope_rejects_numbers() -> None:
    with pytest.raises(ValueError, match="cot_alpha"):
        parse_slope(3.0)  # type: ignore[arg-type]


def test_format_slope_round_trip() -> None:
    for cot in (0.0, 0.5, 3.0, 9.31):
        assert parse_slope(format_slope(cot)) == pytest.approx(cot, rel=1e-3)


def test_wave_parameters() -> None:
    # empirical.md §2: Hs 2 m, Tp 5 s -> s_op 0.05124, xi 1.473 on 1:3
    assert wave_steepness(2.0, 5.0) == pytest.approx(0.05124, rel=1e-3)
    assert iribarren(3.0, 2.0, 5.0) == pytest.approx(1.473, rel=1e-3)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"Hm0": -2.0}, "Hm0"),
        ({"Hm0": 0.0}, "Hm0"),
        ({"Tm10": 0.0}, "Tm10"),
        ({"Tm10": math.nan}, "Tm10"),
        ({"Rc": math.inf}, "Rc"),
        ({"cot_alpha": -3.0}, "cot_alpha"),
        ({"cot_alpha": 0.0}, "cot_alpha"),
        ({"gamma_f": 0.0}, "gamma_f"),
        ({"gamma_beta": -0.5}, "gamma_beta"),
    ],
)
def test_impossible_input_raises_value_error_naming_argument(kwargs: dict, name: str) -> None:
    args = {"Hm0": 2.0, "Tm10": 5.0, "Rc": 3.0, "cot_alpha": 3.0}
    extra = {k: v for k, v in kwargs.items() if k not in args}
    args.update({k: v for k, v in kwargs.items() if k in args})
    with pytest.raises(ValueError, match=name):
        taw2002(**args, **extra)


def test_check_helpers_report_count_for_arrays() -> None:
    with pytest.raises(ValueError, match=r"2 values"):
        check_positive("H", np.array([1.0, -1.0, 0.0]))
    with pytest.raises(ValueError, match="vertical"):
        check_cot("cot_alpha", np.array([0.0]))
    check_cot("cot_alpha", np.array([0.0]), allow_vertical=True)


def test_broadcast_shape_error_names_arguments() -> None:
    with pytest.raises(ValueError, match=r"Hs\(2,\).*Rc\(3,\)"):
        broadcast(Hs=[1.0, 2.0], Rc=[1.0, 2.0, 3.0])


def test_validity_report_warns_and_returns_messages() -> None:
    rep = ValidityReport("X")
    rep.outside("a", np.array([0.5, 2.0, 3.0]), 1.0, 2.5)
    rep.when(np.array([True, False]), "something")
    with pytest.warns(ValidityWarning) as rec:
        msgs = rep.emit()
    assert len(msgs) == 2 and len(rec) == 2
    assert msgs[0].startswith("X: a = 0.5 to 3 outside the fitted range 1 to 2.5 for 2 of 3")
    assert "(1 of 2 inputs)" in msgs[1]


def test_outside_range_warns_and_still_computes() -> None:
    with pytest.warns(ValidityWarning, match="cot_alpha"):
        res = taw2002(2.0, 5.0, 3.0, 8.0)
    assert res.q > 0
    assert any("cot_alpha" in m for m in res.validity)


def test_inside_range_has_empty_validity() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = taw2002(2.0, 5.0, 3.0, 3.0)
    assert res.validity == ()


def test_scalar_in_scalar_out_and_arrays_broadcast() -> None:
    res = taw2002(2.0, 5.0, 3.0, 3.0)
    assert isinstance(res, OvertoppingResult)
    assert np.ndim(res.q) == 0 and isinstance(res.branch, str)
    assert float(res.q_lps) == pytest.approx(float(res.q) * 1000)
    rc = np.array([1.0, 2.0, 3.0])
    arr = taw2002(2.0, 5.0, rc[:, None], np.array([2.0, 3.0, 4.0])[None, :])
    assert arr.q.shape == (3, 3) and arr.branch.shape == (3, 3)
    for i in range(3):
        for j, cot in enumerate((2.0, 3.0, 4.0)):
            one = taw2002(2.0, 5.0, rc[i], cot)
            assert arr.q[i, j] == pytest.approx(one.q, rel=1e-14)
            assert arr.branch[i, j] == one.branch


def test_summary_is_json_friendly() -> None:
    import json

    with pytest.warns(ValidityWarning):
        res = owen1980(np.array([2.0, 2.0]), 6.0, np.array([3.0, 0.1]), 2.0)
    text = json.dumps(res.summary())
    assert "Owen1980" in text and "validity" in text


def test_coefficient_set_by_name_and_unknown_name() -> None:
    a = taw2002(2.0, 5.0, 3.0, 3.0, coefficients="TAW2002-design")
    assert a.coefficients == "TAW2002-design"
    with pytest.raises(ValueError, match="unknown"):
        taw2002(2.0, 5.0, 3.0, 3.0, coefficients="TAW2002-best")
