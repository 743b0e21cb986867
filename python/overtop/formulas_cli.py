"""``overtop formulas``: a quick design check with every empirical method, no SPH.

    overtop formulas --Hm0 2 --Tm-1,0 5 --Rc 3 --slope 1:3
    overtop formulas --Hm0 2 --Tm-1,0 5 --Rc 3 --slope 1:3 --Tp 5.6 --Tm 4.3 --json

The main CLI (``overtop.cli``) calls :func:`add_parser` and :func:`run`; this module also runs on
its own: ``python -m overtop.formulas_cli --Hm0 2 ...``.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Sequence
from typing import Any, TextIO

from .empirical import Prediction, Row, ShiigaiKonoCoefficients, parse_slope, predict_all

DESCRIPTION = (
    "Mean overtopping discharge q and run-up by every applicable empirical method for one sea "
    "state and structure (incident Hm0 and Tm-1,0 at the toe). Periods other methods need (Tp "
    "for Van der Meer & Janssen and Hedges & Reis, Tm for Owen) are derived from Tm-1,0 with "
    "JONSWAP ratios unless given, and the rows say so."
)


def _positive(text: str) -> float:
    v = _number(text)
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return v


def _number(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return v


def _slope(text: str) -> float:
    try:
        return parse_slope(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def configure(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Add the ``formulas`` options to ``parser``."""
    g = parser.add_argument_group("sea state at the toe (incident)")
    g.add_argument("--Hm0", type=_positive, required=True, metavar="M",
                   help="spectral significant wave height Hm0 (m)")
    g.add_argument("--Tm-1,0", "--Tm10", dest="Tm10", type=_positive, required=True,
                   metavar="S", help="spectral period Tm-1,0 (s)")
    g.add_argument("--Tp", type=_positive, metavar="S",
                   help="peak period (s); default 1.107*Tm-1,0 (JONSWAP gamma=3.3)")
    g.add_argument("--Tm", type=_positive, metavar="S",
                   help="mean zero-crossing period ~Tm02 (s); default 0.778*Tp")
    g.add_argument("--beta", type=_number, default=0.0, metavar="DEG",
                   help="angle of wave attack to the structure normal (degrees, default 0)")
    s = parser.add_argument_group("structure")
    s.add_argument("--Rc", type=_number, required=True, metavar="M",
                   help="crest freeboard above still water (m)")
    s.add_argument("--slope", type=_slope, required=True, metavar="SLOPE",
                   help="seaward slope: '1:3', 'cot=3', 'tan=0.333', 'deg=18.4' or 'vertical'")
    s.add_argument("--h", type=_positive, metavar="M",
                   help="water depth at the toe (m): vertical-wall impulsiveness, VdMJ gamma_h")
    s.add_argument("--gamma-f", dest="gamma_f", type=_positive, default=1.0, metavar="G",
                   help="roughness factor gamma_f (Owen r, Hedges-Reis gamma_r), default 1")
    s.add_argument("--gamma-b", dest="gamma_b", type=_positive, default=1.0, metavar="G",
                   help="berm factor gamma_b, default 1")
    s.add_argument("--foreshore-slope", dest="foreshore", type=_slope, default=None,
                   metavar="SLOPE", help="foreshore slope for Yamamoto-Horikawa (default flat)")
    o = parser.add_argument_group("methods and output")
    o.add_argument("--strict-periods", action="store_true",
                   help="do not derive Tp/Tm from Tm-1,0; skip the methods that need them")
    o.add_argument("--sk-m", dest="sk_m", type=_positive, metavar="M",
                   help="Shiigai-Kono weir coefficient m (with --sk-k)")
    o.add_argument("--sk-k", dest="sk_k", type=_positive, metavar="K",
                   help="Shiigai-Kono k = z_max/H0 (with --sk-m)")
    o.add_argument("--json", action="store_true", help="print JSON instead of a table")
    return parser


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register the ``formulas`` sub-command on an ``argparse`` subparsers object."""
    parser = subparsers.add_parser("formulas", help="empirical overtopping/run-up design check",
                                   description=DESCRIPTION)
    configure(parser)
    parser.set_defaults(func=run)
    return parser


def run(args: argparse.Namespace, out: TextIO | None = None) -> int:
    """Run the ``formulas`` command; returns the exit status (0, or 2 for bad input)."""
    out = sys.stdout if out is None else out
    if (args.sk_m is None) != (args.sk_k is None):
        print("overtop formulas: error: --sk-m and --sk-k go together", file=sys.stderr)
        return 2
    sk = None if args.sk_m is None else ShiigaiKonoCoefficients(
        m=args.sk_m, k=args.sk_k, name="cli", provenance="[R] m and k given on the command line")
    try:
        pred = predict_all(
            args.Hm0, args.Tm10, args.Rc, args.slope, Tp=args.Tp, Tm=args.Tm, h=args.h,
            gamma_f=args.gamma_f, gamma_b=args.gamma_b, beta_deg=args.beta,
            convert_periods=not args.strict_periods, shiigai_kono=sk,
            cot_foreshore=math.inf if args.foreshore in (None, 0.0) else args.foreshore,
        )
    except ValueError as exc:
        print(f"overtop formulas: error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        json.dump(pred.to_dict(), out, indent=2, allow_nan=False, default=_json_default)
        out.write("\n")
    else:
        out.write(format_table(pred))
    return 0


def _json_default(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return None
    raise TypeError(f"not JSON serialisable: {x!r}")


def _tag(provenance: str) -> str:
    """``"[V]"``, ``"[M]"``, ``"[R]"`` or ``"[V/M]"`` from a provenance string."""
    m = re.match(r"\[([^\],]+)", provenance)
    return f"[{m.group(1)}]" if m else ""


def _sig(x: float | None) -> str:
    if x is None:
        return "-"
    if x == 0:
        return "0"
    return f"{x:.4g}"


def format_table(pred: Prediction) -> str:
    """The human-readable table of a :class:`~overtop.empirical.Prediction`."""
    inp = pred.inputs
    lines = [
        f"overtop formulas: Hm0 = {inp['Hm0']:g} m, Tm-1,0 = {inp['Tm-1,0']:g} s, "
        f"Rc = {inp['Rc']:g} m, slope {inp['slope']}"
        + (f", xi_m-1,0 = {pred.derived['xi_m-1,0']:.4g}" if "xi_m-1,0" in pred.derived else ""),
    ]
    lines += [f"  * {n}" for n in pred.period_notes]
    messages: list[str] = []

    def table(title: str, rows: Sequence[Row], unit: str, scale: float) -> None:
        lines.append("")
        lines.append(title)
        header = f"{'method':<31} {'coefficients':<33} {unit:>11}  {'branch':<30} {'tag':<6} notes"
        lines.append(header)
        lines.append("-" * len(header))
        for r in rows:
            if not r.applicable:
                lines.append(f"{r.method:<31} {r.coefficients:<33} {'n/a':>11}  "
                             f"{'not applicable':<30} {'':<6} {r.reason}")
                continue
            refs = []
            for m in r.validity:
                if m not in messages:
                    messages.append(m)
                refs.append(f"[{messages.index(m) + 1}]")
            star = "*" if any("assumed" in n for n in r.notes) else ""
            tag = _tag(r.provenance)
            value = _sig(None if r.value is None else r.value * scale) + star
            lines.append(f"{r.method:<31} {r.coefficients:<33} {value:>11}  {r.branch:<30} "
                         f"{tag:<6} {' '.join(refs)}")

    table("Mean overtopping discharge", pred.overtopping, "q [l/s/m]", 1000.0)
    if pred.runup:
        table("Run-up (Ru2% unless noted)", pred.runup, "R [m]", 1.0)
    lines.append("")
    lines.append("* uses a period derived from Tm-1,0 (see above). Tags: [V] verified, "
                 "[M] memory/secondary, [R] reconstruction / as stated in the reference study.")
    if messages:
        lines.append("Validity (outside the fitted range; values still computed):")
        lines += [f"  [{i + 1}] {m}" for i, m in enumerate(messages)]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point: ``python -m overtop.formulas_cli ...``."""
    parser = argparse.ArgumentParser(prog="overtop formulas", description=DESCRIPTION)
    configure(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
