"""A side door into the simulated controller for tests and demos: a TCP port taking one command a line,
to set what the controller's wiring would (`python -m app sim … --control HOST:PORT`).

    input N 0|1        input i N (0–15) low (0: held, lamp lit) or high (1: open)
    home J DEG|none    the HOME sensor of joint J (1–6) reads low within ±0.5° of DEG; none: no sensor
    help               this list

Each command is answered `OK`, or `ERR <the line>`; the help text ends with an empty line."""

from __future__ import annotations

import socketserver
import threading

from app.device.simulator.controller import SimulatedController

HELP = __doc__.split("\n\n")[1].strip("\n")


def apply_command(controller: SimulatedController, line: str) -> str:
    """What the control port answers to `line` (after acting on it)."""
    words = line.split()
    try:
        if len(words) == 3 and words[0].lower() == "input" and words[2] in ("0", "1"):
            controller.set_input(int(words[1]), words[2] == "1")
            return "OK"
        if len(words) == 3 and words[0].lower() == "home":
            at = None if words[2].lower() == "none" else float(words[2])
            controller.set_home_position(int(words[1]), at)
            return "OK"
    except ValueError:
        pass
    if words == ["help"]:
        return "\n".join(x.strip() for x in HELP.splitlines()) + "\n"
    return f"ERR {line}"


class ControlServer:
    def __init__(self, controller: SimulatedController, host: str, port: int) -> None:
        outer = self

        class Handler(socketserver.StreamRequestHandler):
            def handle(self) -> None:
                for raw in self.rfile:
                    line = raw.decode("utf-8", errors="replace").strip()
                    if line:
                        reply = apply_command(outer.controller, line)
                        self.wfile.write(reply.replace("\n", "\r\n").encode("utf-8") + b"\r\n")

        self.controller = controller
        socketserver.ThreadingTCPServer.allow_reuse_address = True
        self._server = socketserver.ThreadingTCPServer((host, port), Handler)
        self._server.daemon_threads = True
        self._thread = threading.Thread(target=self._server.serve_forever, name="sim-control", daemon=True)

    @property
    def address(self) -> tuple[str, int]:
        host, port = self._server.server_address[:2]
        return str(host), int(port)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        if self._thread.is_alive():
            self._server.shutdown()
            self._thread.join(timeout=3.0)
        self._server.server_close()
