"""Building a controller, its cable and (on the wall clock) its ticker from SimOptions."""

from __future__ import annotations

from dataclasses import dataclass

from app.device.simulator.cable import SimCable
from app.device.simulator.clock import Clock, ManualClock, WallClock
from app.device.simulator.controller import SimulatedController
from app.device.simulator.options import ClockKind, SimOptions
from app.device.simulator.store import FolderStore, MemoryStore, StateStore
from app.device.simulator.ticker import Ticker


def make_controller(options: SimOptions) -> SimulatedController:
    clock: Clock = ManualClock() if options.clock is ClockKind.MANUAL else WallClock()
    store: StateStore = FolderStore(options.state, clock.now) if options.state is not None else MemoryStore()
    return SimulatedController(store, clock, step_s=options.step_ms / 1000.0)


@dataclass(frozen=True, slots=True)
class Bench:
    """A controller with the cable a host talks through and, on the wall clock, the ticker that runs it."""

    controller: SimulatedController
    cable: SimCable
    ticker: Ticker | None


def make_bench(options: SimOptions) -> Bench:
    controller = make_controller(options)
    cable = SimCable(controller, options.line_rate, options.faults)
    ticker = None if controller.clock.is_manual else Ticker(controller)
    return Bench(controller, cable, ticker)
