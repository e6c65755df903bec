"""One joint's soft limits and power-on angle on a degree scale; red where they contradict each other."""

from __future__ import annotations

import math

from PySide6.QtCore import QPointF, QRectF, QSize, Qt
from PySide6.QtGui import QColor, QFont, QFontMetricsF, QPainter, QPaintEvent, QPalette, QPen, QPolygonF
from PySide6.QtWidgets import QSizePolicy, QWidget

_HALF_TURN_STEP = 180.0  # the scale grows by half turns past ±360°, so its ticks stay round numbers
_DEFAULT_REACH = 360.0
HEIGHT = 22


def scale_reach(*values: float | None) -> float:
    """Half the scale's width in degrees: ±360°, or wider to fit every value shown."""
    finite = [abs(v) for v in values if v is not None and math.isfinite(v)]
    widest = max(finite, default=0.0)
    if widest <= _DEFAULT_REACH:
        return _DEFAULT_REACH
    return min(math.ceil(widest / _HALF_TURN_STEP) * _HALF_TURN_STEP, 1e9)


def _degrees(value: float) -> str:
    return f"{value:.6g}°"


def _small_font(font: QFont) -> QFont:
    small = QFont(font)
    small.setPointSizeF(max(7.0, font.pointSizeF() * 0.8))
    return small


class LimitBar(QWidget):
    """`set_values(negative, positive, power_on)` in degrees (None where unreadable). The span between the
    limits is drawn in the accent colour, the power-on angle as a marker; `problem()` is true, and that part
    red, where negative ≥ positive or the power-on angle lies outside the span."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("limit_bar")
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.setFixedHeight(HEIGHT)
        self.setMinimumWidth(120)
        self._negative: float | None = None
        self._positive: float | None = None
        self._power_on: float | None = None
        self._update_tooltip()

    def sizeHint(self) -> QSize:
        return QSize(240, HEIGHT)

    def minimumSizeHint(self) -> QSize:
        return QSize(120, HEIGHT)

    def set_values(self, negative: float | None, positive: float | None, power_on: float | None) -> None:
        self._negative, self._positive, self._power_on = (
            _readable(negative),
            _readable(positive),
            _readable(power_on),
        )
        self._update_tooltip()
        self.update()

    def values(self) -> tuple[float | None, float | None, float | None]:
        return self._negative, self._positive, self._power_on

    def span_inverted(self) -> bool:
        return self._negative is not None and self._positive is not None and self._negative >= self._positive

    def power_on_outside(self) -> bool:
        on = self._power_on
        if on is None:
            return False
        return (self._negative is not None and on < self._negative) or (
            self._positive is not None and on > self._positive
        )

    def problem(self) -> bool:
        return self.span_inverted() or self.power_on_outside()

    def _update_tooltip(self) -> None:
        unknown = self.tr("?")
        lines = [
            self.tr("Soft limits {negative} … {positive}, power-on angle {power_on}").format(
                negative=_degrees(self._negative) if self._negative is not None else unknown,
                positive=_degrees(self._positive) if self._positive is not None else unknown,
                power_on=_degrees(self._power_on) if self._power_on is not None else unknown,
            )
        ]
        if self.span_inverted():
            lines.append(self.tr("The negative limit must be below the positive limit."))
        if self.power_on_outside():
            lines.append(self.tr("The power-on angle lies outside the soft limits."))
        self.setToolTip("\n".join(lines))

    # --- painting -------------------------------------------------------------------------------------

    def problem_colour(self) -> QColor:
        """A red that reads on the palette's base: darker on a light theme, lighter on a dark one."""
        light_base = self.palette().color(QPalette.ColorRole.Base).lightness() >= 128
        return QColor("#c62828") if light_base else QColor("#ef5350")

    def paintEvent(self, event: QPaintEvent) -> None:
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        palette = self.palette()
        ink = palette.color(QPalette.ColorRole.Text)
        mid = palette.color(QPalette.ColorRole.Mid)
        red = self.problem_colour()
        font = _small_font(self.font())
        painter.setFont(font)
        metrics = QFontMetricsF(font)

        reach = scale_reach(self._negative, self._positive, self._power_on)
        track = QRectF(4, 3, max(self.width() - 8, 1), 7)
        tick_top = track.bottom() + 1

        def x_of(angle: float) -> float:
            clamped = min(max(angle, -reach), reach)
            return track.left() + (clamped + reach) / (2 * reach) * track.width()

        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(palette.base())
        painter.drawRoundedRect(track, 2, 2)
        painter.setPen(QPen(mid, 1))
        painter.setBrush(Qt.BrushStyle.NoBrush)
        painter.drawRoundedRect(track, 2, 2)

        low, high = self._negative, self._positive
        accent = palette.color(QPalette.ColorRole.Accent)
        if low is not None and high is not None:
            left, right = x_of(low), x_of(high)
            span = QRectF(min(left, right), track.top(), max(abs(right - left), 2.0), track.height())
            painter.setPen(Qt.PenStyle.NoPen)
            painter.setBrush(red if self.span_inverted() else accent)
            painter.drawRect(span)
        else:
            # With one limit unreadable there is no span to show, only where the other one lies.
            painter.setPen(QPen(accent, 3))
            for known in (low, high):
                if known is not None:
                    painter.drawLine(QPointF(x_of(known), track.top()), QPointF(x_of(known), track.bottom()))

        # Ticks every half turn; the labels at 0 and the scale's ends, which is all that fits in 22 px.
        painter.setPen(QPen(mid, 1))
        steps = round(2 * reach / _HALF_TURN_STEP)
        if steps <= 16:  # past ±1440° they would merge into a line
            for n in range(steps + 1):
                x = x_of(-reach + n * _HALF_TURN_STEP)
                painter.drawLine(QPointF(x, tick_top), QPointF(x, tick_top + 2))
        painter.setPen(ink)
        text_rect = QRectF(track.left(), tick_top + 1, track.width(), metrics.height())
        painter.drawText(text_rect, Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignTop, f"{-reach:g}")
        painter.drawText(text_rect, Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignTop, f"+{reach:g}")
        painter.drawText(text_rect, Qt.AlignmentFlag.AlignHCenter | Qt.AlignmentFlag.AlignTop, "0")

        if self._power_on is not None:
            x = x_of(self._power_on)
            outside = self.power_on_outside()
            marker = QPolygonF([QPointF(x - 4.5, 0), QPointF(x + 4.5, 0), QPointF(x, track.bottom() + 1)])
            painter.setPen(QPen(palette.color(QPalette.ColorRole.Base), 1))
            painter.setBrush(red if outside else ink)
            painter.drawPolygon(marker)
        painter.end()


def _readable(value: float | None) -> float | None:
    return value if value is not None and not math.isnan(value) else None
