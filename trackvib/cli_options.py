"""The command line's shared parts: the TRACK options of every sub-command, number parsing,
exit statuses and output (one JSON object with ``--json``, else text lines); the commands
themselves are in :mod:`trackvib.cli`."""
from __future__ import annotations

import argparse
import json
import math

from .params import VEHICLE_KINDS
from .presets import preset, preset_names

__all__ = ["TRACK_OPTIONS", "EXIT_BAD_INPUT", "EXIT_NUMERICAL", "CLIError", "add_track_options",
           "track_from_args"]

#: flat parameter name -> (help text, unit)
TRACK_OPTIONS = {
    "EI": ("bending stiffness of the beam", "N m^2"),
    "kbar": ("mean vertical foundation stiffness", "N/m^2"),
    "G": ("shear stiffness of the foundation", "N m/m"),
    "m": ("beam mass per unit length", "kg/m"),
    "zeta": ("vertical damping ratio of the foundation, Eq. (45)", "-"),
    "beta": ("shear damping ratio of the foundation, Eq. (45)", "-"),
    "m0": ("vehicle mass", "kg"),
    "omega0": ("vehicle eigenfrequency, Eq. (45)", "rad/s"),
    "zeta0": ("vehicle damping ratio, Eq. (45)", "-"),
    "g": ("gravitational acceleration", "m/s^2"),
}


#: exit status for bad input (ParameterError, malformed command line)
EXIT_BAD_INPUT = 2
#: exit status for a numerical failure on valid input (NumericalError)
EXIT_NUMERICAL = 3


def _one_line(exc: Exception) -> str:
    return " ".join(str(exc).split())


class CLIError(Exception):
    """Bad command-line input: reported as one line on stderr, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):            # argparse's own errors: one line, exit 2
        raise CLIError(message)


def _float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def add_track_options(p: argparse.ArgumentParser) -> None:
    """The TRACK options shared by every sub-command."""
    g = p.add_argument_group("TRACK (preset and overrides, SI units)")
    g.add_argument("--preset", default="verification", metavar="NAME",
                   help="named parameter set: " + ", ".join(preset_names())
                   + " (default: verification)")
    for name, (text, unit) in TRACK_OPTIONS.items():
        g.add_argument(f"--{name}", type=_float, metavar="X", help=f"{text} [{unit}]")
    g.add_argument("--vehicle", choices=VEHICLE_KINDS, default="sdof",
                   help="sdof: the spring-mass vehicle of Eq. (5) (default); force: a constant "
                        "moving force -m0 g (no suspension; --omega0 and --zeta0 unused)")
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")


def track_from_args(args):
    """The Track named by ``--preset`` with the given overrides and ``--vehicle`` applied."""
    overrides = {k: getattr(args, k) for k in TRACK_OPTIONS if getattr(args, k) is not None}
    return preset(args.preset).replace(**overrides).with_vehicle_kind(args.vehicle)


def _emit(args, obj: dict, lines) -> None:
    if args.json:
        print(json.dumps(obj))
    else:
        for line in lines:
            print(line)
