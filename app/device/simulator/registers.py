"""The controller's registers V0–V511 and its input and output ports (protocol.md section 6)."""

from __future__ import annotations

from app.robot.params.model import RobotParameters

REGISTER_COUNT = 512
INPUTS = 16
OUTPUTS = 16
HOME_SENSORS = 6
LIMIT_SWITCHES = 6
DRIVE_ALARMS = 4

V_SMOOTHING = 141  # G41 / G06 DEGREE smoothing (from _prmVLIM)
V_PULSE_THRESHOLD = 142  # _prmTPUL
V_INPUT_CANCEL = 186
V_SENSOR_LIMITS_OFF = 187  # 0: limit switches and drive alarms active
V_SOFT_LIMITS_OFF = 188  # 0: soft limits active
V_CAPTURE_OFF = 189
V_HOME_FIRST = 192
V_LIMIT_SWITCH_FIRST = 198
V_DRIVE_ALARM_FIRST = 204
V_CAPTURE_ENABLE_FIRST = 256  # V256–V271: capture of i00–i15 on
V_CAPTURE_MS_FIRST = 288  # V288–V303: how long i00–i15 were held, ms
HOME_WINDOW_DEG = 0.5  # a HOME sensor reads low this close to its position


class Registers:
    """Values of V0–V511 (integers or floats, as the program language treats them). `values` is the one
    list for the whole life of the controller (the program interpreter keeps it): reset fills it in place."""

    def __init__(self) -> None:
        self._values: list[float | int] = [0] * REGISTER_COUNT

    @property
    def values(self) -> list[float | int]:
        return self._values

    def __getitem__(self, index: int) -> float | int:
        return self._values[index]

    def __setitem__(self, index: int, value: float | int) -> None:
        self._values[index] = value

    def reset(self, params: RobotParameters) -> None:
        """The values at power-on: zero, apart from the switches the parameter file sets."""
        self._values[:] = [0] * REGISTER_COUNT
        self.apply_parameters(params)
        self._values[V_INPUT_CANCEL] = 0
        self._values[V_CAPTURE_OFF] = 1

    def apply_parameters(self, params: RobotParameters) -> None:
        self._values[V_SMOOTHING] = params.prm_vlim
        self._values[V_PULSE_THRESHOLD] = params.prm_tpul
        self._values[V_SENSOR_LIMITS_OFF] = 0 if params.sensor_limits_enforced else 1
        self._values[V_SOFT_LIMITS_OFF] = 0 if params.soft_limits_enforced else 1

    @property
    def soft_limits_active(self) -> bool:
        return self._values[V_SOFT_LIMITS_OFF] == 0

    @property
    def capture_active(self) -> bool:
        return self._values[V_CAPTURE_OFF] == 0


class IoPins:
    """Levels of the input pins (i00–i15, limit switches, drive alarms) and the outputs O00–O15, and
    where the HOME sensors sit. True is a high level: an input left open reads high, its lamp dark; a
    switch or sensor that closes pulls it low and lights it, so the registers read 0 for a lit input
    (protocol.md section 6)."""

    def __init__(self) -> None:
        self.inputs = [True] * INPUTS
        self.limit_switches = [True] * LIMIT_SWITCHES
        self.drive_alarms = [True] * DRIVE_ALARMS
        self.outputs = [False] * OUTPUTS
        # degrees of joint 1…6 where its HOME sensor reads low (within HOME_WINDOW_DEG); None: no sensor
        self.home_positions: list[float | None] = [None] * HOME_SENSORS

    def reset_outputs(self) -> None:
        self.outputs = [False] * OUTPUTS

    def clear_drive_alarms(self) -> None:
        self.drive_alarms = [True] * DRIVE_ALARMS

    def home_level(self, joint: int, angle_deg: float) -> bool:
        """HOME sensor HM(joint−1) at `angle_deg` of joint 1…6: low (False) within HOME_WINDOW_DEG of its
        position, high elsewhere."""
        at = self.home_positions[joint - 1]
        return at is None or abs(angle_deg - at) > HOME_WINDOW_DEG
