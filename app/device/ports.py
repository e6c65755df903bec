"""Serial ports named for people (CH340, CP210x, FTDI, PL2303), and remembered by their USB identity.

Windows renumbers COM ports when an adapter moves to another USB socket; a `PortIdentity` (vendor, product,
serial number, and the USB location where there is no serial number) finds the same adapter again.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from serial.tools import list_ports

SIMULATOR_URL = "sim://"

# pyserial 3.5's Windows lister appends the interface of the last composite (MI_xx) USB device it saw to
# the locations of the ports listed after it (tech-notes.md): such a suffix says nothing about the socket.
_WINDOWS_INTERFACE_SUFFIX = re.compile(r":x\.\d+$")
_DIGITS = re.compile(r"(\d+)")

# USB vendor/product ids of the usual adapters (tech-notes.md).
_CHIPS: dict[tuple[int, int], str] = {
    (0x1A86, 0x7523): "CH340",
    (0x1A86, 0x7522): "CH340",
    (0x1A86, 0x5523): "CH341",
    (0x1A86, 0x55D4): "CH9102",
    (0x10C4, 0xEA60): "CP210x",
    (0x10C4, 0xEA70): "CP210x",
    (0x10C4, 0xEA71): "CP210x",
    (0x0403, 0x6001): "FTDI",
    (0x0403, 0x6010): "FTDI",
    (0x0403, 0x6011): "FTDI",
    (0x0403, 0x6014): "FTDI",
    (0x0403, 0x6015): "FTDI",
    (0x067B, 0x2303): "PL2303",
    (0x067B, 0x23A3): "PL2303",
}


@dataclass(frozen=True, slots=True)
class PortIdentity:
    """What identifies an adapter across renumbering. Without a serial number (most CH340s) the USB
    location (hub and socket) stands in, so the same adapter in the same socket is found again."""

    vid: int
    pid: int
    serial_number: str | None
    location: str | None

    def to_text(self) -> str:
        return f"{self.vid:04X}:{self.pid:04X}:{self.serial_number or ''}:{self.location or ''}"

    @classmethod
    def from_text(cls, text: str) -> PortIdentity | None:
        parts = text.split(":", 3)
        if len(parts) != 4:
            return None
        try:
            return cls(int(parts[0], 16), int(parts[1], 16), parts[2] or None, parts[3] or None)
        except ValueError:
            return None


@dataclass(frozen=True, slots=True)
class PortInfo:
    """One port as offered in the connect control."""

    device: str  # what to open: COM3, /dev/ttyUSB0, sim://
    description: str  # for people: "CH340 USB serial (COM3)"
    identity: PortIdentity | None = None

    @property
    def is_simulator(self) -> bool:
        return self.device.startswith("sim://")


def chip_name(vid: int | None, pid: int | None) -> str | None:
    if vid is None or pid is None:
        return None
    return _CHIPS.get((vid, pid))


def describe(info: list_ports.ListPortInfo) -> PortInfo:
    """A pyserial ListPortInfo as a PortInfo with a readable description."""
    identity = None
    if info.vid is not None and info.pid is not None:
        identity = PortIdentity(info.vid, info.pid, info.serial_number or None, info.location or None)
    chip = chip_name(info.vid, info.pid)
    if chip is not None:
        text = f"{chip} USB serial ({info.device})"
    elif info.vid is not None:
        product = info.product or info.description or "USB serial"
        text = f"{product} {info.vid:04X}:{info.pid:04X} ({info.device})"
    else:
        detail = info.description if info.description and info.description != "n/a" else "serial port"
        text = f"{detail} ({info.device})" if info.device not in detail else detail
    return PortInfo(info.device, text, identity)


def list_serial_ports(raw: Iterable[list_ports.ListPortInfo] | None = None) -> list[PortInfo]:
    """The machine's serial ports, USB adapters first, sorted by device name as people count (COM3
    before COM10, ttyUSB2 before ttyUSB10)."""
    infos = [describe(p) for p in (list_ports.comports() if raw is None else raw)]
    return sorted(infos, key=lambda p: (p.identity is None, device_order(p.device)))


def device_order(device: str) -> tuple[str | int, ...]:
    """A sort key reading the numbers in a device name as numbers. re.split with a group puts text at
    even places and digits at odd ones, so keys of any two names compare place by place."""
    return tuple(int(part) if i % 2 else part.casefold() for i, part in enumerate(_DIGITS.split(device)))


def find_device(device: str, ports: Sequence[PortInfo]) -> PortInfo | None:
    """The listed port of that name (`--connect com3` finds COM3: Windows's names ignore case)."""
    if sys.platform == "win32":
        return next((p for p in ports if p.device.casefold() == device.casefold()), None)
    return next((p for p in ports if p.device == device), None)


def usb_socket(location: str | None) -> str | None:
    """A USB location without the `:x.N` suffix pyserial's Windows lister may add to it."""
    return _WINDOWS_INTERFACE_SUFFIX.sub("", location) if location else None


def simulator_port() -> PortInfo:
    return PortInfo(SIMULATOR_URL, "Simulated controller")


def find_by_identity(identity: PortIdentity, ports: Sequence[PortInfo]) -> PortInfo | None:
    """The port that is the remembered adapter: same serial number, or (without one) same USB location,
    compared without a `:x.N` suffix where the exact one is not listed; a lone adapter of the same kind
    when neither can be matched."""
    kind = (identity.vid, identity.pid)
    same_kind = [p for p in ports if p.identity and (p.identity.vid, p.identity.pid) == kind]
    if identity.serial_number:
        for p in same_kind:
            if p.identity and p.identity.serial_number == identity.serial_number:
                return p
        return None
    if identity.location:
        for p in same_kind:
            if p.identity and p.identity.location == identity.location:
                return p
        socket = usb_socket(identity.location)
        in_socket = [p for p in same_kind if p.identity and usb_socket(p.identity.location) == socket]
        if len(in_socket) == 1:
            return in_socket[0]
    return same_kind[0] if len(same_kind) == 1 else None
