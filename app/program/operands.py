"""Operands as the controller's instructions read them, and what an instruction compiles against.

Integer instructions follow C on a 32-bit controller (the vendor's examples translate C): values are
truncated toward zero to integers (a float register read by an integer instruction too), `DIV` truncates
toward zero, results wrap to 32 bits; a float that does not fit saturates, NaN reads 0. Floats are Python
floats."""

from __future__ import annotations

import math
from collections.abc import Callable, MutableMapping, MutableSequence
from dataclasses import dataclass

from app.program import actions as act
from app.program import instructions as ins
from app.program.actions import Outcome
from app.program.machine import REGISTER_COUNT, ProgramMachine

VALUE_LIMIT = 1e9  # a motion target or a time beyond this is no value a line can mean
INT_MIN, INT_MAX = -(2**31), 2**31 - 1
_INT_SPAN = 2**32

Run = Callable[[], Outcome | None]  # a compiled instruction: run it when the program reaches it


def wrap_int(value: int) -> int:
    """An integer result as a 32-bit register holds it."""
    if INT_MIN <= value <= INT_MAX:
        return value
    return (value - INT_MIN) % _INT_SPAN + INT_MIN


def to_int(value: int | float) -> int:
    """A register's value as an integer instruction reads it: truncated toward zero; a float beyond 32 bits
    saturates and NaN reads 0 (as an ARM float-to-int conversion does)."""
    if type(value) is int:
        return value  # type: ignore[return-value]
    if value != value:
        return 0
    if value >= INT_MAX:
        return INT_MAX
    if value <= INT_MIN:
        return INT_MIN
    return int(value)


def to_float(value: int | float) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def c_divide(a: int, b: int) -> int:
    """a / b truncated toward zero, as C divides integers (b not 0)."""
    q = abs(a) // abs(b)
    return wrap_int(q if (a < 0) == (b < 0) else -q)


def bounded(values: list[float]) -> bool:
    """Every value one a line can mean (see VALUE_LIMIT)."""
    return all(-VALUE_LIMIT < v < VALUE_LIMIT for v in values)


class BadLine(Exception):
    """Found while compiling an instruction: it cannot run as written (`ERR <line>` when reached)."""


@dataclass(frozen=True, slots=True)
class Operands:
    """What an instruction compiles against: the machine, its registers and memory words, and `fault`,
    which makes the fault of the instruction that runs. The readers check an operand once, at compile
    time (`BadLine`), and return a function that reads its value when the instruction runs."""

    machine: ProgramMachine
    registers: MutableSequence[int | float]
    memory: MutableMapping[int, int | float]
    fault: Callable[[str], act.Fault]

    def register(self, register: ins.Register) -> int:
        if not 0 <= register.index < REGISTER_COUNT:
            raise BadLine(f"register V{register.index} does not exist (V0–V511)")
        return register.index

    def int_value(self, value: ins.Value) -> Callable[[], int]:
        regs = self.registers
        if isinstance(value, ins.Register):
            index = self.register(value)

            def read() -> int:
                v = regs[index]
                return v if type(v) is int else to_int(v)  # type: ignore[return-value]

            return read
        constant = wrap_int(value.value) if isinstance(value.value, int) else to_int(value.value)
        return lambda: constant

    def float_value(self, value: ins.Value | ins.Memory) -> Callable[[], float]:
        regs = self.registers
        if isinstance(value, ins.Register):
            index = self.register(value)
            return lambda: to_float(regs[index])
        if isinstance(value, ins.Memory):
            memory, address = self.memory, value.address
            return lambda: to_float(memory.get(address, 0))
        constant = to_float(value.value)
        return lambda: constant

    def raw_value(self, value: ins.Value) -> Callable[[], int | float]:
        """A value as it is (an int or a float), for memory words."""
        regs = self.registers
        if isinstance(value, ins.Register):
            index = self.register(value)
            return lambda: regs[index]
        constant = wrap_int(value.value) if isinstance(value.value, int) else value.value
        return lambda: constant
