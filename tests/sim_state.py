"""A simulated controller's state folder holding a parameter file of the test's choosing."""

from __future__ import annotations

from pathlib import Path
from urllib.parse import quote

from app.robot.params.document import ParamDocument, vendor_document


def parameter_file(changes: dict[str, str | float | int]) -> ParamDocument:
    """The vendor's example with `changes` made (values only, as a technician's edit would)."""
    doc = vendor_document()
    for key, value in changes.items():
        doc.set(key, value)
    return doc


def sim_state(folder: Path, body: bytes) -> Path:
    """A state folder whose INI slot holds `body`: the simulated controller starts with those parameters."""
    (folder / "slots").mkdir(parents=True, exist_ok=True)
    (folder / "slots" / "INI.slot").write_bytes(b"Parameter.ini\n" + body)
    return folder


def sim_url(folder: Path, *options: str) -> str:
    query = "&".join([f"state={quote(str(folder))}", *options])
    return f"sim://?{query}"
