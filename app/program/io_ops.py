"""The input, output and setting instructions compiled to run: G06 waits, ports and SCAN, G07 settings and
joint calibration, G09's serial and encoder lines."""

from __future__ import annotations

import math

from app.program import actions as act
from app.program import instructions as ins
from app.program.actions import Outcome
from app.program.machine import PORTS_IN, PORTS_OUT, V_CLOCK, V_INPUTS, V_OUTPUTS, V_SENSORS
from app.program.operands import VALUE_LIMIT, BadLine, Operands, Run


class IoInstructions:
    """Compiles the instructions that wait, read and set ports, change settings and talk to COM2 and
    the encoder."""

    def __init__(self, operands: Operands) -> None:
        self._o = operands

    # --- G06 -----------------------------------------------------------------------------------
    def wait(self, node: ins.Wait) -> Run:
        get, fault = self._o.float_value(node.duration), self._o.fault

        def run() -> Outcome:
            ms = get()
            if not 0.0 <= ms < VALUE_LIMIT:
                return fault("a wait of a negative or endless time")
            return act.WaitTime(ms / 1000.0)

        return run

    def wait_input(self, node: ins.WaitInput) -> Run:
        if not 0 <= node.port.number < PORTS_IN:
            raise BadLine(f"input port P{node.port.number} does not exist (P0–P31)")
        wait = act.WaitForInput(node.port.number, node.port.level == 1)
        return lambda: wait

    def set_output(self, node: ins.SetOutput) -> Run:
        if not 0 <= node.port.number < PORTS_OUT:
            raise BadLine(f"output port P{node.port.number} does not exist (P0–P15)")
        m, port, high = self._o.machine, node.port.number, node.port.level == 1
        return lambda: m.set_output(port, high)

    def scan(self, node: ins.Scan) -> Run:
        m, regs = self._o.machine, self._o.registers
        if node.source is ins.ScanSource.INPUTS:

            def scan_inputs() -> None:
                levels = m.input_levels()
                for i in range(16):
                    regs[V_INPUTS + i] = 1 if levels[i] else 0
                for i in range(16, PORTS_IN):
                    regs[V_SENSORS + i - 16] = 1 if levels[i] else 0

            return scan_inputs
        if node.source is ins.ScanSource.OUTPUTS:

            def scan_outputs() -> None:
                for i, level in enumerate(m.output_levels()[:PORTS_OUT]):
                    regs[V_OUTPUTS + i] = 1 if level else 0

            return scan_outputs

        def scan_clock() -> None:
            for i, value in enumerate(m.clock_values()):
                regs[V_CLOCK + i] = value

        return scan_clock

    # --- G07 -----------------------------------------------------------------------------------
    def setting(self, node: ins.Setting) -> Run:
        get, m, name, fault = self._o.float_value(node.value), self._o.machine, node.name, self._o.fault

        def run() -> Outcome | None:
            value = get()
            if not math.isfinite(value) or not m.apply_setting(name, value):
                return fault(f"{name.value} out of range")
            return None

        return run

    def calibrate(self, node: ins.CalibrateJoint) -> Run:
        get, m, joint, fault = self._o.float_value(node.value), self._o.machine, node.joint, self._o.fault

        def run() -> Outcome | None:
            value = get()
            if not -VALUE_LIMIT < value < VALUE_LIMIT or not m.calibrate_joint(joint, value):
                return fault("a calibration value out of range")
            return None

        return run

    # --- G09 -----------------------------------------------------------------------------------
    def copyright(self, node: ins.Copyright) -> Run:
        return self._o.machine.copyright  # type: ignore[return-value]

    def send_text(self, node: ins.SendText) -> Run:
        m, text = self._o.machine, node.text
        return lambda: m.send_com2(text)

    def send_byte(self, node: ins.SendByte) -> Run:
        m, value = self._o.machine, node.value
        return lambda: m.send_com2(value)

    def encoder(self, node: ins.EncoderCommand) -> Run:
        m, text = self._o.machine, node.text
        return lambda: m.encoder_command(text)
