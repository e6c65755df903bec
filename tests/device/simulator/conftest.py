"""Fixtures of the simulator tests: a sim:// port on a manual clock with its own state folder."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
import serial
from sim_wire import open_sim


@pytest.fixture
def state_dir(tmp_path: Path) -> Path:
    return tmp_path / "state"


@pytest.fixture
def sim(state_dir: Path) -> Iterator[serial.SerialBase]:
    ser = open_sim(state_dir)
    yield ser
    if ser.is_open:
        ser.close()
