"""`python -m app`: the GUI, or a subcommand (sim, ports, upload, read, backup, restore, params, kin,
lint)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from app import __version__
from app.command_line import prepare_streams, run_to_closed_pipe
from app.device import cli as device_cli
from app.device import commission_cli, transfer_cli
from app.program import cli as program_cli
from app.robot import cli as robot_cli


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m app", description="RobotAnno Studio")
    parser.add_argument("--version", action="version", version=f"RobotAnno Studio {__version__}")
    parser.add_argument(
        "--connect",
        metavar="URL",
        help="connect at start: a port (COM3, /dev/ttyUSB0), socket://host:port, or sim:// "
        "for the built-in simulated controller",
    )
    parser.add_argument("--lang", choices=("en", "zh"), help="language of the window (default: the system's)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    device_cli.register(sub)
    transfer_cli.register(sub)
    params_actions = robot_cli.register(sub)
    commission_cli.register(params_actions, _data_folder)
    program_cli.register(sub)
    return parser


def _data_folder() -> Path:
    from app.ui.user_folders import data_folder  # only here may a command reach into ui (no Qt in it)

    return data_folder()


def main(argv: list[str] | None = None) -> int:
    """The entry point of `python -m app` and of the installed commands."""
    prepare_streams()
    return run_to_closed_pipe(lambda: _run(argv))


def _run(argv: list[str] | None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        from app.ui.application import run_gui

        return run_gui(connect=args.connect, lang=args.lang)
    return int(args.run(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
