"""The console's list of link traffic: a capped ring of entries, filtered, as text or hex, fast at 100,000."""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Callable, Iterable, Sequence

from PySide6.QtCore import QAbstractListModel, QModelIndex, QPersistentModelIndex, Qt
from PySide6.QtGui import QAction, QColor, QFont, QFontDatabase, QGuiApplication, QKeySequence
from PySide6.QtWidgets import QAbstractItemView, QHeaderView, QTableView, QWidget

from app.device.link import Direction
from app.device.traffic_format import EntryKind, RowFormatter, TrafficEntry

CAPACITY = 50_000  # entries kept; older ones drop off the front
ENTRY_ROLE = Qt.ItemDataRole.UserRole

_OUT_COLOUR = QColor("#1f4e9c")
_IN_COLOUR = QColor("#1b5e20")
_HIGHLIGHT = QColor("#fff59d")

_Index = QModelIndex | QPersistentModelIndex


class TrafficModel(QAbstractListModel):
    """Every entry in a ring of `capacity`; the rows are those the filter lets through, in order."""

    def __init__(self, clock_offset: float, capacity: int = CAPACITY, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._rows = RowFormatter(clock_offset)  # wall clock = monotonic time + offset, fixed once at start
        self._capacity = capacity
        self._all: deque[TrafficEntry] = deque()
        self._shown: deque[TrafficEntry] = deque()  # always exactly the entries of _all that _accepts
        self._hide_polls = False
        self._hex = False
        self._highlight = ""
        self._bold = QFont()
        self._bold.setBold(True)  # only the weight is set: the view's own font supplies the rest

    # --- Qt -------------------------------------------------------------------------------------
    def rowCount(self, parent: _Index = QModelIndex()) -> int:  # noqa: B008 (Qt's own signature)
        return 0 if parent.isValid() else len(self._shown)

    def data(self, index: _Index, role: int = Qt.ItemDataRole.DisplayRole) -> object:
        if not index.isValid() or not 0 <= index.row() < len(self._shown):
            return None
        entry = self._shown[index.row()]
        if role == Qt.ItemDataRole.DisplayRole:
            return self._rows.row(entry, hex_view=self._hex)
        if role == Qt.ItemDataRole.ToolTipRole:
            return entry.text if self._hex else entry.hex
        if role == Qt.ItemDataRole.ForegroundRole:
            return _OUT_COLOUR if entry.direction is Direction.OUT else _IN_COLOUR
        if role == Qt.ItemDataRole.FontRole and entry.kind in (EntryKind.CONTROL, EntryKind.MODE):
            return self._bold
        if role == Qt.ItemDataRole.BackgroundRole and self._highlight and self._matches(entry):
            return _HIGHLIGHT
        if role == ENTRY_ROLE:
            return entry
        return None

    # --- content --------------------------------------------------------------------------------
    @property
    def clock_offset(self) -> float:
        return self._rows.clock_offset

    @property
    def total(self) -> int:
        """Entries kept, shown or not."""
        return len(self._all)

    def entry(self, row: int) -> TrafficEntry:
        return self._shown[row]

    def row_of(self, entry: TrafficEntry) -> int | None:
        """The row showing this very entry, None where it is hidden or gone."""
        last = len(self._shown) - 1
        return next((last - k for k, e in enumerate(reversed(self._shown)) if e is entry), None)

    def append(self, entries: Sequence[TrafficEntry]) -> int:
        """Add entries at the end (one insertion for the batch); returns how many shown rows dropped off
        the front to keep the ring at its capacity."""
        new = list(entries[-self._capacity :])
        if not new:
            return 0
        overflow = len(self._all) + len(new) - self._capacity
        dropped_shown = 0
        if overflow > 0:
            dropped_shown = sum(1 for e in itertools.islice(self._all, overflow) if self._accepts(e))
            if dropped_shown:
                self.beginRemoveRows(QModelIndex(), 0, dropped_shown - 1)
                for _ in range(dropped_shown):
                    self._shown.popleft()
                self.endRemoveRows()
            for _ in range(overflow):
                self._all.popleft()
        self._all.extend(new)
        visible = [e for e in new if self._accepts(e)]
        if visible:
            first = len(self._shown)
            self.beginInsertRows(QModelIndex(), first, first + len(visible) - 1)
            self._shown.extend(visible)
            self.endInsertRows()
        return dropped_shown

    def clear(self) -> None:
        self.beginResetModel()
        self._all.clear()
        self._shown.clear()
        self.endResetModel()

    # --- how rows look --------------------------------------------------------------------------
    @property
    def hide_polls(self) -> bool:
        return self._hide_polls

    def set_hide_polls(self, hide: bool) -> None:
        if hide == self._hide_polls:
            return
        self.beginResetModel()
        self._hide_polls = hide
        self._shown = deque(e for e in self._all if self._accepts(e))
        self.endResetModel()

    @property
    def hex_view(self) -> bool:
        return self._hex

    def set_hex_view(self, on: bool) -> None:
        if on != self._hex:
            self._hex = on
            self._all_rows_changed()

    def set_highlight(self, term: str) -> None:
        """Rows whose record holds `term` (any case) get a marker colour."""
        term = term.casefold()
        if term != self._highlight:
            self._highlight = term
            self._all_rows_changed()

    def row_text(self, row: int, *, with_date: bool = False) -> str:
        return self._rows.row(self._shown[row], hex_view=self._hex, with_date=with_date)

    def text_maker(self, *, with_date: bool = False) -> Callable[[], list[str]]:
        """The rows shown now, as a function that formats them later on another thread (the records are
        immutable; the thread gets its own formatter: only this snapshot is taken on the GUI thread)."""
        entries, formatter, hex_view = list(self._shown), RowFormatter(self._rows.clock_offset), self._hex
        return lambda: [formatter.row(e, hex_view=hex_view, with_date=with_date) for e in entries]

    def rows_text(self, rows: Iterable[int] | None = None, *, with_date: bool = False) -> list[str]:
        """The rows as shown (all of them where `rows` is None)."""
        entries = self._shown if rows is None else (self._shown[r] for r in rows)
        return [self._rows.row(e, hex_view=self._hex, with_date=with_date) for e in entries]

    def find(self, term: str, start: int, forward: bool = True) -> int | None:
        """The next row after `start` (or before it) whose record holds `term`, any case, wrapping around.
        Only the record is searched, its text or hex as shown, not the time stamp: 50,000 rows in ~50 ms."""
        term = term.casefold()
        count = len(self._shown)
        if not term or count == 0:
            return None
        step = 1 if forward else -1
        for k in range(1, count + 1):
            row = (start + step * k) % count
            if self._holds(self._shown[row], term):
                return row
        return None

    def _accepts(self, entry: TrafficEntry) -> bool:
        return not (self._hide_polls and entry.poll)

    def _matches(self, entry: TrafficEntry) -> bool:
        return self._holds(entry, self._highlight)

    def _holds(self, entry: TrafficEntry, term: str) -> bool:
        return term in (entry.hex if self._hex else entry.text).casefold()

    def _all_rows_changed(self) -> None:
        if self._shown:
            self.dataChanged.emit(self.index(0), self.index(len(self._shown) - 1))


class TrafficView(QTableView):
    """Follows the newest row while scrolled to the bottom; stays put (on the same rows) while not.

    A one-column table rather than a QListView: a list view lays out every row again on each insertion
    (a call into the model per row: 20 ms at 6,000 rows), a table's fixed-height rows cost nothing."""

    def __init__(self, model: TrafficModel, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._model = model
        self.setModel(model)
        self.setFont(QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont))
        rows = self.verticalHeader()
        rows.hide()
        rows.setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        rows.setDefaultSectionSize(self.fontMetrics().height() + 2)
        columns = self.horizontalHeader()
        columns.hide()
        columns.setStretchLastSection(True)
        self.setShowGrid(False)
        self.setWordWrap(False)
        self.setVerticalScrollMode(QAbstractItemView.ScrollMode.ScrollPerItem)
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.copy_action = QAction(self.tr("Copy"), self)
        self.copy_action.setShortcut(QKeySequence.StandardKey.Copy)
        self.copy_action.setShortcutContext(Qt.ShortcutContext.WidgetShortcut)
        self.copy_action.setToolTip(self.tr("Copy the selected records as text"))
        self.copy_action.triggered.connect(self.copy_selection)
        self.addAction(self.copy_action)
        self.setContextMenuPolicy(Qt.ContextMenuPolicy.ActionsContextMenu)

    @property
    def traffic(self) -> TrafficModel:
        return self._model

    def append(self, entries: Sequence[TrafficEntry]) -> None:
        bar = self.verticalScrollBar()
        at_bottom = bar.value() >= bar.maximum()
        dropped = self._model.append(entries)
        if at_bottom:
            self.scrollToBottom()
        elif dropped:
            bar.setValue(max(0, bar.value() - dropped))  # per-item scrolling: one step is one row

    def set_hide_polls(self, hide: bool) -> None:
        """Filter, and stay on the current record where it is still shown (the newest rows otherwise)."""
        current = self.currentIndex()
        entry = self._model.entry(current.row()) if current.isValid() else None
        self._model.set_hide_polls(hide)
        row = self._model.row_of(entry) if entry is not None else None
        if row is None:
            self.scrollToBottom()
            return
        index = self._model.index(row)
        self.setCurrentIndex(index)
        self.scrollTo(index, QAbstractItemView.ScrollHint.PositionAtCenter)

    def selected_rows(self) -> list[int]:
        return sorted({index.row() for index in self.selectionModel().selectedIndexes()})

    def selected_text(self) -> str:
        return "\n".join(self._model.rows_text(self.selected_rows()))

    def copy_selection(self) -> None:
        text = self.selected_text()
        if text:
            QGuiApplication.clipboard().setText(text + "\n")

    def find(self, term: str, forward: bool = True) -> bool:
        """Select the next (previous) row holding `term`, from the current row; False where none does."""
        current = self.currentIndex()
        before_first, after_last = -1, self._model.rowCount()
        start = current.row() if current.isValid() else (before_first if forward else after_last)
        row = self._model.find(term, start, forward)
        if row is None:
            return False
        index = self._model.index(row)
        self.setCurrentIndex(index)  # selects it, alone, with the default selection behaviour
        self.scrollTo(index, QAbstractItemView.ScrollHint.PositionAtCenter)
        return True
