"""The device panel's rules: what is offered in which situation, and why not otherwise."""

from __future__ import annotations

import pytest

from app.device.events import SessionState
from app.device.messages import Mode
from app.ui.mode_rules import (
    PanelSituation,
    Unavailable,
    debug_command,
    emergency_stop,
    mode_switch,
    pause_or_continue,
)

ONLINE = SessionState.ONLINE


def test_modes_need_a_link_that_answers() -> None:
    for state in (SessionState.DISCONNECTED, SessionState.LOST, SessionState.CONNECTING):
        assert mode_switch(PanelSituation(state, None, False), Mode.DEBUG) is Unavailable.NOT_CONNECTED
    assert (
        mode_switch(PanelSituation(SessionState.NOT_RESPONDING, Mode.IDLE, False), Mode.DEBUG)
        is Unavailable.NOT_RESPONDING
    )
    assert mode_switch(PanelSituation(ONLINE, None, False), Mode.DEBUG) is Unavailable.MODE_UNKNOWN


@pytest.mark.parametrize("current", [Mode.IDLE, Mode.RUN, Mode.HOMING, Mode.DEBUG, Mode.FILE])
def test_any_other_mode_is_offered_the_session_runs_the_sequence(current: Mode) -> None:
    for target in Mode:
        reason = mode_switch(PanelSituation(ONLINE, current, False), target)
        assert reason is (Unavailable.ALREADY if target is current else None)


def test_nothing_during_reset_or_while_busy() -> None:
    assert all(mode_switch(PanelSituation(ONLINE, Mode.RESET, False), m) is Unavailable.RESETTING
               for m in Mode if m is not Mode.RESET)
    assert mode_switch(PanelSituation(ONLINE, Mode.IDLE, True), Mode.RUN) is Unavailable.BUSY


def test_debug_commands_only_in_debug_mode() -> None:
    assert debug_command(PanelSituation(ONLINE, Mode.DEBUG, False)) is None
    assert debug_command(PanelSituation(ONLINE, Mode.IDLE, False)) is Unavailable.NEEDS_DEBUG


def test_pause_only_in_run_or_homing_even_while_busy() -> None:
    assert pause_or_continue(PanelSituation(ONLINE, Mode.RUN, True)) is None
    assert pause_or_continue(PanelSituation(ONLINE, Mode.HOMING, False)) is None
    assert pause_or_continue(PanelSituation(ONLINE, Mode.DEBUG, False)) is Unavailable.NEEDS_RUN_OR_HOMING


def test_emergency_stop_whenever_the_port_is_open() -> None:
    for state in SessionState:
        for mode in (None, *Mode):
            for busy in (False, True):
                reason = emergency_stop(PanelSituation(state, mode, busy))
                assert (reason is None) == state.is_open
