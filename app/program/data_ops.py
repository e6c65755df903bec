"""The data instructions compiled to run: G08 MOV … SQRTF, INT, FLOAT, PRINT, and G30's memory words."""

from __future__ import annotations

import math
import operator
from collections.abc import Callable
from typing import Any

from app.program import instructions as ins
from app.program.actions import Outcome
from app.program.operands import INT_MAX, INT_MIN, Operands, Run, c_divide, to_float, to_int, wrap_int


class DataInstructions:
    """Compiles the instructions that compute, convert, print and store values (see operands.py for
    their integer semantics)."""

    def __init__(self, operands: Operands) -> None:
        self._o = operands

    # --- G08 -----------------------------------------------------------------------------------
    def move(self, node: ins.Move) -> Run:
        o = self._o
        regs, dest = o.registers, o.register(node.dest)
        get = o.float_value(node.source) if node.floating else o.int_value(node.source)

        def run() -> None:
            regs[dest] = get()

        return run

    def print_register(self, node: ins.Print) -> Run:
        o = self._o
        regs, index, m, floating = o.registers, o.register(node.register), o.machine, node.floating

        def run() -> None:
            v = regs[index]
            m.print_value(index, to_float(v) if floating else to_int(v), floating)

        return run

    def convert(self, node: ins.Convert) -> Run:
        o = self._o
        regs, index = o.registers, o.register(node.register)
        convert: Callable[[int | float], int | float] = to_float if node.to_float else to_int

        def run() -> None:
            regs[index] = convert(regs[index])

        return run

    def arithmetic(self, node: ins.Arithmetic) -> Run:
        o = self._o
        regs, dest, fault = o.registers, o.register(node.dest), o.fault
        op, floating = node.op, node.floating
        value = o.float_value if floating else o.int_value
        left, right = value(node.left), value(node.right)
        if op is ins.ArithmeticOp.DIVIDE:
            divide: Callable[[Any, Any], int | float] = operator.truediv if floating else c_divide

            def div() -> Outcome | None:
                b = right()
                if b == 0:
                    return fault("division by zero")
                regs[dest] = divide(left(), b)
                return None

            return div
        if floating:
            f_apply = {ins.ArithmeticOp.ADD: operator.add, ins.ArithmeticOp.SUBTRACT: operator.sub,
                       ins.ArithmeticOp.MULTIPLY: operator.mul}[op]  # fmt: skip

            def float_op() -> None:
                regs[dest] = f_apply(left(), right())

            return float_op
        if op is ins.ArithmeticOp.ADD:

            def add() -> None:
                r = left() + right()
                regs[dest] = r if INT_MIN <= r <= INT_MAX else wrap_int(r)

            return add
        i_apply = operator.sub if op is ins.ArithmeticOp.SUBTRACT else operator.mul

        def int_op() -> None:
            regs[dest] = wrap_int(i_apply(left(), right()))

        return int_op

    def square_root(self, node: ins.SquareRoot) -> Run:
        o = self._o
        regs, dest, fault = o.registers, o.register(node.dest), o.fault
        get = o.float_value(node.source) if node.floating else o.int_value(node.source)
        root: Callable[[Any], int | float] = math.sqrt if node.floating else math.isqrt

        def run() -> Outcome | None:
            x = get()
            if x < 0:
                return fault("square root of a negative number")
            regs[dest] = root(x)
            return None

        return run

    # --- G30 memory words ----------------------------------------------------------------------
    def memory_write(self, node: ins.MemoryWrite) -> Run:
        memory, address, get = self._o.memory, node.address.address, self._o.raw_value(node.value)

        def run() -> None:
            memory[address] = get()

        return run

    def memory_query(self, node: ins.MemoryQuery) -> Run:
        memory, address, m = self._o.memory, node.address.address, self._o.machine
        return lambda: m.report_memory(address, memory.get(address, 0))

    def memory_to_register(self, node: ins.MemoryToRegister) -> Run:
        memory, address = self._o.memory, node.address.address
        regs, index = self._o.registers, self._o.register(node.register)

        def run() -> None:
            regs[index] = memory.get(address, 0)

        return run

    def register_to_memory(self, node: ins.RegisterToMemory) -> Run:
        memory, address = self._o.memory, node.address.address
        regs, index = self._o.registers, self._o.register(node.register)

        def run() -> None:
            memory[address] = regs[index]

        return run
