"""How a simulated controller is set up: state folder, clock, line rate and injected faults.

Read from a `sim://?…` URL query, or given by the command line."""

from __future__ import annotations

import urllib.parse
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path


class ClockKind(Enum):
    WALL = "wall"
    MANUAL = "manual"


@dataclass(frozen=True, slots=True)
class FaultPlan:
    """What the cable does wrong: each byte (either way) is dropped with probability `drop` or has one bit
    flipped with probability `corrupt`, arrives `latency` s late; after `disconnect_after` bytes (both
    ways counted) the cable is pulled. `seed` makes it repeatable."""

    drop: float = 0.0
    corrupt: float = 0.0
    latency: float = 0.0
    disconnect_after: int | None = None
    seed: int | None = None


@dataclass(frozen=True, slots=True)
class SimOptions:
    state: Path | None = None  # None: everything in memory
    clock: ClockKind = ClockKind.WALL
    line_rate: bool = False  # 11,520 bytes/s both ways
    faults: FaultPlan = field(default_factory=FaultPlan)
    step_ms: float = 1.0


@dataclass(frozen=True, slots=True)
class OptionProblem:
    """Why a `sim://` URL was not understood: an unknown option or an unreadable value."""

    message: str


URL_HELP = (
    "sim://[?state=DIR&clock=wall|manual&line_rate=0|1&drop=P&corrupt=P&latency=S"
    "&disconnect_after=N&seed=N&step_ms=MS]"
)


def _flag(value: str) -> bool:
    if value.lower() in ("1", "true", "yes", "on"):
        return True
    if value.lower() in ("0", "false", "no", "off"):
        return False
    raise ValueError(f"not 0 or 1: {value!r}")


def _probability(value: str) -> float:
    p = float(value)
    if not 0.0 <= p <= 1.0:
        raise ValueError(f"not a probability: {value!r}")
    return p


def _non_negative(value: str) -> float:
    v = float(value)
    if v < 0:
        raise ValueError(f"negative: {value!r}")
    return v


def parse_url(url: str) -> SimOptions | OptionProblem:
    """`sim://?state=/path&clock=manual&line_rate=1&drop=0.01&corrupt=0.001&latency=0.02&
    disconnect_after=500&seed=1`; an OptionProblem naming the option at fault."""
    parts = urllib.parse.urlsplit(url)
    if parts.scheme.lower() != "sim":
        return OptionProblem(f"not a sim:// URL: {url!r}")
    values: dict[str, str] = {}
    for key, items in urllib.parse.parse_qs(parts.query, keep_blank_values=True).items():
        values[key.lower()] = items[-1]
    known = {"state", "clock", "line_rate", "drop", "corrupt", "latency", "disconnect_after", "seed"}
    known.add("step_ms")
    unknown = sorted(set(values) - known)
    if unknown:
        return OptionProblem(f"unknown option {unknown[0]!r} in {url!r}; expected {URL_HELP}")
    try:
        state = Path(values["state"]) if values.get("state") else None
        clock = ClockKind(values.get("clock", "wall").lower())
        line_rate = _flag(values.get("line_rate", "0"))
        disconnect = values.get("disconnect_after")
        faults = FaultPlan(
            drop=_probability(values.get("drop", "0")),
            corrupt=_probability(values.get("corrupt", "0")),
            latency=_non_negative(values.get("latency", "0")),
            disconnect_after=int(disconnect) if disconnect else None,
            seed=int(values["seed"]) if values.get("seed") else None,
        )
        step_ms = _non_negative(values.get("step_ms", "1"))
    except ValueError as exc:
        return OptionProblem(f"{exc} in {url!r}; expected {URL_HELP}")
    if step_ms <= 0:
        return OptionProblem(f"step_ms must be above 0 in {url!r}")
    return SimOptions(state, clock, line_rate, faults, step_ms)
