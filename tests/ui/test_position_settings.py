"""The position polling's rate and its use in running programs come from the settings."""

from __future__ import annotations

from studio_fixtures import studio_settings

from app.ui import settings as keys
from app.ui.application import session_options


def test_the_defaults_poll_at_ten_hertz_and_not_into_programs(tmp_path) -> None:
    options = session_options(studio_settings(tmp_path))
    assert options.position_hz == 10.0
    assert options.poll_positions_in_programs is False


def test_a_rate_and_the_program_polling_set_by_the_technician_are_used(tmp_path) -> None:
    settings = studio_settings(tmp_path)
    settings.set(keys.POSITION_POLL_HZ, 20.0)
    settings.set(keys.POSITIONS_IN_PROGRAMS, True)
    options = session_options(settings)
    assert (options.position_hz, options.poll_positions_in_programs) == (20.0, True)


def test_a_rate_out_of_range_is_brought_into_it(tmp_path) -> None:
    settings = studio_settings(tmp_path)
    for written, used in ((0.0, 1.0), (500.0, 50.0), (float("nan"), 10.0), (-3, 1.0)):
        settings.set(keys.POSITION_POLL_HZ, written)
        assert session_options(settings).position_hz == used
