"""File mode (protocol.md section 4): uploads, read-back, headers, the timeout, the state folder."""

from __future__ import annotations

from pathlib import Path

import pytest
import serial
from sim_wire import (
    FILE,
    IDLE,
    debug,
    joints_of,
    lines,
    mode_of,
    open_sim,
    read_back,
    received,
    teach,
    upload,
    vendor_body,
    vendor_value,
    with_values,
)

PROGRAM = "G00 J1=10 J2=0 J3=-90 J4=0 J5=-90 J6=0 //移动到起点\r\nG06 T=500 //等待半秒\r\n".encode("gbk")


def test_upload_and_read_back_a_program_with_a_chinese_comment(sim: serial.SerialBase) -> None:
    assert upload(sim, "T_5", PROGRAM, "取放".encode("gbk")) == ["OK"]
    assert read_back(sim, f"H_5,{len(PROGRAM)}") == PROGRAM
    assert read_back(sim, "H_5,10") == PROGRAM[:10]
    assert read_back(sim, "H_5,100000") == PROGRAM  # min(n, stored length), nothing more


@pytest.mark.parametrize(("target", "asked"), [("ST", "R"), ("wr_lower", "R"), ("T_0", "H_0"),
                                                  ("oq", "Q"), ("OQ", "Q"), ("T_120", "H_120")])  # fmt: skip
def test_slot_names_and_their_read_back_requests(sim: serial.SerialBase, target: str, asked: str) -> None:
    body = f"G00 J1=1 //{target}\r\n".encode()
    if target == "wr_lower":
        sim.write(bytes([FILE]) + b"wr=st\r\nx\r\n" + str(len(body)).encode() + b"\r\n" + body)
        assert lines(sim) == ["OK"]
        sim.write(bytes([IDLE]))
    else:
        assert upload(sim, target, body) == ["OK"]
    assert read_back(sim, f"{asked},1000") == body


def test_the_parameter_file_reads_back_as_the_vendors_body_at_first(sim: serial.SerialBase) -> None:
    body = vendor_body()
    assert read_back(sim, f"P,{len(body)}") == body
    assert read_back(sim, "Q,100") == b""  # an empty homing slot sends nothing


def test_a_parameter_file_takes_effect_when_stored(sim: serial.SerialBase) -> None:
    debug(sim, "G00 J2=50")
    sim.controller.advance(10.0)
    sim.write(bytes([IDLE]))
    new = with_values(vendor_body(), _sIRQ=0, _sLp1=45, _vp=20, _j1pul=640000)
    assert upload(sim, "INI", new) == ["OK"]
    assert read_back(sim, f"P,{len(new)}") == new
    debug(sim, "P=VE", "P=CYCP1")
    assert lines(sim) == [f"VE={vendor_value('_vpp') * 20 / 100:.0f}", "CYCP1=640000"]
    assert joints_of(teach(sim))[1] == pytest.approx(50.0)  # the position is kept
    sim.write(b"G00 J2=46\r\n")
    assert lines(sim) == ["ALM LIMIT J2+"]  # the new limit is enforced


def test_unreadable_keys_of_a_new_parameter_file_keep_their_old_values(sim: serial.SerialBase) -> None:
    new = vendor_body().replace(b"_vp=10;", b"_vp=abc;").replace(b"_sIRQ=1", b"_sIRQ=0")
    assert upload(sim, "INI", new) == ["OK"]
    debug(sim, "P=VE", "G00 J3=31")
    assert lines(sim) == ["VE=10000", "ALM LIMIT J3+"]


@pytest.mark.parametrize("first", [b"WR=T_121", b"WR=FOO", b"XX=T_1", b"hello", b"WR=H_5,abc", b"0"])
def test_a_first_line_that_names_no_slot_is_refused_at_once(sim: serial.SerialBase, first: bytes) -> None:
    sim.write(bytes([FILE]) + first + b"\r\n")
    assert lines(sim) == ["ERR header"]
    assert upload(sim, "T_1", b"G00 J1=1\r\n") == ["OK"]  # the next transfer is fine


def test_a_length_that_is_not_a_number_is_refused(sim: serial.SerialBase) -> None:
    sim.write(bytes([FILE]) + b"WR=T_1\r\nname\r\n12a\r\n")
    assert lines(sim) == ["ERR header"]


def test_header_comments_are_allowed_as_in_the_vendors_files(sim: serial.SerialBase) -> None:
    body = b"G00 J1=1\r\n"
    header = b"WR=T_2 //slot\r\nname //n\r\n" + str(len(body)).encode() + b" //len\r\n"
    sim.write(bytes([FILE]) + header + body)
    assert lines(sim) == ["OK"]


def test_the_length_rule_counts_bytes_exactly(sim: serial.SerialBase) -> None:
    sim.write(bytes([FILE]) + b"WR=T_3\r\nname\r\n5\r\n")
    sim.write(b"ab\r\n")
    assert lines(sim) == []
    sim.write(b"c")
    assert lines(sim) == ["OK"]
    assert read_back(sim, "H_3,100") == b"ab\r\nc"


def test_inside_a_body_every_byte_belongs_to_it(sim: serial.SerialBase) -> None:
    body = b"0\r\n.\x05\x10\x13x"
    sim.write(bytes([FILE]) + b"WR=T_4\r\nname\r\n" + str(len(body)).encode() + b"\r\n" + body)
    assert lines(sim) == ["OK"]
    assert read_back(sim, "H_4,100") == body


def test_idle_during_a_transfer_takes_effect_after_its_ok(sim: serial.SerialBase) -> None:
    sim.write(bytes([FILE]) + b"WR=T_6\r\n" + bytes([IDLE]) + b"name\r\n3\r\nabc")
    assert lines(sim) == ["OK"]
    assert mode_of(sim) == IDLE


def test_a_body_that_stops_arriving_is_dropped_and_the_slot_keeps_its_file(sim: serial.SerialBase) -> None:
    assert upload(sim, "T_7", PROGRAM) == ["OK"]
    sim.write(bytes([FILE]) + b"WR=T_7\r\nnew\r\n100\r\nG00 J1=")
    sim.controller.advance(1.9)
    assert lines(sim) == []
    sim.write(b"5")  # a byte restarts the 2 s
    sim.controller.advance(1.9)
    assert lines(sim) == []
    sim.controller.advance(0.1)
    assert lines(sim) == ["ERR timeout"]
    sim.write(b"WR=H_7,1000\r\n")  # still in file mode
    assert received(sim) == PROGRAM


def test_a_header_that_stops_arriving_times_out_too(sim: serial.SerialBase) -> None:
    sim.write(bytes([FILE]) + b"WR=T_8\r\nna")
    sim.controller.advance(2.0)
    assert lines(sim) == ["ERR timeout"]


def test_a_disconnect_in_mid_upload_leaves_the_slot_intact(state_dir: Path) -> None:
    first = open_sim(state_dir)
    assert upload(first, "T_9", PROGRAM) == ["OK"]
    first.close()
    header = bytes([FILE]) + b"WR=T_9\r\nnew\r\n200\r\n"
    cut = open_sim(state_dir, disconnect_after=len(header) + 20)
    with pytest.raises(serial.SerialException):
        cut.write(header + b"G00 J1=20 " * 20)
    with pytest.raises(serial.SerialException):
        cut.read(1)
    cut.controller.advance(3.0)  # the controller drops the unfinished body
    cut.close()
    again = open_sim(state_dir)
    assert read_back(again, "H_9,1000") == PROGRAM
    again.close()


def test_slots_parameters_and_position_survive_a_restart(state_dir: Path) -> None:
    first = open_sim(state_dir)
    assert upload(first, "T_10", PROGRAM) == ["OK"]
    assert upload(first, "oq", b"G06 REPOS=J1\r\n") == ["OK"]
    assert upload(first, "INI", with_values(vendor_body(), _sIRQ=0, _sLp0=20)) == ["OK"]
    debug(first, "G00 J1=15 J2=-20")
    first.controller.advance(10.0)
    taught = teach(first)
    first.close()

    second = open_sim(state_dir)
    assert read_back(second, "H_10,1000") == PROGRAM
    assert read_back(second, "Q,1000") == b"G06 REPOS=J1\r\n"
    debug(second)
    assert teach(second) == taught
    second.write(b"G00 J1=21\r\n")
    assert lines(second) == ["ALM LIMIT J1+"]
    second.close()


def test_without_a_state_folder_nothing_survives() -> None:
    first = open_sim()
    assert upload(first, "T_11", PROGRAM) == ["OK"]
    first.close()
    second = open_sim()
    assert read_back(second, "H_11,1000") == b""
    second.close()
