"""A joint's limit bar: the span between the soft limits, the power-on marker, red where they contradict."""

from __future__ import annotations

import math

import pytest
from PySide6.QtGui import QColor, QPalette

from app.widgets.limit_bar import HEIGHT, LimitBar, scale_reach

ACCENT = QColor("#ff00c8")


@pytest.fixture
def bar(qtbot) -> LimitBar:
    widget = LimitBar()
    palette = widget.palette()
    palette.setColor(QPalette.ColorRole.Accent, ACCENT)
    widget.setPalette(palette)
    qtbot.addWidget(widget)
    widget.resize(240, HEIGHT)
    return widget


def columns_of(widget: LimitBar, colour: QColor) -> list[int]:
    """The x of every column holding a pixel of exactly that colour."""
    image = widget.grab().toImage()
    return [
        x
        for x in range(image.width())
        if any(image.pixelColor(x, y).rgb() == colour.rgb() for y in range(image.height()))
    ]


@pytest.mark.parametrize(
    ("values", "problem"),
    [
        ((-175.0, 175.0, 0.0), False),
        ((-180.0, 30.0, -90.0), False),
        ((-90.0, 90.0, 90.0), False),  # on the limit is inside
        ((90.0, -90.0, 0.0), True),  # limits swapped
        ((10.0, 10.0, 10.0), True),  # no span at all
        ((-90.0, 90.0, 120.0), True),  # power-on past the positive limit
        ((-90.0, 90.0, -90.5), True),  # and past the negative one
        ((None, 90.0, 120.0), True),  # one limit unreadable, the other still broken
        ((None, None, 500.0), False),  # nothing to compare with
        ((-90.0, 90.0, None), False),
        ((-90.0, 90.0, math.nan), False),
    ],
)
def test_problem(bar, values, problem):
    bar.set_values(*values)
    assert bar.problem() is problem


def test_the_span_is_drawn_in_the_accent_colour_between_the_limits(bar):
    bar.set_values(-180.0, 0.0, -90.0)
    accent = columns_of(bar, ACCENT)
    assert accent
    middle = bar.width() / 2
    # −180 … 0 on a ±360 scale: the second quarter of the track.
    assert min(accent) == pytest.approx(4 + (bar.width() - 8) / 4, abs=2)
    assert max(accent) == pytest.approx(middle, abs=2)
    assert not columns_of(bar, bar.problem_colour())


def test_swapped_limits_draw_red(bar):
    bar.set_values(90.0, -90.0, 0.0)
    assert columns_of(bar, bar.problem_colour())
    assert not columns_of(bar, ACCENT)
    assert "negative limit must be below" in bar.toolTip()


def test_a_power_on_angle_outside_draws_its_marker_red(bar):
    bar.set_values(-90.0, 90.0, 120.0)
    red = columns_of(bar, bar.problem_colour())
    assert red
    marker = 4 + (120.0 + 360.0) / 720.0 * (bar.width() - 8)
    assert min(red) >= marker - 5 and max(red) <= marker + 5  # only the marker is red, not the span
    assert columns_of(bar, ACCENT)
    assert "outside the soft limits" in bar.toolTip()
    bar.set_values(-90.0, 90.0, 45.0)
    assert not columns_of(bar, bar.problem_colour())
    assert not bar.problem()


def test_the_red_reads_on_a_dark_palette_too(bar):
    light = bar.problem_colour()
    palette = bar.palette()
    palette.setColor(QPalette.ColorRole.Base, QColor("#1e1e1e"))
    bar.setPalette(palette)
    assert bar.problem_colour().lightness() > light.lightness()
    bar.set_values(90.0, -90.0, 0.0)
    assert columns_of(bar, bar.problem_colour())


def test_the_scale_widens_for_values_past_a_turn():
    assert scale_reach(-175.0, 175.0, 0.0) == 360.0
    assert scale_reach(None, None, None) == 360.0
    assert scale_reach(-720.0, 500.0, 0.0) == 720.0
    assert scale_reach(-361.0, None, None) == 540.0
    assert scale_reach(math.inf, 0.0, None) == 360.0


def test_height_stays_small(bar):
    assert bar.height() <= 24
    assert bar.sizeHint().height() <= 24
    assert bar.maximumHeight() <= 24
