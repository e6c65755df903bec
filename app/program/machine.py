"""What the interpreter needs of a machine: registers, memory words, ports, time, files, output, settings.

Anything that takes time (motion, waits) is not here: `Interpreter.step` returns it as an action for the
machine to carry out. The simulated controller and the dry run each implement this."""

from __future__ import annotations

from collections.abc import MutableMapping, MutableSequence, Sequence
from typing import Protocol

from app.program.instructions import SettingName
from app.program.parsed import Program

REGISTER_COUNT = 512  # V0–V511
PORTS_IN = 32  # P0–P15 inputs, P16–P21 HOME sensors, P22–P27 limit switches, P28–P31 drive alarms
PORTS_OUT = 16  # O00–O15
V_INPUTS = 144  # V144–V159: i00–i15 after SCAN=I
V_SENSORS = 192  # V192–V207: HM0–HM5, LP0–LP5, ALM0–ALM3 after SCAN=I
V_OUTPUTS = 160  # V160–V175 after SCAN=O
V_CLOCK = 176  # V176–V179 after SCAN=RTC


class ProgramMachine(Protocol):
    @property
    def registers(self) -> MutableSequence[int | float]:
        """V0–V511. The interpreter keeps this object for its whole life: it must stay the same list."""
        ...

    @property
    def memory(self) -> MutableMapping[int, int | float]:
        """G30 memory words by U address; a word never written reads 0."""
        ...

    def echo(self, text: str) -> None:
        """A program line is about to run (trimmed, without its comment): shown where RCM=1."""
        ...

    def print_value(self, register: int, value: int | float, floating: bool) -> None:
        """`PRINT V1` (value an int) / `PRINTF V1` (a float)."""
        ...

    def report_memory(self, address: int, value: int | float) -> None:
        """`G30 EQ03 ASK=U…`."""
        ...

    def copyright(self) -> None:
        """`G09 COPYRIGHT`: name the firmware."""
        ...

    def send_com2(self, data: str | int) -> None:
        """`G09 COM2=text` (a str) or `G09 COM2 10H` (the byte, an int)."""
        ...

    def encoder_command(self, text: str) -> None:
        """`G09 ENC…`."""
        ...

    def set_output(self, port: int, high: bool) -> None: ...

    def input_levels(self) -> Sequence[bool]:
        """Levels of P0–P31 (True: high); PORTS_IN of them."""
        ...

    def output_levels(self) -> Sequence[bool]:
        """Levels of O00–O15."""
        ...

    def clock_values(self) -> tuple[int, int, int, int]:
        """What `SCAN=RTC` stores in V176–V179."""
        ...

    def apply_setting(self, name: SettingName, value: float) -> bool:
        """`G07 NAME=value`; False where the value is out of range (nothing changes)."""
        ...

    def calibrate_joint(self, joint: int, value: float) -> bool:
        """`G07 P J#=n`; False where the value is not acceptable."""
        ...

    def run_file(self, slot: int) -> Program | None:
        """The program in run file T_slot for `FLTAB`; None where the slot holds none. Return the same
        object while the slot is unchanged: the interpreter keeps what it compiled per object."""
        ...
