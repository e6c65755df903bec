"""The run monitor's line guess: the lines it names for the echoes of a run are the lines that ran, in the
order the simulated controller runs them, also where several lines read the same."""

from __future__ import annotations

from app.device import protocol
from app.device.messages import ControlByte, Mode
from app.device.protocol import Slot
from app.device.simulator.controller import SimulatedController
from app.editor.run_follower import RunFollower, echo_key
from app.program import actions as act
from app.program.dry_run import PreviewMachine
from app.program.interpreter import Interpreter
from app.program.parser import parse_program
from app.robot.params.document import vendor_parameters

# A loop and two calls of one part; `G08 ACALL STEP` and `G06 T=100` each stand on several lines, so only
# the flow tells which one an echo is (after `G08 END`, the line after the call that it returns from).
LOOP_AND_CALL = """// counts to three through a call
G08 MOV V1=#0
G08 LOOP:
G08 ACALL STEP   // one step
G06 T=100
G08 IF V1<#3 AJMP LOOP

   G08 ACALL STEP
G06 T=100
G08 EXIT
G08 STEP:
G08 ADD V1=V1+#1
G06 T=100
G08 PRINT V1
G08 END
"""


class _Recording(PreviewMachine):
    """The dry run's machine, noting the line of each echo: the truth the follower is checked against."""

    def __init__(self, interpreter: list[Interpreter]) -> None:
        super().__init__(vendor_parameters())
        self._interpreter = interpreter
        self.ran: list[tuple[int, str]] = []

    def echo(self, text: str) -> None:
        origin = self._interpreter[0].origin
        assert origin is not None and origin.line is not None
        self.ran.append((origin.line, text))


def lines_run(text: str, steps: int = 10_000) -> list[tuple[int, str]]:
    """(line, echo) of each line as the interpreter runs it, until EXIT or the end."""
    holder: list[Interpreter] = []
    machine = _Recording(holder)
    interpreter = Interpreter(parse_program(text), machine)
    holder.append(interpreter)
    for _ in range(steps):
        outcome = interpreter.step()
        if isinstance(outcome, act.ExitProgram | act.ProgramEnd | act.Fault):
            break
    return machine.ran


def echoes_of_the_simulator(text: str, seconds: float = 5.0) -> list[str]:
    """What the simulated controller echoes running `text` as T_0 in run mode (RCM=1: the vendor's file)."""
    received = bytearray()
    controller = SimulatedController()
    controller.attach(received.extend)
    controller.receive(bytes([ControlByte.FILE]))
    controller.receive(protocol.upload(Slot.run(0), "loop", text))
    controller.receive(bytes([ControlByte.IDLE, ControlByte.RUN]))
    for _ in range(round(seconds / 0.05)):
        controller.advance(0.05)
        if controller.mode is Mode.IDLE:
            break
    assert controller.mode is Mode.IDLE, "the program did not reach its EXIT"
    lines = bytes(received).decode("gbk").split("\r\n")
    return [line for line in lines if line.startswith("G")]


def test_the_lines_followed_are_the_lines_the_simulator_runs_in_its_order() -> None:
    truth = lines_run(LOOP_AND_CALL)
    echoes = echoes_of_the_simulator(LOOP_AND_CALL)
    assert echoes == [text for _, text in truth]  # the interpreter's order is the controller's
    follower = RunFollower(LOOP_AND_CALL)
    followed = [follower.follow(echo) for echo in echoes]
    assert followed == [line for line, _ in truth]
    # the flow really went through the places where the text alone cannot tell
    assert followed.count(4) == 3 and followed.count(8) == 1
    assert followed[-2:] == [9, 10]  # back from the second call to the line after it, not to line 5


def test_a_run_file_started_again_is_followed_from_its_first_line() -> None:
    follower = RunFollower("G08 ADD V1=V1+#1\nG08 PRINT V1\nG06 T=300\n")
    echoes = ["G08 ADD V1=V1+#1", "G08 PRINT V1", "G06 T=300"] * 2
    assert [follower.follow(e) for e in echoes] == [1, 2, 3] * 2


def test_an_interrupted_line_echoed_again_stays_where_it_is() -> None:
    follower = RunFollower("G06 T=300\nG00 J1=10\nG06 T=300\n")
    assert follower.follow("G06 T=300") == 1
    assert follower.follow("G00 J1=10") == 2
    assert follower.follow("G00 J1=10") == 2  # paused with 0 and continued: the move runs again


def test_an_echo_of_no_line_leaves_the_current_line() -> None:
    follower = RunFollower("G06 T=300\nG08 FLTAB=5\n")
    assert follower.follow("G06 T=300") == 1
    assert follower.follow("G08 FLTAB=5") == 2
    assert follower.follow("G00 J1=45") is None  # a line of T_5
    assert follower.line == 2


def test_echoes_match_whatever_the_case_and_the_blanks() -> None:
    follower = RunFollower("g08  add V1=V1+#1   // comment\n")
    assert follower.follow("G08 ADD V1=V1+#1") == 1
    assert echo_key("  G06   T=1 ") == echo_key("g06 t=1")
    assert follower.follow("") is None
