"""The host→controller builders produce exactly the bytes of protocol.md and refuse what would misfire."""

from __future__ import annotations

import pytest

from app.device import protocol
from app.device.conventions import format_teach_joint
from app.device.messages import ControlByte
from app.device.protocol import JogDirection, Slot, SlotKind
from app.resources import vendor_parameter_ini
from app.robot.kinematics.base import CartesianAxis, Pose

# --- control bytes and lines --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("byte", "wire"),
    [
        (ControlByte.QUERY, b"\x05"),
        (ControlByte.IDLE, b"\x10"),
        (ControlByte.FILE, b"\x11"),
        (ControlByte.HOMING, b"\x12"),
        (ControlByte.RUN, b"\x13"),
        (ControlByte.DEBUG, b"\x14"),
        (ControlByte.RESET, b"\x15"),
        (ControlByte.SOFT_RESET, b"\x18"),
        (ControlByte.STOP, b"0"),
    ],
)
def test_control_byte_is_one_byte_without_line_end(byte: ControlByte, wire: bytes) -> None:
    assert protocol.control(byte) == wire


def test_line_appends_cr_lf() -> None:
    assert protocol.line("SVON=1") == b"SVON=1\r\n"


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("SVON=1\r", "CR"),
        ("J1+\nJ1-", "LF"),
        ("G00 J1=0\x18", "reset"),
        ("G00\x14 J1=0", "control byte"),
        ("\x05", "control byte"),
    ],
)
def test_line_refuses_control_characters(text: str, reason: str) -> None:
    with pytest.raises(ValueError, match=reason):
        protocol.line(text)


@pytest.mark.parametrize("text", ["0.5", "0 J1", ".x", "..", "00"])
def test_line_refuses_a_stop_character_first(text: str) -> None:
    with pytest.raises(ValueError, match="stop"):
        protocol.line(text)


def test_stop_and_skip_lines() -> None:
    assert protocol.stop_line() == b"0\r\n"
    assert protocol.skip_line() == b".\r\n"
    assert protocol.line("0") == protocol.stop_line()
    assert protocol.line(".") == protocol.skip_line()


def test_line_encoding_gbk_by_default_utf8_on_request() -> None:
    text = "G00 J1=0 //中文"
    assert protocol.line(text) == b"G00 J1=0 //\xd6\xd0\xce\xc4\r\n"
    assert protocol.line(text, "utf-8") == b"G00 J1=0 //\xe4\xb8\xad\xe6\x96\x87\r\n"


def test_line_names_the_character_gbk_cannot_carry() -> None:
    with pytest.raises(ValueError, match=r"'😀' at column 5 cannot be encoded in gbk"):
        protocol.line("G00 😀")
    assert protocol.line("G00 😀", "utf-8") == b"G00 \xf0\x9f\x98\x80\r\n"


def test_unknown_encoding_is_refused() -> None:
    with pytest.raises(ValueError, match="gbk, utf-8"):
        protocol.line("SVON=1", "latin-1")


# --- debug mode ---------------------------------------------------------------------------------


def test_servo_brake_and_clear_lines() -> None:
    assert protocol.servo(True) == b"SVON=1\r\n"
    assert protocol.servo(False) == b"SVON=0\r\n"
    assert protocol.brake_released(True) == b"SVBM=1\r\n"
    assert protocol.brake_released(False) == b"SVBM=0\r\n"
    assert protocol.clear_position() == b"CLR=ST_PUL\r\n"
    assert protocol.clear_alarm() == b"CLR=SV_ALM\r\n"


def test_jog_lines() -> None:
    assert protocol.jog(2, JogDirection.PLUS) == b"J2+\r\n"
    assert protocol.jog(6, JogDirection.MINUS) == b"J6-\r\n"
    assert protocol.jog(1, JogDirection.STOP) == b"J10\r\n"


@pytest.mark.parametrize("joint", [0, 7, -1, True, 2.0])
def test_jog_refuses_a_joint_outside_1_to_6(joint: object) -> None:
    with pytest.raises(ValueError, match="joint must be 1–6"):
        protocol.jog(joint, JogDirection.PLUS)  # type: ignore[arg-type]


def test_swing_lines() -> None:
    assert protocol.swing(3, positive=True) == b"J3>\r\n"
    assert protocol.swing(3, positive=False) == b"J3<\r\n"


def test_cartesian_jog_lines() -> None:
    sent = {
        protocol.cartesian_jog(axis, d)
        for axis in CartesianAxis
        for d in (JogDirection.PLUS, JogDirection.MINUS)
    }
    assert sent == {f"T{a}{s}\r\n".encode() for a in "XYZABC" for s in "+-"}
    assert protocol.cartesian_jog(CartesianAxis.X, JogDirection.PLUS) == b"TX+\r\n"


def test_a_cartesian_jog_has_no_stop_of_its_own() -> None:
    with pytest.raises(ValueError, match=r"stop_line\(\)"):
        protocol.cartesian_jog(CartesianAxis.Z, JogDirection.STOP)


def test_set_value_lines() -> None:
    assert protocol.set_value("VE", 1000) == b"P VE=1000\r\n"
    assert protocol.set_value("ac", 250000) == b"P AC=250000\r\n"
    assert protocol.set_value("CYCP1", 800000) == b"P CYCP1=800000\r\n"
    assert protocol.set_value("J1", 24000) == b"P J1=24000\r\n"
    assert protocol.set_value("J6", -1200) == b"P J6=-1200\r\n"


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("VX", 1, "not one of"),
        ("H2", 260, "not one of"),  # readable, not settable
        ("CYCP7", 1, "not one of"),
        ("VE", 1000.5, "integer"),
        ("VE", 1000.0, "integer"),
        ("VE", True, "integer"),
        ("VE", "1000", "integer"),
        ("VE", 0, "positive"),
        ("CYCP2", -5, "positive"),
    ],
)
def test_set_value_refuses(name: str, value: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        protocol.set_value(name, value)  # type: ignore[arg-type]


def test_query_lines() -> None:
    assert protocol.query("VE") == b"P=VE\r\n"
    assert protocol.query("h2") == b"P=H2\r\n"
    names = ["VE", "AC", "DE", *(f"CYCP{j}" for j in range(1, 7)), *(f"J{j}" for j in range(1, 7))]
    names += ["H0", "D1", "H2", "D3", "H4", "H5", "D6"]
    assert [protocol.query(n) for n in names] == [f"P={n}\r\n".encode() for n in names]
    with pytest.raises(ValueError, match="not one of"):
        protocol.query("V10")


def test_move_joints_absolute_from_a_sequence() -> None:
    assert (
        protocol.move_joints([10, 0, -90, 0, -90.0004, 0.25])
        == b"G00 J1=10.000 J2=0.000 J3=-90.000 J4=0.000 J5=-90.000 J6=0.250\r\n"
    )


def test_move_joints_accepts_a_teach_position_back() -> None:
    angles = [1.5, -2.25, -90.0, 0.0, -45.125, 180.0]
    assert protocol.move_joints(angles) == (format_teach_joint(angles) + "\r\n").encode()


def test_move_joints_from_a_mapping_in_joint_order_and_relative() -> None:
    assert protocol.move_joints({3: -45.5, 2: 4}) == b"G00 J2=4.000 J3=-45.500\r\n"
    assert protocol.move_joints({3: -45.5, 2: 4}, relative=True) == b"G00 J2'4.000 J3'-45.500\r\n"


def test_move_joints_never_writes_minus_zero() -> None:
    assert protocol.move_joints({1: -0.0001}) == b"G00 J1=0.000\r\n"


def test_move_linear_writes_the_g21_line_in_three_decimals() -> None:
    assert (
        protocol.move_linear(Pose(418.00049, -0.0001, 438.5, 0.0, 180.0, 0.0))
        == b"G21 X=418.000 Y=0.000 Z=438.500 A=0.000 B=180.000 C=0.000 D=0.000\r\n"
    )
    assert protocol.move_linear(Pose(1, 2, 3, 4, 5, 6, 7.5)).endswith(b"C=6.000 D=7.500\r\n")
    with pytest.raises(ValueError, match="Z must be a finite number"):
        protocol.move_linear(Pose(0.0, 0.0, float("nan"), 0.0, 0.0, 0.0))


@pytest.mark.parametrize(
    ("angles", "message"),
    [
        ([0, 0, 0, 0, 0], "all 6 joints"),
        ({}, "at least one"),
        ({7: 0.0}, "joint must be 1–6"),
        ([0, 0, float("nan"), 0, 0, 0], "J3 must be a finite number"),
        ({1: float("inf")}, "J1 must be a finite number"),
    ],
)
def test_move_joints_refuses(angles: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        protocol.move_joints(angles)  # type: ignore[arg-type]


def test_g07_lines() -> None:
    assert protocol.g07("VP", 20) == b"G07 VP=20\r\n"
    assert protocol.g07("_h0", 203.5) == b"G07 _h0=203.5\r\n"
    assert protocol.g07("VE", 250000.0) == b"G07 VE=250000\r\n"
    assert protocol.g07("UNIT", 0.1) == b"G07 UNIT=0.1\r\n"
    assert protocol.g07("vp", "V10") == b"G07 vp=V10\r\n"
    assert protocol.g07("GCM", 1) == b"G07 GCM=1\r\n"
    assert protocol.g07("P J1", 24000) == b"G07 P J1=24000\r\n"


@pytest.mark.parametrize(
    ("name", "value"), [("V P", 1), ("VP=", 1), ("", 1), ("VP", "1 2"), ("VP", float("nan"))]
)
def test_g07_refuses(name: str, value: object) -> None:
    with pytest.raises(ValueError, match="G07"):
        protocol.g07(name, value)  # type: ignore[arg-type]


def test_copyright_line() -> None:
    assert protocol.copyright() == b"G09 COPYRIGHT\r\n"


# --- slots --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "slot"),
    [
        ("T_5", Slot(SlotKind.RUN, 5)),
        ("t_120", Slot(SlotKind.RUN, 120)),
        ("T_0", Slot(SlotKind.RUN, 0)),
        ("ST", Slot(SlotKind.RUN, 0)),
        ("st", Slot(SlotKind.RUN, 0)),
        ("INI", Slot(SlotKind.PARAMETERS)),
        ("ini", Slot(SlotKind.PARAMETERS)),
        ("oq", Slot(SlotKind.HOMING)),
        (" OQ ", Slot(SlotKind.HOMING)),
    ],
)
def test_slot_parse(text: str, slot: Slot) -> None:
    assert Slot.parse(text) == slot


@pytest.mark.parametrize("text", ["T_121", "T_-1", "T_", "T5", "X", "", "WR=T_5"])
def test_slot_parse_refuses(text: str) -> None:
    with pytest.raises(ValueError, match="not a controller slot"):
        Slot.parse(text)


@pytest.mark.parametrize("k", [-1, 121, True, 1.0])
def test_run_slot_refuses_a_number_outside_0_to_120(k: object) -> None:
    with pytest.raises(ValueError, match="0–120"):
        Slot.run(k)  # type: ignore[arg-type]


def test_slot_wire_names() -> None:
    assert [Slot.run(0).wire_name, Slot.run(7).wire_name] == ["T_0", "T_7"]
    assert Slot.parameters().wire_name == "INI"
    assert Slot.homing().wire_name == "oq"
    assert str(Slot.parse("ST")) == "T_0"


# --- upload and read back -----------------------------------------------------------------------


def test_upload_header_counts_encoded_bytes_with_cr_lf() -> None:
    body = "// 抓取程序\nG00 J1=0\n"  # 17 characters; 19 with CR LF; 23 bytes in GBK; 27 in UTF-8
    sent = protocol.upload(Slot.run(5), "pick_and_place", body)
    assert sent == b"WR=T_5\r\npick_and_place\r\n23\r\n// \xd7\xa5\xc8\xa1\xb3\xcc\xd0\xf2\r\nG00 J1=0\r\n"
    sent_utf8 = protocol.upload(Slot.run(5), "pick_and_place", body, "utf-8")
    assert sent_utf8.startswith(b"WR=T_5\r\npick_and_place\r\n27\r\n// \xe6\x8a\x93")
    assert len(sent_utf8.split(b"\r\n", 3)[3]) == 27


def test_upload_of_the_vendor_parameter_file_gives_the_vendors_length() -> None:
    first, _name, length, body = vendor_parameter_ini().split(b"\r\n", 3)
    assert first.startswith(b"FILE=INI") and length.startswith(b"1546 ")
    sent = protocol.upload(Slot.parameters(), "Parameter.ini", body.decode("gbk").replace("\r\n", "\n"))
    assert sent == b"WR=INI\r\nParameter.ini\r\n1546\r\n" + body


def test_upload_normalises_every_line_end_of_a_str_body() -> None:
    sent = protocol.upload(Slot.homing(), "home", "a\rb\r\nc\nd")
    assert sent == b"WR=oq\r\nhome\r\n10\r\na\r\nb\r\nc\r\nd"


def test_upload_sends_a_bytes_body_as_is() -> None:
    assert protocol.upload(Slot.run(0), "x", b"a\nb") == b"WR=T_0\r\nx\r\n3\r\na\nb"


def test_upload_name_may_start_with_zero_since_file_mode_has_no_stop_rule() -> None:
    assert protocol.upload(Slot.run(1), "0.txt", "") == b"WR=T_1\r\n0.txt\r\n0\r\n"


@pytest.mark.parametrize(
    ("name", "body", "message"),
    [
        ("a\r\nb", "x", "file name"),
        ("", "x", "empty"),
        ("x", "G00\x18", "0x18 at offset 3"),
        ("x", b"G00\x18", "0x18 at offset 3"),
        ("x", "a\nG00 😀", "line 2, column 5"),
        ("名😀", "x", "file name"),
    ],
)
def test_upload_refuses(name: str, body: str | bytes, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        protocol.upload(Slot.run(1), name, body)


@pytest.mark.parametrize(
    ("slot", "wire"),
    [
        (Slot.run(0), b"WR=R,100\r\n"),
        (Slot.run(1), b"WR=H_1,100\r\n"),
        (Slot.run(120), b"WR=H_120,100\r\n"),
        (Slot.parameters(), b"WR=P,100\r\n"),
        (Slot.homing(), b"WR=Q,100\r\n"),
    ],
)
def test_read_back_requests(slot: Slot, wire: bytes) -> None:
    assert protocol.read_back(slot, 100) == wire


@pytest.mark.parametrize("n", [0, -5, True, 2.5])
def test_read_back_refuses_a_length_that_is_not_positive(n: object) -> None:
    with pytest.raises(ValueError, match="positive integer"):
        protocol.read_back(Slot.run(0), n)  # type: ignore[arg-type]
