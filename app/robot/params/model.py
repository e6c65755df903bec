"""The keys of Parameter.ini and the typed, immutable view of their values that the rest of the app reads."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum

from app.robot.params.value_text import parse_number

JOINTS = 6


class KeyKind(Enum):
    REAL = "real"
    INTEGER = "integer"
    DIRECTION = "direction"  # -1 or 1
    FLAG = "flag"  # 0 or 1


@dataclass(frozen=True, slots=True)
class KeySpec:
    """A key the vendor lists, with its section, kind and allowed range (inclusive; None: open)."""

    key: str
    section: str
    kind: KeyKind
    minimum: float | None = None
    maximum: float | None = None
    unit: str = ""


def _specs() -> tuple[KeySpec, ...]:
    specs: list[KeySpec] = []
    for name in ("_h0", "_d1", "_h2", "_d3", "_h4", "_h5", "_d6"):
        specs.append(KeySpec(name, "DH_PARAMETER", KeyKind.REAL, 0.0, None, "mm"))
    specs += [KeySpec(f"_dir{j}", "MOTOR_DIR", KeyKind.DIRECTION) for j in range(1, JOINTS + 1)]
    specs += [KeySpec(f"_j{j}pul", "JOINT_PUL", KeyKind.INTEGER, 1, None, "pulses/rev") for j in range(1, 7)]
    specs += [
        KeySpec("_ac", "VELOCITY", KeyKind.REAL, None, None, "pulses/s²"),
        KeySpec("_de", "VELOCITY", KeyKind.REAL, None, None, "pulses/s²"),
        KeySpec("_vpp", "VELOCITY", KeyKind.REAL, None, None, "pulses/s"),
        KeySpec("_vp", "VELOCITY", KeyKind.REAL, 1, 100, "%"),
        KeySpec("_pve", "MODE", KeyKind.REAL),
        KeySpec("_getCodeMode", "MODE", KeyKind.FLAG),
        KeySpec("_runCodeMode", "MODE", KeyKind.FLAG),
        KeySpec("_prmTPUL", "MODE", KeyKind.INTEGER, 4, 400),
        KeySpec("_prmVLIM", "MODE", KeyKind.REAL, 0, None),
    ]
    specs += [KeySpec(f"_rePosJ{j}", "REPOS", KeyKind.REAL, None, None, "°") for j in range(1, JOINTS + 1)]
    specs += [KeySpec(k, "IRQ", KeyKind.FLAG) for k in ("_iIRQ", "_sIRQ", "_flagSoftRst", "_brkMotorEn")]
    for j in range(JOINTS):
        specs.append(KeySpec(f"_sLp{j}", "LIMIT", KeyKind.REAL, None, None, "°"))
        specs.append(KeySpec(f"_sLn{j}", "LIMIT", KeyKind.REAL, None, None, "°"))
    return tuple(specs)


LISTED_KEYS: tuple[KeySpec, ...] = _specs()
SPEC_BY_KEY: Mapping[str, KeySpec] = {s.key: s for s in LISTED_KEYS}


class ParameterError(ValueError):
    """A listed key is missing or its value cannot be read as its kind."""

    def __init__(self, key: str, reason: str) -> None:
        super().__init__(f"{key}: {reason}")
        self.key = key
        self.reason = reason


@dataclass(frozen=True, slots=True)
class DH:
    """Lengths of the kinematic model (protocol.md section 8), mm."""

    h0: float
    d1: float
    h2: float
    d3: float
    h4: float
    h5: float
    d6: float


@dataclass(frozen=True, slots=True)
class JointLimit:
    negative: float
    positive: float

    def contains(self, angle: float, tolerance: float = 1e-9) -> bool:
        return self.negative - tolerance <= angle <= self.positive + tolerance

    def clamp(self, angle: float) -> float:
        return min(max(angle, self.negative), self.positive)


@dataclass(frozen=True, slots=True)
class RobotParameters:
    """Typed values of a parameter file. Joint tuples are indexed 0…5 for J1…J6."""

    dh: DH
    directions: tuple[int, ...]
    pulses_per_rev: tuple[int, ...]
    ac: float
    de: float
    vpp: float
    vp: float
    pve: float
    get_code_mode: int
    run_code_mode: int
    prm_tpul: int
    prm_vlim: float
    power_on_angles: tuple[float, ...]
    iirq: int
    sirq: int
    flag_soft_rst: int
    brk_motor_en: int
    limits: tuple[JointLimit, ...]
    extra: Mapping[str, str] = field(default_factory=dict)

    # --- derived values -------------------------------------------------------------------------
    @property
    def ve(self) -> float:
        """Running speed in pulses/s: VE = VPP·VP/100."""
        return self.vpp * self.vp / 100.0

    def degrees_per_pulse(self, joint: int) -> float:
        """Joint 1…6."""
        return 360.0 / self.pulses_per_rev[joint - 1]

    def pulses_to_degrees(self, joint: int, pulses: float) -> float:
        return pulses * 360.0 / self.pulses_per_rev[joint - 1]

    def degrees_to_pulses(self, joint: int, degrees: float) -> int:
        return round(degrees * self.pulses_per_rev[joint - 1] / 360.0)

    def limit(self, joint: int) -> JointLimit:
        return self.limits[joint - 1]

    @property
    def soft_limits_enforced(self) -> bool:
        """`_sIRQ=0` switches soft limits on (it sets V188 to 0)."""
        return self.sirq == 0

    @property
    def sensor_limits_enforced(self) -> bool:
        """`_iIRQ=0` switches limit switches and drive alarms on (V187)."""
        return self.iirq == 0

    @property
    def soft_reset_enabled(self) -> bool:
        return self.flag_soft_rst == 1

    @property
    def brake_enabled(self) -> bool:
        return self.brk_motor_en == 1

    # --- construction ---------------------------------------------------------------------------
    @classmethod
    def from_values(
        cls, values: Mapping[str, str], base: RobotParameters | None = None
    ) -> RobotParameters:
        """Build from raw `key -> value text`. Without `base`, a missing or unreadable listed key raises
        ParameterError; with `base`, such a key keeps the base's value (as a controller keeps its old
        setting when a new file lacks one)."""

        def number(key: str) -> float:
            raw = values.get(key)
            if raw is None:
                if base is not None:
                    return float(base._raw(key))
                raise ParameterError(key, "missing")
            value = parse_number(raw)
            if value is None:
                if base is not None:
                    return float(base._raw(key))
                raise ParameterError(key, f"not a number: {raw!r}")
            return value

        def integer(key: str) -> int:
            v = number(key)
            if v != int(v):
                if base is not None:
                    return int(base._raw(key))
                raise ParameterError(key, f"not a whole number: {values.get(key)!r}")
            return int(v)

        j = range(1, JOINTS + 1)
        listed = set(SPEC_BY_KEY)
        return cls(
            dh=DH(*(number(k) for k in ("_h0", "_d1", "_h2", "_d3", "_h4", "_h5", "_d6"))),
            directions=tuple(integer(f"_dir{i}") for i in j),
            pulses_per_rev=tuple(integer(f"_j{i}pul") for i in j),
            ac=number("_ac"),
            de=number("_de"),
            vpp=number("_vpp"),
            vp=number("_vp"),
            pve=number("_pve"),
            get_code_mode=integer("_getCodeMode"),
            run_code_mode=integer("_runCodeMode"),
            prm_tpul=integer("_prmTPUL"),
            prm_vlim=number("_prmVLIM"),
            power_on_angles=tuple(number(f"_rePosJ{i}") for i in j),
            iirq=integer("_iIRQ"),
            sirq=integer("_sIRQ"),
            flag_soft_rst=integer("_flagSoftRst"),
            brk_motor_en=integer("_brkMotorEn"),
            limits=tuple(JointLimit(number(f"_sLn{i}"), number(f"_sLp{i}")) for i in range(JOINTS)),
            extra={k: v for k, v in values.items() if k not in listed},
        )

    def values(self) -> dict[str, str]:
        """Every key with the value in force, as text `from_values` reads back (the inverse of it)."""
        out = {spec.key: repr(self._raw(spec.key)) for spec in LISTED_KEYS}
        out.update(self.extra)
        return out

    def _raw(self, key: str) -> float:
        """The value of a listed key as a number (used when a new file leaves a key unreadable)."""
        table: dict[str, float] = {
            "_h0": self.dh.h0, "_d1": self.dh.d1, "_h2": self.dh.h2, "_d3": self.dh.d3,
            "_h4": self.dh.h4, "_h5": self.dh.h5, "_d6": self.dh.d6,
            "_ac": self.ac, "_de": self.de, "_vpp": self.vpp, "_vp": self.vp, "_pve": self.pve,
            "_getCodeMode": self.get_code_mode, "_runCodeMode": self.run_code_mode,
            "_prmTPUL": self.prm_tpul, "_prmVLIM": self.prm_vlim,
            "_iIRQ": self.iirq, "_sIRQ": self.sirq, "_flagSoftRst": self.flag_soft_rst,
            "_brkMotorEn": self.brk_motor_en,
        }  # fmt: skip
        for i in range(JOINTS):
            table[f"_dir{i + 1}"] = self.directions[i]
            table[f"_j{i + 1}pul"] = self.pulses_per_rev[i]
            table[f"_rePosJ{i + 1}"] = self.power_on_angles[i]
            table[f"_sLn{i}"] = self.limits[i].negative
            table[f"_sLp{i}"] = self.limits[i].positive
        return table[key]
