"""`python -m app kin fk|ik`: forward and inverse kinematics from the command line.

Negative angles are plain positionals (`kin fk 0 0 -90 0 -90 0`): argparse reads `-90` as a number
because no option of these parsers looks like a negative number."""

from __future__ import annotations

import argparse
import json
import sys

from app.robot.kinematics.backends import Backend, BackendUnavailable, make_kinematics
from app.robot.kinematics.base import Kinematics, Pose
from app.robot.params.document import ParamDocument, vendor_parameters
from app.robot.params.model import ParameterError, RobotParameters

JOINT_NAMES = ("J1", "J2", "J3", "J4", "J5", "J6")
POSE_NAMES = ("X", "Y", "Z", "A", "B", "C")
EXIT_UNREACHABLE = 1
EXIT_BAD_INPUT = 2


def register(sub: argparse._SubParsersAction) -> None:
    kin = sub.add_parser(
        "kin",
        help="forward and inverse kinematics of the arm",
        description="Forward and inverse kinematics of the arm (protocol.md section 8): mm and degrees.",
    )
    actions = kin.add_subparsers(dest="kin_command", metavar="{fk,ik}", required=True)

    fk = actions.add_parser("fk", help="TCP pose of six joint angles: prints X Y Z A B C")
    for name in JOINT_NAMES:
        fk.add_argument(name, type=float, help=f"angle of {name} (°)")
    _common(fk)
    fk.set_defaults(run=run_fk)

    ik = actions.add_parser(
        "ik",
        help="joint angles reaching a TCP pose: prints J1 … J6, or exits 1 with `unreachable`",
    )
    for name in POSE_NAMES:
        ik.add_argument(name, type=float, help=f"{name} of the TCP ({'mm' if name in 'XYZ' else '°'})")
    ik.add_argument(
        "--seed",
        nargs=6,
        type=float,
        metavar=JOINT_NAMES,
        help="joint angles to start from: the solution nearest them is chosen "
        "(default: the power-on angles of the parameter file)",
    )
    _common(ik)
    ik.set_defaults(run=run_ik)


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--params",
        metavar="FILE",
        help="Parameter.ini to take the model from (default: the vendor's example)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object instead")
    parser.add_argument(
        "--backend",
        choices=[b.value for b in Backend],
        help="default: as ROBOTANNO_KINEMATICS says, else pinocchio where installed, else numpy",
    )


def run_fk(args: argparse.Namespace) -> int:
    loaded = _kinematics(args)
    if isinstance(loaded, int):
        return loaded
    kinematics, _ = loaded
    pose = kinematics.fk([getattr(args, name) for name in JOINT_NAMES])
    if args.json:
        fields = dict(zip("xyzabc", pose.as_tuple(), strict=True))
        print(json.dumps({**fields, "backend": kinematics.name}))
    else:
        print(_numbers(pose.as_tuple()))
    return 0


def run_ik(args: argparse.Namespace) -> int:
    loaded = _kinematics(args)
    if isinstance(loaded, int):
        return loaded
    kinematics, params = loaded
    seed = args.seed if args.seed is not None else params.power_on_angles
    result = kinematics.ik(Pose(*(getattr(args, name) for name in POSE_NAMES)), seed)
    if args.json:
        print(
            json.dumps(
                {
                    "joints": None if result.joints is None else list(result.joints),
                    "position_error_mm": result.position_error_mm,
                    "orientation_error_deg": result.orientation_error_deg,
                    "method": result.method.value,
                    "backend": kinematics.name,
                }
            )
        )
    elif result.joints is not None:
        print(_numbers(result.joints))
    if result.joints is None:
        print(
            f"unreachable: {result.position_error_mm:.3f} mm and {result.orientation_error_deg:.3f}° "
            "from the target at best within the joint limits",
            file=sys.stderr,
        )
        return EXIT_UNREACHABLE
    return 0


def _kinematics(args: argparse.Namespace) -> tuple[Kinematics, RobotParameters] | int:
    """The model the arguments ask for, or the exit code after a message on stderr."""
    try:
        params = vendor_parameters() if args.params is None else ParamDocument.load(args.params).parameters()
    except OSError as exc:
        print(f"{args.params}: cannot read: {exc.strerror or exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except ParameterError as exc:
        print(f"{args.params}: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        return make_kinematics(params, args.backend), params
    except (BackendUnavailable, ValueError) as exc:
        print(str(exc), file=sys.stderr)
        return EXIT_BAD_INPUT


def _numbers(values: tuple[float, ...]) -> str:
    """Three decimals each; a value that rounds to zero prints as 0.000, never -0.000."""
    return " ".join(f"{round(v, 3) + 0.0:.3f}" for v in values)
