"""Input capture (protocol.md section 6): with V189=0 and V256+i=1, V288+i counts the milliseconds input
i00…i15 is held (reads low, its lamp lit); the program reads and clears it."""

from __future__ import annotations

from collections.abc import Sequence

from app.device.simulator.registers import INPUTS, V_CAPTURE_ENABLE_FIRST, V_CAPTURE_MS_FIRST, Registers


class InputCapture:
    def __init__(self) -> None:
        self._carry = [0.0] * INPUTS  # the part of a millisecond not yet counted

    def step(self, dt: float, registers: Registers, inputs: Sequence[bool]) -> None:
        if not registers.capture_active:
            return
        values = registers.values
        for i in range(INPUTS):
            if inputs[i] or values[V_CAPTURE_ENABLE_FIRST + i] != 1:
                continue
            held = self._carry[i] + dt * 1000.0
            whole = int(held)
            self._carry[i] = held - whole
            if whole:
                total = values[V_CAPTURE_MS_FIRST + i]
                values[V_CAPTURE_MS_FIRST + i] = (total if isinstance(total, int) else int(total)) + whole
