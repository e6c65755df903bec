"""The speed dock on the simulated controller: `P VE=` rate-limited while dragging, confirmed, presets."""

from __future__ import annotations

import itertools
import time
from collections.abc import Iterator

import pytest
from motion_fixtures import MotionStudio, enter_debug_mode, open_studio

from app.device.link import Traffic
from app.ui import settings as keys
from app.ui.speed_panel import SEND_INTERVAL_S, Confirmation, SendThrottle, SpeedPanel, SpeedValues


@pytest.fixture
def studio(qtbot, tmp_path) -> Iterator[MotionStudio]:
    bench = open_studio(tmp_path)
    yield bench
    bench.close()


def _panel(qtbot, studio: MotionStudio, debug: bool = True) -> SpeedPanel:
    panel = SpeedPanel(studio.context)
    qtbot.addWidget(panel)
    panel.show()
    if debug:
        enter_debug_mode(studio)
        qtbot.waitUntil(lambda: panel.controls["VE"].isEnabled(), timeout=5000)
        # entering debug mode reads VE AC DE back from the controller
        qtbot.waitUntil(
            lambda: all(c.state is Confirmation.CONFIRMED for c in panel.controls.values()), timeout=5000
        )
    return panel


def _sets(studio: MotionStudio, name: str) -> list[Traffic]:
    return [t for t in studio.traffic.out() if t.data.startswith(f"P {name}=".encode())]


def test_dragging_sends_at_most_ten_lines_a_second_then_the_final_value_and_a_query(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    control = panel.controls["VE"]
    slider = control.slider
    emitted: list[tuple[float, int, bool]] = []  # when the panel let each value go, on the GUI thread
    control.value_sent.connect(lambda _name, value, final: emitted.append((time.monotonic(), value, final)))
    slider.setSliderDown(True)
    started = time.monotonic()
    for value in range(5_000, 25_000, 50):
        slider.setValue(value)
        if value % 2_000 == 0:
            qtbot.wait(20)  # the drag pauses a little now and then: the event loop runs
    dragged = time.monotonic() - started
    slider.setValue(24_900)
    assert control.state is Confirmation.UNKNOWN
    assert control.confirmation.text() == "not confirmed"
    slider.setSliderDown(False)  # release
    qtbot.waitUntil(lambda: control.state is Confirmation.CONFIRMED, timeout=5000)
    sets = _sets(studio, "VE")
    during, final = sets[:-1], sets[-1]
    assert final.data == b"P VE=24900\r\n"
    assert 1 <= len(during) <= dragged / SEND_INTERVAL_S + 2
    # The count above is the rate limit as a drag sees it (without the limit all 400 values would go).
    # The gaps are the throttle's own, tested on its clock below: times taken here or by the link writer
    # are no evidence on a loaded machine, which can stall a thread for a second between the throttle's
    # clock read and anything that stamps its value (63 ms and 2 ms "gaps" seen).
    let_go = [(when, value) for when, value, final in emitted if not final]
    # ... and every value it let go reached the wire, in order, nothing else
    assert [t.data for t in during] == [f"P VE={value}\r\n".encode() for _, value in let_go]
    last_set = studio.traffic.lines().index("P VE=24900")
    assert "P=VE" in studio.traffic.lines()[last_set:]
    assert studio.controller.machine.settings.ve == 24_900
    assert panel.confirmed.ve == 24_900
    assert control.confirmation.text() == "✔ confirmed"


def test_the_throttle_lets_values_go_an_interval_apart_by_its_clock_and_never_loses_the_last(qtbot) -> None:
    now = [0.0]
    sent: list[tuple[float, int]] = []
    throttle = SendThrottle(lambda v: sent.append((now[0], v)), 0.1, clock=lambda: now[0])
    for step in range(40):  # a drag: a value every 10 ms, the event loop running now and then
        now[0] += 0.01
        throttle.offer(step)
        if step % 7 == 6:
            now[0] += 0.2  # by the time the event loop runs the timer, its deadline has passed
            qtbot.waitUntil(lambda: not throttle._timer.isActive(), timeout=2000)
    now[0] += 0.2
    qtbot.waitUntil(lambda: bool(sent) and sent[-1][1] == 39, timeout=2000)  # the drag's last value goes
    times = [t for t, _ in sent]
    assert all(b - a >= 0.1 for a, b in itertools.pairwise(times)), times
    assert 2 <= len(sent) < 40 and [v for _, v in sent] == sorted(v for _, v in sent)


def test_joint_speed_is_shown_for_the_fastest_joint(qtbot, studio) -> None:
    panel = _panel(qtbot, studio, debug=False)
    panel.controls["VE"].spin.setValue(32_000)
    # J1 has 320000 pulses per revolution (the fewest of the vendor's file): 32000 pulses/s = 36 °/s
    assert panel.controls["VE"].joint_speed.text() == "J1: 36.00 °/s"


def test_presets_are_sent_and_stored_in_the_settings(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    panel.presets.setCurrentIndex(panel.preset_index("slow"))
    panel.apply_preset.click()
    qtbot.waitUntil(
        lambda: all(c.state is Confirmation.CONFIRMED for c in panel.controls.values()), timeout=5000
    )
    lines = studio.traffic.lines()
    assert {"P VE=5000", "P AC=50000", "P DE=50000"} <= set(lines)
    assert panel.confirmed == SpeedValues(5_000, 50_000, 50_000)
    panel.controls["VE"].spin.setValue(7_000)
    panel.save_preset.click()
    stored = studio.context.settings.get(keys.SPEED_PRESETS)
    assert stored["slow"] == {"VE": 7_000, "AC": 50_000, "DE": 50_000}


def test_outside_debug_mode_the_controls_are_disabled(qtbot, studio) -> None:
    panel = _panel(qtbot, studio, debug=False)
    assert not panel.controls["VE"].isEnabled()
    assert not panel.apply_preset.isEnabled()
    panel.controls["VE"].commit()
    studio.round_trip()
    assert _sets(studio, "VE") == []


def test_a_value_sent_during_a_move_is_confirmed_once_the_move_has_ended(qtbot, studio) -> None:
    panel = _panel(qtbot, studio)
    control = panel.controls["DE"]
    studio.session.move_joints({1: 90})  # about 8 s at VE 10,000
    qtbot.waitUntil(lambda: studio.traffic.count("G00 J1=90.000") == 1, timeout=5000)
    studio.advance(1.0)
    assert not studio.controller.at_rest
    control.spin.setValue(50_000)
    control.commit()
    # The setting waits behind the move; its query is answered at once, with the value before it.
    qtbot.waitUntil(lambda: control.state is Confirmation.DIFFERENT, timeout=5000)
    assert panel.confirmed.de == 100_000 and studio.controller.machine.settings.de == 100_000
    studio.advance_until_at_rest()
    qtbot.waitUntil(lambda: control.state is Confirmation.CONFIRMED, timeout=5000)  # asked again
    assert panel.confirmed.de == 50_000 and studio.controller.machine.settings.de == 50_000
