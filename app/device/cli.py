"""Command-line subcommands of the device layer: `sim` and `ports`.

`sim` serves the simulated controller on TCP or a pseudo-terminal; `ports` lists this machine's serial
ports."""

from __future__ import annotations

import argparse
import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from types import FrameType
from typing import Protocol

from app.device.simulator.factory import make_controller
from app.device.simulator.options import SimOptions


def register(sub: argparse._SubParsersAction) -> None:
    sim = sub.add_parser(
        "sim",
        help="run the simulated controller on a TCP port or a pseudo-terminal",
        description="Run the simulated controller on a TCP port or a pseudo-terminal.",
        epilog=CONTROL_EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_sim_arguments(sim)
    sim.set_defaults(run=run_sim)
    ports = sub.add_parser("ports", help="list the serial ports of this machine")
    ports.set_defaults(run=run_ports)


def add_sim_arguments(parser: argparse.ArgumentParser) -> None:
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--tcp", metavar="HOST:PORT", help="listen on HOST:PORT (PORT 0: any free port)")
    where.add_argument("--pty", action="store_true", help="serve on a pseudo-terminal (Linux, macOS)")
    parser.add_argument("--state", metavar="DIR", help="keep slots, parameters and position in DIR")
    parser.add_argument("--line-rate", action="store_true", help="limit both directions to 11,520 bytes/s")
    parser.add_argument(
        "--control",
        metavar="HOST:PORT",
        help="also listen on HOST:PORT for control commands that set inputs and HOME sensors "
        "(`input 7 0`, `home 2 10.5`; see below)",
    )


CONTROL_EPILOG = (
    "control port (--control HOST:PORT): one command a line, each answered OK or ERR <line>:\n"
    "  input N 0|1        input i N (0-15) low (0: held, lamp lit) or high (1: open, the default);\n"
    "                     a program waiting on `G06 I=PN.0` / `I=PN.1` goes on\n"
    "  home J DEG|none    the HOME sensor of joint J (1-6) reads low within +-0.5 deg of DEG\n"
    "                     (default: the power-on angle _rePosJ#); none: no sensor\n"
    "  help               the list of commands\n"
    "e.g. printf 'input 7 0\\n' | nc 127.0.0.1 PORT. The second line printed names the control port."
)


def _host_port(text: str) -> tuple[str, int] | None:
    host, sep, port = text.rpartition(":")
    if not sep or not port.isdigit() or not 0 <= int(port) <= 65535:
        return None
    return host.strip("[]") or "127.0.0.1", int(port)


@contextmanager
def _until_stopped() -> Iterator[threading.Event]:
    """An event set by SIGTERM (and SIGINT) so the main thread can end cleanly."""
    stop = threading.Event()

    def handler(signum: int, frame: FrameType | None) -> None:
        stop.set()

    previous = {sig: signal.signal(sig, handler) for sig in (signal.SIGTERM, signal.SIGINT)}
    try:
        yield stop
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)


def run_sim(args: argparse.Namespace) -> int:
    options = SimOptions(state=Path(args.state) if args.state else None, line_rate=bool(args.line_rate))
    if args.tcp is not None:
        address = _host_port(args.tcp)
        if address is None:
            print(f"sim: --tcp expects HOST:PORT, not {args.tcp!r}", file=sys.stderr)
            return 2
    elif sys.platform == "win32":
        print("sim: --pty needs Linux or macOS; use --tcp on Windows", file=sys.stderr)
        return 2
    control_address = None
    if args.control is not None:
        control_address = _host_port(args.control)
        if control_address is None:
            print(f"sim: --control expects HOST:PORT, not {args.control!r}", file=sys.stderr)
            return 2
    controller = make_controller(options)
    control = None
    if control_address is not None:
        from app.device.simulator.control_server import ControlServer

        try:
            control = ControlServer(controller, *control_address)
        except OSError as exc:
            print(f"sim: cannot listen on {args.control}: {exc}", file=sys.stderr)
            return 1
    from app.device.simulator.ticker import Ticker

    ticker = Ticker(controller)
    server: _Server
    if args.tcp is not None:
        from app.device.simulator.tcp_server import TcpServer

        assert address is not None
        try:
            tcp = TcpServer(controller, address[0], address[1], options.line_rate)
        except OSError as exc:
            if control is not None:
                control.stop()
            print(f"sim: cannot listen on {args.tcp}: {exc}", file=sys.stderr)
            return 1
        host, port = tcp.address
        banner = f"listening on {host}:{port}"
        server = tcp
    else:
        from app.device.simulator.pty_bridge import PtyServer

        pty = PtyServer(controller, options.line_rate)
        banner = f"pty {pty.path}"
        server = pty
    with _until_stopped() as stop:
        ticker.start()
        server.start()
        print(banner, flush=True)
        if control is not None:
            control.start()
            host, port = control.address
            print(f"control on {host}:{port}", flush=True)
        try:
            while not stop.wait(0.2):
                pass
        finally:
            if control is not None:
                control.stop()
            server.stop()
            ticker.stop()
            controller.save_state()
    return 0


class _Server(Protocol):
    def start(self) -> None: ...

    def stop(self) -> None: ...


def run_ports(args: argparse.Namespace) -> int:
    """One port a line: device, readable description, USB vendor:product, serial number."""
    from app.device.ports import list_serial_ports, simulator_port

    ports = list_serial_ports()
    for p in ports:
        ident = p.identity
        vid_pid = f"{ident.vid:04X}:{ident.pid:04X}" if ident else "-"
        serial_number = ident.serial_number if ident and ident.serial_number else "-"
        print(f"{p.device}\t{p.description}\t{vid_pid}\t{serial_number}")
    sim = simulator_port()
    print(f"{sim.device}\t{sim.description}\t-\t-")
    if not ports:
        print("no serial ports found", file=sys.stderr)
    return 0
