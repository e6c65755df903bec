"""The controller's slots as the dialogs offer them: a combo box of slots, in the controller's order."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QComboBox, QWidget

from app.device.conventions import RUN_SLOTS
from app.device.protocol import Slot, SlotKind

RUN_FILES = tuple(Slot.run(k) for k in RUN_SLOTS)
UPLOAD_SLOTS = (*RUN_FILES, Slot.homing())  # INI goes through the parameter form, never the program upload
ALL_SLOTS = (*RUN_FILES, Slot.homing(), Slot.parameters())


def as_slot(value: object) -> Slot | None:
    """A document's slot as it may be kept (a Slot, `T_5`, `ST`, None); None where it names none."""
    if isinstance(value, Slot) or value is None:
        return value
    try:
        return Slot.parse(str(value))
    except ValueError:
        return None


def slot_label(slot: Slot) -> str:
    """`T_0 (run file, ST)`, `T_5`, `oq (homing file)`, `INI (parameter file)`."""
    if slot.kind is SlotKind.HOMING:
        return QCoreApplication.translate("SlotChoice", "oq (homing file)")
    if slot.kind is SlotKind.PARAMETERS:
        return QCoreApplication.translate("SlotChoice", "INI (parameter file)")
    if slot.index == 0:
        return QCoreApplication.translate("SlotChoice", "T_0 (run file, ST)")
    return slot.wire_name


def slot_combo(slots: tuple[Slot, ...], parent: QWidget, placeholder: str) -> QComboBox:
    """A combo of `slots` (each item's data the Slot), nothing chosen at first: `placeholder` shows."""
    combo = QComboBox(parent)
    combo.setPlaceholderText(placeholder)
    combo.setMaxVisibleItems(20)
    for slot in slots:
        combo.addItem(slot_label(slot), slot)
    combo.setCurrentIndex(-1)
    return combo


def choose(combo: QComboBox, slot: Slot | None) -> None:
    """Make `slot` the chosen one (none where it is None or not offered)."""
    found = [i for i in range(combo.count()) if slot is not None and combo.itemData(i) == slot]
    combo.setCurrentIndex(found[0] if found else -1)


def chosen(combo: QComboBox) -> Slot | None:
    data = combo.currentData()
    return data if isinstance(data, Slot) else None
