"""Scene templates: case dicts for common flume set-ups, built from physical parameters.

The main template is a solitary wave on a plane beach (optionally truncated at a crest of
freeboard Z), the set-up of Baldock, Peiris & Hogg (2012). It models only what the scene
requires: the wave is initialised in the domain just ahead of the toe (no paddle, no long flat
flume), the flat section is as long as the wave, and water that passes the crest and falls below
it is retired into a counted sink (``measure.overtopping.sink_below``) instead of a collection
tank. For comparison the same beach can be fed by a piston paddle at the end of a long flat flume,
as in the laboratory (``generation="piston"``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .waves.solitary import SolitaryWave, solitary_wave

G = 9.81  # m/s2

#: Resolution presets: dp = min(d / per_depth, H / per_height), rounded down to a whole number
#: of rows over the depth. Measured (docs/validation.md §4.8, benchmarks/speed_accuracy):
#: "medium" (7.2-13 mm on the Baldock et al. 2012 rows) overtops with mean |error| 18.2 %, bias
#: -17.7 %, in a median 255 s per case on 1 thread; a fixed 14 mm gave 10.8 % in 182 s in one
#: draw, and 18.7 % (bias -18.6 %) as the median of three members per row (§4.11, in a median
#: 128 s). Its run-up (§4.9) is closer than 14 mm's: mean |error| 10.0 %, bias -4.9 % (14 mm:
#: 10.7-16.6 % in four draws), in a median 368 s and up to 23 minutes for the smallest waves.
#: Neither is converged: the error moves by 10-20 points per row between neighbouring spacings
#: and between draws. "coarse" (9.5-21.7 mm, §4.20, one run per row): overtopping 15.8 %, bias
#: -12.7 %, in a median 55 s per case; run-up 19.4 %, max 38.4 %, in a median 73 s: a first
#: look, not a study. "fine" is not characterised. For rows at other depths, "d/N" (N rows
#: over the depth; the validated 14 mm is d/15 at d = 0.21 m) scales the validated spacing.
RESOLUTIONS: dict[str, tuple[float, float]] = {
    "coarse": (12.0, 3.0),
    "medium": (20.0, 4.0),
    "fine": (30.0, 6.0),
}


#: The template's wall physics (docs/validation.md §4): modified dynamic boundary particles
#: (English et al. 2021), so that a swash film rests on the bed instead of about half a spacing
#: above it, with the law-of-the-wall bed shear stress of a smooth bed (Launder & Spalding 1974),
#: the friction a film a few particles thick cannot resolve. No constant is fitted: with them the
#: run-up changes by 2 % between 14 and 10 mm, where dynamic boundary particles change by 15 %.
BEACH_NUMERICS: dict[str, Any] = {"boundary": "mdbc", "wall_friction": "log-law"}

#: The template's wave.theory for the wave set in the domain: the Euler equations' exact solitary
#: wave (Clamond & Dutykh 2013; docs/waves.md), which travels the flat bed unchanged, where the
#: long-wave Rayleigh shape re-adjusts (+2 to +6 % in height at H/d = 0.6) with up to 17 % more
#: water than a solitary wave of its height (docs/validation.md §4.4). A piston paddle follows
#: Goring's trajectory of the Rayleigh shape (PISTON_WAVE_THEORY).
BEACH_WAVE_THEORY = "exact"
PISTON_WAVE_THEORY = "rayleigh"


@dataclass(frozen=True)
class SolitaryGeometry:
    """Derived lengths of a solitary-wave beach scene (m, s)."""

    c: float  # celerity of the wave of that theory, m/s
    crest_x: float  # initial crest position (toe at x = 0)
    x_start: float  # left end wall
    x_top: float  # end of the slope (crest edge when truncated)
    y_top: float  # elevation of the slope's end
    runup_estimate: float  # R used to size the scene, m above still water
    end_time: float


def resolution_dp(resolution: str | float, depth: float, height: float) -> float:
    """Particle spacing (m) for a preset name, ``"d/N"`` (N rows over the still-water depth, a
    whole number: the spacing scales with each row's depth) or an explicit spacing."""
    if isinstance(resolution, str):
        rows = resolution.replace(" ", "")
        if rows.startswith("d/"):
            try:
                n = int(rows[2:])
            except ValueError:
                n = 0
            if n < 1:
                raise ValueError(f"resolution: {resolution!r}: expected d/N with N a whole "
                                 "number of particle rows over the depth, e.g. d/15")
            return depth / n
        if resolution not in RESOLUTIONS:
            raise ValueError(
                f"resolution: unknown preset {resolution!r}; choose one of {sorted(RESOLUTIONS)}"
                ", d/N (N rows over the depth) or give dp in m"
            )
        per_depth, per_height = RESOLUTIONS[resolution]
        # a whole number of rows over the depth, so the still water is filled exactly to d
        return depth / math.ceil(depth / min(depth / per_depth, height / per_height) - 1e-9)
    if not resolution > 0:
        raise ValueError(f"resolution: dp must be > 0 m, got {resolution!r}")
    return float(resolution)


def solitary_geometry(
    depth: float, height: float, tan_beta: float, freeboard: float | None = None,
    theory: str = BEACH_WAVE_THEORY,
) -> SolitaryGeometry:
    """Sizes the scene from the wave (of wave.theory ``theory``) and the beach.

    The crest starts where the wave's front has fallen to 2 % of H at the toe
    (|x| = arccosh(sqrt(50)) / k for the sech^2 shapes), the end wall where its back has fallen
    to 2 % too. The slope runs to the crest (truncated beach) or to 1.3 times a run-up estimate:
    Synolakis (1987), R/d = 2.831 sqrt(cot beta) (H/d)^(5/4), capped at 2 d since it
    over-predicts breaking waves.
    The run ends after the front has climbed and fallen back: travel to the shoreline plus
    3 times the up-rush time sqrt(2R/g) / sin(beta) of a ballistic front: a cap only, the
    recession rule (measure.runup.stop_when_receded) ends the run (1.5 times was too short for
    a swash tongue held back by the bed: 4 of 11 run-up rows with the exact wave ran into it).
    """
    if not (depth > 0 and height > 0):
        raise ValueError(f"depth and height must be > 0 m, got d = {depth!r}, H = {height!r}")
    if height / depth >= 0.78:
        raise ValueError(f"height: H/d = {height / depth:.3f} is above the limiting 0.78")
    if not 0 < tan_beta < 10:
        raise ValueError(f"tan_beta: must be in (0, 10), got {tan_beta!r}")
    if freeboard is not None and not (math.isfinite(freeboard) and freeboard > 0):
        # a crest at or below still water would spill the still water into the tank behind it
        # before any wave came: that is a weir's steady flow, not a wave's overtopping
        raise ValueError(f"freeboard: the crest must lie above still water (Z > 0 m), got Z = "
                         f"{freeboard!r} m")
    wave = solitary_wave(height, depth, G, theory)
    c = wave.c
    half = wave.half_length(0.02)
    crest_x = -half
    x_start = crest_x - half
    r_syn = 2.831 * math.sqrt(1.0 / tan_beta) * (height / depth) ** 1.25 * depth
    runup = min(r_syn, 2.0 * depth)
    y_top = depth + freeboard if freeboard is not None else depth + 1.3 * runup
    x_top = y_top / tan_beta
    sin_beta = tan_beta / math.sqrt(1 + tan_beta**2)
    travel = (abs(crest_x) + depth / tan_beta) / c
    uprush = math.sqrt(2 * max(runup, 0.05 * depth) / G) / sin_beta
    return SolitaryGeometry(c, crest_x, x_start, x_top, y_top, runup, travel + 3.0 * uprush)


def solitary_beach(
    *,
    depth: float,
    height: float,
    tan_beta: float,
    freeboard: float | None = None,
    crest_width: float = 0.0,
    resolution: str | float = "medium",
    name: str | None = None,
    numerics: dict[str, Any] | None = None,
    end_time: float | None = None,
    output_interval: float = 0.1,
    threads: int = 0,
    generation: str = "initial-condition",
    flat_length: float = 10.5,
    crest_shift: float = 0.0,
    theory: str | None = None,
) -> dict[str, Any]:
    """Case dict: a solitary wave of height H (m) at the toe of a plane beach of slope tan_beta
    in still water of depth d (m); with a freeboard Z (m) the beach is truncated at a crest
    Z above still water and the volume passing the crest's landward edge is measured.

    ``crest_width`` (m, with a freeboard only): a horizontal crest of that width behind the top
    of the slope; the control section is its landward edge, where the water leaves the crest
    (0, the default: the slope ends at a sharp crest edge, Baldock et al.'s truncated beach).
    Behind the section lies the collection tank: water there below the crest is retired into
    the counted sink, so the volume does not depend on what stands behind the crest.

    ``generation``: ``"initial-condition"`` (the template) sets the wave in the domain a wave
    length ahead of the toe; ``"piston"`` makes it with a piston paddle (Rayleigh/Goring
    trajectory) ``flat_length`` m (default 10.5 m, Baldock et al.'s flume) ahead of the toe, whose
    ``wave.height`` is the paddle's input: calibrate it at the toe gauge
    (:func:`overtop.waves.calibrate_height`) to define H there, as the laboratory does.

    ``theory``: the wave.theory (``"rayleigh"``, ``"boussinesq"``; ``"exact"`` for the wave set
    in the domain only); default :data:`BEACH_WAVE_THEORY` in the domain,
    :data:`PISTON_WAVE_THEORY` for the piston.

    ``crest_shift`` (m, initial-condition only) moves the wave's initial crest shoreward and
    nothing else: a fraction of dp samples the same wave differently on the particle lattice
    (the members of an ensemble, :func:`overtop.validation.run_validation`); the wave arrives
    crest_shift / c earlier.

    Gauges: at the initial crest (or mid-flume), half-way to the toe, and at the toe (x = 0). The
    run-up is measured on the slope from the toe to its end; overtopping at the crest edge.
    """
    if generation not in ("initial-condition", "piston"):
        raise ValueError(
            f"generation: expected 'initial-condition' or 'piston', got {generation!r}")
    if generation == "piston" and not (math.isfinite(flat_length) and flat_length > 0):
        raise ValueError(f"flat_length: must be > 0 m, got {flat_length!r}")
    if theory is None:
        theory = PISTON_WAVE_THEORY if generation == "piston" else BEACH_WAVE_THEORY
    if theory == "exact" and generation == "piston":
        raise ValueError("theory: 'exact' is for generation='initial-condition'; a piston follows "
                         "Goring's trajectory of a sech^2 shape ('rayleigh' or 'boussinesq')")
    geo = solitary_geometry(depth, height, tan_beta, freeboard, theory)
    dp = resolution_dp(resolution, depth, height)
    if not math.isfinite(crest_shift) or abs(crest_shift) > dp:
        raise ValueError(f"crest_shift: must be within one spacing (|shift| <= {dp:g} m), "
                         f"got {crest_shift!r}")
    if not (math.isfinite(crest_width) and crest_width >= 0.0):
        raise ValueError(f"crest_width: must be >= 0 m, got {crest_width!r}")
    if crest_width > 0.0 and freeboard is None:
        raise ValueError("crest_width: a crest needs a freeboard (the beach is truncated at "
                         "Z above still water)")
    if crest_shift != 0.0 and generation == "piston":
        raise ValueError("crest_shift: only for generation='initial-condition' (the piston "
                         "paddle places the wave itself)")
    shoreline = depth / tan_beta
    x_rear = geo.x_top + crest_width  # the crest's landward edge: the control section
    x_end = x_rear + 4 * dp if freeboard is not None else geo.x_top + 2 * dp
    piston = generation == "piston"
    # The fluid's left end: the end wall behind the wave, or the paddle's face.
    x_left = -flat_length if piston else geo.x_start
    walls: list[list[float]] = [
        [x_left, depth + 3 * height],
        [x_left, 0.0],
        [0.0, 0.0],
        [geo.x_top, geo.y_top],
    ]
    if crest_width > 0.0:
        walls.append([x_rear, geo.y_top])
    if piston:
        # The bed runs on behind the paddle (it slides over it); the paddle is its own wall.
        walls = [[x_left - 4 * dp, 0.0]] + walls[2:]
    # A truncated beach ends at its crest edge, with no face behind it. Water that passes the
    # edge falls freely into the sink below (measure.overtopping.sink_below), as the laboratory's
    # ventilated nappe fell into its tank. A wall face there (the model has no air to hold the
    # nappe off it) kept the slow film of the wave's tail on the edge: at 14 mm the mean
    # overtopping error went from -17.7 to -10.8 % without it (docs/validation.md §4.7).
    far = x_left / 2 if piston else geo.crest_x
    measure: dict[str, Any] = {
        "gauges": [round(far, 6), round(far / 2, 6), 0.0],
        # A single wave: the run ends once the front has fallen back by a fifth of its peak
        # (run.end_time, sized from a conservative run-up estimate, is only the cap).
        "runup": {
            "slope": [[0.0, 0.0], [round(geo.x_top, 6), round(geo.y_top, 6)]],
            "stop_when_receded": 0.8,
        },
    }
    if freeboard is not None:
        # Water past the crest edge that has fallen below the crest is in the collection tank:
        # it is retired there, so it can neither run back across the section nor creep under
        # the slope's end, and the scene does not simulate the tank.
        measure["overtopping"] = {"x": round(x_rear, 6), "sink_below": round(geo.y_top, 6)}
    label = name or (
        f"beach_d{depth:g}_H{height:g}" + (f"_Z{freeboard:g}" if freeboard is not None else "")
        + (f"_B{crest_width:g}" if crest_width > 0.0 else "") + f"_dp{dp:.4g}"
    )
    wall_list: list[dict[str, Any]] = [
        {"name": "beach", "points": [[round(a, 6), round(b, 6)] for a, b in walls]}]
    wave: dict[str, Any] = {"type": "solitary", "theory": theory, "height": height}
    t_end = geo.end_time
    if crest_width > 0.0:
        # the cap allows for the water's crossing of the crest at the speed of a bore of the
        # run-up estimate's excess over the crest (at least 5 % of d)
        t_end += crest_width / math.sqrt(G * max(geo.runup_estimate - freeboard, 0.05 * depth))
    if piston:
        wall_list.insert(0, {"name": "paddle", "motion": "piston",
                             "points": [[round(x_left, 6), round(depth + 3 * height, 6)],
                                        [round(x_left, 6), 0.0]]})
        wave["method"] = "piston"
        # the crest leaves the paddle at mid-stroke, T/2 after the start, then travels to the
        # toe; the rest as for the wave set in the domain
        sol = SolitaryWave(height, depth, G, theory)
        t_end += 0.5 * sol.duration + (flat_length - abs(geo.crest_x)) / geo.c
    else:
        wave.update(method="initial-condition", depth=depth,
                    crest_x=round(geo.crest_x + crest_shift, 6))
    case: dict[str, Any] = {
        "case": {"name": label},
        "fluid": {
            "density": 1000.0,
            "viscosity": 1e-6,
            "region": [{"level": depth, "x": [round(x_left, 6), round(shoreline, 6)]}],
        },
        "resolution": {"dp": round(dp, 8)},
        "domain": {
            "x": [round(x_left - 4 * dp, 6), round(x_end, 6)],
            "y": [round(-4 * dp, 6), round(geo.y_top + depth + 2 * height, 6)],
        },
        "wall": wall_list,
        "wave": wave,
        "measure": measure,
        "run": {
            "end_time": round(end_time if end_time is not None else t_end, 3),
            "output_interval": output_interval,
            "threads": threads,
        },
    }
    case["numerics"] = {**BEACH_NUMERICS, **(numerics or {})}
    return case
