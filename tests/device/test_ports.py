"""Port listing names the usual USB adapters and finds a remembered adapter after renumbering."""

from __future__ import annotations

from serial.tools.list_ports_common import ListPortInfo

from app.device.ports import PortIdentity, find_by_identity, find_device, list_serial_ports, usb_socket


def _port(device: str, vid: int | None = None, pid: int | None = None, serial: str | None = None,
          location: str | None = None) -> ListPortInfo:
    info = ListPortInfo(device, skip_link_detection=True)
    info.vid, info.pid, info.serial_number, info.location = vid, pid, serial, location
    info.description = "n/a"
    return info


def test_adapters_are_named_by_chip() -> None:
    ports = list_serial_ports([
        _port("COM3", 0x1A86, 0x7523),
        _port("COM4", 0x10C4, 0xEA60, "0001"),
        _port("COM5", 0x0403, 0x6001, "A9XYZ"),
        _port("COM6", 0x067B, 0x2303),
        _port("COM1"),
    ])
    names = {p.device: p.description for p in ports}
    assert names["COM3"] == "CH340 USB serial (COM3)"
    assert names["COM4"] == "CP210x USB serial (COM4)"
    assert names["COM5"] == "FTDI USB serial (COM5)"
    assert names["COM6"] == "PL2303 USB serial (COM6)"
    assert names["COM1"] == "serial port (COM1)"
    assert [p.device for p in ports][-1] == "COM1"  # USB adapters first


def test_identity_survives_renumbering_by_serial_number() -> None:
    before = list_serial_ports([_port("COM4", 0x0403, 0x6001, "A9XYZ", "1-1")])[0]
    assert before.identity is not None
    remembered = PortIdentity.from_text(before.identity.to_text())
    assert remembered == before.identity
    after = list_serial_ports([_port("COM7", 0x0403, 0x6001, "OTHER", "1-2"),
                               _port("COM9", 0x0403, 0x6001, "A9XYZ", "1-3")])
    found = find_by_identity(remembered, after)
    assert found is not None and found.device == "COM9"


def test_ch340_without_serial_is_found_by_usb_location() -> None:
    identity = PortIdentity(0x1A86, 0x7523, None, "1-4.2")
    ports = list_serial_ports([_port("COM8", 0x1A86, 0x7523, None, "1-4.1"),
                               _port("COM11", 0x1A86, 0x7523, None, "1-4.2")])
    found = find_by_identity(identity, ports)
    assert found is not None and found.device == "COM11"
    assert find_by_identity(identity, []) is None


def test_identity_text_rejects_garbage() -> None:
    assert PortIdentity.from_text("not an identity") is None
    assert PortIdentity.from_text("zz:yy::") is None


def test_com_ports_are_sorted_by_number() -> None:
    ports = list_serial_ports([_port("COM10"), _port("COM3"), _port("COM1"), _port("COM22", 0x1A86, 0x7523),
                               _port("COM4", 0x1A86, 0x7523)])  # fmt: skip
    assert [p.device for p in ports] == ["COM4", "COM22", "COM1", "COM3", "COM10"]
    linux = list_serial_ports([_port("/dev/ttyUSB10"), _port("/dev/ttyS0"), _port("/dev/ttyUSB2")])
    assert [p.device for p in linux] == ["/dev/ttyS0", "/dev/ttyUSB2", "/dev/ttyUSB10"]


def test_the_windows_listers_interface_suffix_does_not_hide_the_adapter() -> None:
    # Remembered while a composite device was listed before it, found again without (and the reverse).
    remembered = PortIdentity(0x1A86, 0x7523, None, "1-4.2:x.0")
    ports = list_serial_ports([_port("COM5", 0x1A86, 0x7523, None, "1-4.1"),
                               _port("COM6", 0x1A86, 0x7523, None, "1-4.2")])  # fmt: skip
    found = find_by_identity(remembered, ports)
    assert found is not None and found.device == "COM6"
    plain = PortIdentity(0x1A86, 0x7523, None, "1-4.1")
    suffixed = list_serial_ports([_port("COM5", 0x1A86, 0x7523, None, "1-4.1:x.2"),
                                  _port("COM6", 0x1A86, 0x7523, None, "1-4.2:x.2")])  # fmt: skip
    found = find_by_identity(plain, suffixed)
    assert found is not None and found.device == "COM5"
    assert usb_socket("1-4.2:x.0") == "1-4.2" and usb_socket("1-4.2") == "1-4.2" and usb_socket(None) is None


def test_an_exact_location_wins_over_one_without_the_suffix() -> None:
    # Two interfaces of one composite adapter: the remembered interface, not the first one listed.
    ports = list_serial_ports([_port("COM7", 0x1A86, 0x55D4, None, "1-3:x.0"),
                               _port("COM8", 0x1A86, 0x55D4, None, "1-3:x.2")])  # fmt: skip
    found = find_by_identity(PortIdentity(0x1A86, 0x55D4, None, "1-3:x.2"), ports)
    assert found is not None and found.device == "COM8"
    assert find_by_identity(PortIdentity(0x1A86, 0x55D4, None, "1-3"), ports) is None  # which one: unknown


def test_a_device_is_found_by_its_name() -> None:
    ports = list_serial_ports([_port("COM3", 0x1A86, 0x7523), _port("/dev/ttyUSB0")])
    found = find_device("COM3", ports)
    assert found is not None and found.identity is not None
    assert find_device("COM9", ports) is None
