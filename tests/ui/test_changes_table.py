"""The table of changes by key that the commissioning and compare dialogs show."""

from __future__ import annotations

from PySide6.QtWidgets import QApplication, QWidget

from app.robot.params.document import vendor_document
from app.robot.params.risk import ordered_diff
from app.ui.parameters.compare_dialog import ChangesTable


def test_a_changes_table_filled_while_hidden_has_rows_of_their_texts_height(qtbot) -> None:
    holder = QWidget()
    qtbot.addWidget(holder)
    holder.resize(700, 400)
    table = ChangesTable(holder)
    table.resize(680, 380)
    table.hide()
    holder.show()
    qtbot.waitExposed(holder)
    new = vendor_document()
    new.set("_sLp1", "100")
    table.show_changes(ordered_diff(vendor_document(), new), "Controller now", "Parameter.ini")
    table.show()
    qtbot.waitUntil(table.isVisible, timeout=3000)
    QApplication.processEvents()
    assert table.rowHeight(0) <= 3 * table.fontMetrics().lineSpacing() + 12
