"""The arm sketch: the DH lengths to scale at the power-on pose, labels kept at 0 and at absurd values."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QRectF
from PySide6.QtGui import QColor, QPalette

from app.widgets.arm_sketch import LENGTH_KEYS, ArmSketch

VENDOR = {"_h0": 203.0, "_d1": 80.0, "_h2": 260.0, "_d3": 80.0, "_h4": 288.0, "_h5": 64.5, "_d6": 40.0}
ACCENT = QColor("#ff00c8")  # a colour nothing else in the sketch is drawn in


@pytest.fixture
def sketch(qtbot) -> ArmSketch:
    widget = ArmSketch()
    palette = widget.palette()
    palette.setColor(QPalette.ColorRole.Accent, ACCENT)
    widget.setPalette(palette)
    qtbot.addWidget(widget)
    widget.resize(widget.sizeHint())
    return widget


def accent_pixels(widget: ArmSketch) -> int:
    image = widget.grab().toImage()
    return sum(
        1
        for y in range(image.height())
        for x in range(image.width())
        if image.pixelColor(x, y).rgb() == ACCENT.rgb()
    )


def test_the_vendor_arm_is_drawn_to_scale_at_the_power_on_pose(sketch):
    sketch.set_lengths(VENDOR)
    layout = sketch.sketch_layout()
    lines = layout.lines
    scale = lines["_h2"].length() / 260.0
    for key, value in VENDOR.items():
        assert lines[key].length() == pytest.approx(value * scale, rel=1e-6), key
    assert all(segment.to_scale for segment in layout.chain)
    # Upper arm up, forearm forward, tool down (protocol.md section 8's power-on pose); y grows downwards.
    assert lines["_h2"].dx() == pytest.approx(0) and lines["_h2"].dy() < 0
    assert lines["_h4"].dy() == pytest.approx(0) and lines["_h4"].dx() > 0
    assert lines["_d6"].dx() == pytest.approx(0) and lines["_d6"].dy() > 0
    # The TCP ends up 368 mm forward of J1's axis and 438.5 mm above the base.
    tcp, base = lines["_d6"].p2(), layout.base
    assert (tcp.x() - base.x()) / scale == pytest.approx(368.0, rel=1e-6)
    assert (base.y() - tcp.y()) / scale == pytest.approx(438.5, rel=1e-6)
    assert [s.label for s in layout.chain] == [f"{k} {VENDOR[k]:g}" for k in LENGTH_KEYS]


@pytest.mark.parametrize(
    "changed",
    [{"_d3": 0.0, "_d1": 0.0}, {"_h4": 80000.0}, {"_h2": 1e12}, {"_h5": None}, dict.fromkeys(VENDOR)],
    ids=["zero", "huge", "absurd", "unreadable", "all-unreadable"],
)
@pytest.mark.parametrize("size", [(220, 200), (160, 140)], ids=["hint", "minimum"])
def test_extreme_lengths_are_clamped_and_every_label_stays_inside(sketch, changed, size):
    sketch.resize(*size)
    lengths = {**VENDOR, **changed}
    sketch.set_lengths(lengths)
    layout = sketch.sketch_layout()
    inside = QRectF(sketch.rect())
    shortest = min(line.length() for line in layout.lines.values())
    longest = max(line.length() for line in layout.lines.values())
    assert shortest > 2.0  # a 0 mm length is still a stub its label sits on
    assert longest / shortest < 40  # one absurd value does not shrink the rest to dots
    for segment in layout.chain:
        assert inside.contains(layout.labels[segment.key]), segment.key
        value = lengths[segment.key]
        assert segment.label == f"{segment.key} {'?' if value is None else format(value, '.6g')}"
        # Drawn as a dashed, not-to-scale segment exactly where the value itself could not be drawn.
        assert segment.to_scale == (segment.key not in changed), segment.key
    labels = list(layout.labels.values())
    for n, a in enumerate(labels):
        for b in labels[n + 1 :]:
            assert not a.intersects(b)


def test_the_highlighted_length_is_drawn_in_the_accent_colour(sketch):
    sketch.set_lengths(VENDOR)
    assert accent_pixels(sketch) == 0
    sketch.set_highlight("_h2")
    assert sketch.highlight() == "_h2"
    painted = accent_pixels(sketch)
    assert painted > 100  # the 260 mm segment, 4 px wide, and its label
    sketch.set_highlight("_d6")
    assert 0 < accent_pixels(sketch) < painted  # a shorter segment now
    sketch.set_highlight("_sLp0")  # not a length: nothing highlighted
    assert sketch.highlight() is None
    assert accent_pixels(sketch) == 0


def test_size_fits_beside_a_form(sketch):
    assert sketch.sizeHint().width() <= 240 and sketch.sizeHint().height() <= 220
    assert sketch.minimumSizeHint().width() <= 160 and sketch.minimumSizeHint().height() <= 140
