"""Command-line subcommands of the robot model: `params` and `kin`."""

from __future__ import annotations

import argparse

from app.robot.kinematics import cli as kin_cli
from app.robot.params import cli as params_cli


def register(sub: argparse._SubParsersAction) -> argparse._SubParsersAction:
    """Add `params` and `kin`; returns the `params` actions (see params_cli.register)."""
    actions = params_cli.register(sub)
    kin_cli.register(sub)
    return actions
