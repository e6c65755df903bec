"""`python -m app.device.simulator --tcp HOST:PORT | --pty`: the simulated controller on its own."""

from __future__ import annotations

import argparse
import sys

from app.device.cli import add_sim_arguments, run_sim


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m app.device.simulator", description=__doc__)
    add_sim_arguments(parser)
    return run_sim(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
