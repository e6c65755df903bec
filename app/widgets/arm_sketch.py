"""A side view of the arm at its power-on pose, each DH length a segment labelled by its key, to scale."""

from __future__ import annotations

import math
import statistics
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from enum import Enum

from PySide6.QtCore import QLineF, QPointF, QRectF, QSize, Qt
from PySide6.QtGui import QFont, QFontMetricsF, QPainter, QPaintEvent, QPalette, QPen
from PySide6.QtWidgets import QSizePolicy, QWidget

LENGTH_KEYS = ("_h0", "_d1", "_h2", "_d3", "_h4", "_h5", "_d6")

# A segment is drawn between these fractions of the median length: a 0 mm offset still shows a stub its
# label can sit on, and a mistyped 80000 does not shrink the rest of the arm to a dot.
_SHORTEST = 0.15
_LONGEST = 5.0
_FALLBACK_REFERENCE = 100.0  # mm, when no length is readable

# The power-on pose of protocol.md section 8 (J3 −90, J5 −90) seen from the side, X forward to the right,
# Z up: each key's direction in the drawing and the side of the segment its label goes on.
_DIRECTIONS: dict[str, tuple[float, float]] = {
    "_h0": (0.0, 1.0),  # base to J2 height
    "_d1": (1.0, 0.0),  # J2 forward of J1's axis
    "_h2": (0.0, 1.0),  # upper arm, J2 to J3
    "_d3": (0.0, 1.0),  # J3 to the forearm's axis: −d3 along X of the link, turned up by J3 −90
    "_h4": (1.0, 0.0),  # forearm to the wrist centre
    "_h5": (0.0, -1.0),  # wrist centre to the flange: J5 −90 points the tool down
    "_d6": (0.0, -1.0),  # flange to the TCP
}


class _Side(Enum):
    LEFT = "left"
    RIGHT = "right"
    ABOVE = "above"
    BELOW = "below"


_LABEL_SIDE: dict[str, _Side] = {
    "_h0": _Side.LEFT,
    "_d1": _Side.BELOW,
    "_h2": _Side.LEFT,
    "_d3": _Side.LEFT,
    "_h4": _Side.ABOVE,
    "_h5": _Side.RIGHT,
    "_d6": _Side.RIGHT,
}
_LABEL_GAP = 4  # px between a segment and its label
_JOINT_AFTER = ("_d1", "_h2", "_h4")  # J2, J3 and J5 turn about Y: seen end-on from the side


@dataclass(frozen=True, slots=True)
class Segment:
    """One length as drawn: model coordinates (mm, Z up) of its ends, and whether it is to scale."""

    key: str
    start: tuple[float, float]
    end: tuple[float, float]
    to_scale: bool
    label: str


def drawn_length(value: float | None, reference: float) -> tuple[float, bool]:
    """The length a value is drawn with, and whether that is the value itself."""
    if value is None or not math.isfinite(value):
        return (reference, False) if value is None or math.isnan(value) else (_LONGEST * reference, False)
    clamped = min(max(value, _SHORTEST * reference), _LONGEST * reference)
    return clamped, clamped == value


def reference_length(lengths: Mapping[str, float | None]) -> float:
    """The median of the readable positive lengths: what the clamp is relative to."""
    readable = [v for v in lengths.values() if v is not None and math.isfinite(v) and v > 0]
    return statistics.median(readable) if readable else _FALLBACK_REFERENCE


def length_text(value: float | None) -> str:
    return "?" if value is None else f"{value:.6g}"


def segments(lengths: Mapping[str, float | None]) -> list[Segment]:
    """The chain base → J2 → J3 → wrist → flange → TCP, in the order of LENGTH_KEYS."""
    reference = reference_length({k: lengths.get(k) for k in LENGTH_KEYS})
    x = z = 0.0
    result = []
    for key in LENGTH_KEYS:
        value = lengths.get(key)
        length, to_scale = drawn_length(value, reference)
        dx, dz = _DIRECTIONS[key]
        end = (x + dx * length, z + dz * length)
        result.append(Segment(key, (x, z), end, to_scale, f"{key} {length_text(value)}"))
        x, z = end
    return result


def _small_font(font: QFont) -> QFont:
    small = QFont(font)
    small.setPointSizeF(max(7.0, font.pointSizeF() * 0.85))
    return small


class ArmSketch(QWidget):
    """`set_lengths` redraws from the values (None where unreadable: drawn dashed, labelled `?`);
    `set_highlight` picks the segment drawn in the accent colour, e.g. the field being edited. Segments
    drawn longer or shorter than their value (0, unreadable, or far from the others) are dashed."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("arm_sketch")
        self.setMinimumSize(160, 140)
        self.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Preferred)
        self._lengths: dict[str, float | None] = dict.fromkeys(LENGTH_KEYS)
        self._highlight: str | None = None
        self.setToolTip(
            self.tr("Side view at the power-on pose (J3 −90°, J5 −90°), lengths in mm. Dashed: not to scale.")
        )

    def sizeHint(self) -> QSize:
        return QSize(220, 200)

    def minimumSizeHint(self) -> QSize:
        return QSize(160, 140)

    def set_lengths(self, lengths: Mapping[str, float | None]) -> None:
        self._lengths = {key: lengths.get(key) for key in LENGTH_KEYS}
        self.update()

    def set_highlight(self, key: str | None) -> None:
        self._highlight = key if key in LENGTH_KEYS else None
        self.update()

    def highlight(self) -> str | None:
        return self._highlight

    # --- layout and painting ----------------------------------------------------------------------------

    def sketch_layout(self) -> SketchLayout:
        """Where each segment and label goes at the widget's present size (what paintEvent draws)."""
        font = _small_font(self.font())
        bold = QFont(font)
        bold.setBold(True)
        plain_metrics, bold_metrics = QFontMetricsF(font), QFontMetricsF(bold)
        chain = segments(self._lengths)
        frame = QRectF(self.rect()).adjusted(0.5, 0.5, -0.5, -0.5)
        to_view = _fit(chain, bold_metrics, frame.adjusted(6, 4, -6, -4))
        lines = {s.key: QLineF(to_view(s.start), to_view(s.end)) for s in chain}
        labels: dict[str, QRectF] = {}
        for segment in chain:
            metrics = bold_metrics if segment.key == self._highlight else plain_metrics
            rect = _label_rect(
                segment.key, lines[segment.key], metrics.horizontalAdvance(segment.label), metrics
            )
            # Short segments would stack their labels on one another: the later one slides on in the
            # direction its segment runs (d3 up past h2's label, d6 down past h5's, h4 right past d3's).
            dx, dz = _DIRECTIONS[segment.key]
            for earlier in labels.values():
                if rect.intersects(earlier):
                    if dx > 0:
                        rect.moveLeft(earlier.right())
                    elif dz > 0:
                        rect.moveBottom(earlier.top())
                    else:
                        rect.moveTop(earlier.bottom())
            labels[segment.key] = rect
        return SketchLayout(chain, lines, labels, to_view(chain[0].start), font, bold)

    def paintEvent(self, event: QPaintEvent) -> None:
        layout = self.sketch_layout()
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        palette = self.palette()
        ink = palette.color(QPalette.ColorRole.Text)
        accent = palette.color(QPalette.ColorRole.Accent)
        painter.setPen(QPen(palette.color(QPalette.ColorRole.Mid), 1))
        painter.setBrush(palette.base())
        painter.drawRoundedRect(QRectF(self.rect()).adjusted(0.5, 0.5, -0.5, -0.5), 4, 4)

        base = layout.base
        painter.setPen(QPen(palette.color(QPalette.ColorRole.Mid), 2))
        painter.drawLine(QPointF(base.x() - 16, base.y()), QPointF(base.x() + 16, base.y()))
        for segment in layout.chain:
            chosen = segment.key == self._highlight
            pen = QPen(accent if chosen else ink, 4 if chosen else 2.5)
            pen.setCapStyle(Qt.PenCapStyle.RoundCap)
            if not segment.to_scale:
                pen.setStyle(Qt.PenStyle.DashLine)
            painter.setPen(pen)
            painter.drawLine(layout.lines[segment.key])

        painter.setPen(QPen(ink, 1.5))
        painter.setBrush(palette.base())
        for key in _JOINT_AFTER:
            painter.drawEllipse(layout.lines[key].p2(), 4, 4)
        tcp = layout.lines[LENGTH_KEYS[-1]].p2()
        painter.drawLine(QPointF(tcp.x() - 4, tcp.y()), QPointF(tcp.x() + 4, tcp.y()))

        for segment in layout.chain:
            chosen = segment.key == self._highlight
            painter.setFont(layout.bold_font if chosen else layout.font)
            painter.setPen(accent if chosen else ink)
            align = Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter
            painter.drawText(layout.labels[segment.key], align, segment.label)
        painter.end()


@dataclass(frozen=True)
class SketchLayout:
    """The sketch in widget coordinates: a line per key, a label rectangle per key, the foot of the base."""

    chain: list[Segment]
    lines: dict[str, QLineF]
    labels: dict[str, QRectF]
    base: QPointF
    font: QFont
    bold_font: QFont


def _fit(
    chain: list[Segment], metrics: QFontMetricsF, area: QRectF
) -> Callable[[tuple[float, float]], QPointF]:
    """The model → widget mapping fitting the chain and its labels in `area`, one scale for both axes."""
    xs = [p[0] for s in chain for p in (s.start, s.end)]
    zs = [p[1] for s in chain for p in (s.start, s.end)]
    label_width = {s.key: metrics.horizontalAdvance(s.label) + _LABEL_GAP + 6 for s in chain}
    left = max(label_width[k] for k, side in _LABEL_SIDE.items() if side is _Side.LEFT)
    right = max(label_width[k] for k, side in _LABEL_SIDE.items() if side is _Side.RIGHT)
    line = metrics.height()
    inner = area.adjusted(left, line + 2, -right, -(line + 4))
    span_x = max(max(xs) - min(xs), 1e-9)
    span_z = max(max(zs) - min(zs), 1e-9)
    scale = max(min(inner.width() / span_x, inner.height() / span_z), 1e-9)
    # Centred in what is left over, so a tall arm is not pinned to one side.
    offset_x = inner.left() + (inner.width() - span_x * scale) / 2 - min(xs) * scale
    offset_y = inner.bottom() - (inner.height() - span_z * scale) / 2 + min(zs) * scale

    def to_view(point: tuple[float, float]) -> QPointF:
        return QPointF(offset_x + point[0] * scale, offset_y - point[1] * scale)

    return to_view


def _label_rect(key: str, line: QLineF, text_width: float, metrics: QFontMetricsF) -> QRectF:
    middle = line.center()
    width = text_width + 4
    height = metrics.height()
    side = _LABEL_SIDE[key]
    if side is _Side.LEFT:
        return QRectF(middle.x() - width - _LABEL_GAP, middle.y() - height / 2, width, height)
    if side is _Side.RIGHT:
        return QRectF(middle.x() + _LABEL_GAP, middle.y() - height / 2, width, height)
    if side is _Side.ABOVE:
        return QRectF(middle.x() - width / 2, middle.y() - height - 3, width, height)
    # Below d1 and starting right of J1's axis, so a short d1's label stays clear of the h0 segment.
    return QRectF(line.p1().x() + 6, middle.y() + 5, width, height)
