"""Program files on disk: encodings, line ends and the FILE= header kept through open and save."""

from __future__ import annotations

from dataclasses import replace

import pytest

from app.program.header import HeaderKind
from app.program.program_file import (
    MAX_PROGRAM_BYTES,
    FileTooLarge,
    LineEnd,
    ProgramFile,
    UndecodableFile,
    UnencodableCharacter,
    load,
)

BODY = ["// 取料程序", "G00 J1=10 J2=-20", "G06 T=500", "G08 END", ""]  # the last: a final line end


def _file(encoding: str, header: bool, eol: str, bom: bool = False) -> bytes:
    body = eol.join(BODY).encode(encoding)
    head = b""
    if header:
        length = len("\r\n".join(BODY).encode(encoding))  # as uploaded: CR LF line ends
        head = f"FILE=T_5{eol}pick{eol}{length}{eol}".encode(encoding)
    return (b"\xef\xbb\xbf" if bom else b"") + head + body


@pytest.mark.parametrize("encoding", ["gbk", "utf-8"])
@pytest.mark.parametrize("header", [False, True])
@pytest.mark.parametrize("eol", ["\r\n", "\n"])
def test_a_file_round_trips_byte_for_byte(tmp_path, encoding, header, eol) -> None:
    data = _file(encoding, header, eol)
    path = tmp_path / "p.txt"
    path.write_bytes(data)
    program = load(path)
    assert program.encoding == encoding
    assert program.line_end is (LineEnd.CRLF if eol == "\r\n" else LineEnd.LF)
    assert program.text == "\n".join(BODY)  # no header in the text, `\n` line ends
    assert (program.slot, program.name) == (("T_5", "pick") if header else (None, ""))
    assert program.to_bytes() == data
    program.save(tmp_path / "copy.txt")
    assert (tmp_path / "copy.txt").read_bytes() == data


def test_a_utf8_bom_is_kept() -> None:
    data = _file("utf-8", True, "\r\n", bom=True)
    program = ProgramFile.from_bytes(data)
    assert program.bom and program.slot == "T_5"
    assert program.to_bytes() == data


def test_the_header_length_is_recomputed_after_an_edit() -> None:
    program = ProgramFile.from_bytes(b"wr=oq // homing\r\nhome\r\n999\r\nG06 REPOS=J1\r\n")
    assert (program.slot, program.name, program.header_kind) == ("OQ", "home", HeaderKind.WR)
    edited = replace(program, text="G06 REPOS=J1\nG06 REPOS=J2\n")
    assert edited.to_bytes() == b"wr=oq // homing\r\nhome\r\n28\r\nG06 REPOS=J1\r\nG06 REPOS=J2\r\n"
    assert edited.body_length() == len(b"G06 REPOS=J1\r\nG06 REPOS=J2\r\n") == len(edited.body_bytes())


def test_an_lf_file_states_the_length_the_upload_sends() -> None:
    program = ProgramFile.from_bytes(b"FILE=T_1\nx\n0\n\xd6\xd0\n")  # GBK 中, LF line ends
    assert program.to_bytes() == b"FILE=T_1\nx\n4\n\xd6\xd0\n"  # two bytes and CR LF


def test_a_new_header_is_written_where_the_slot_or_name_changes() -> None:
    program = ProgramFile.from_bytes(b"G06 T=1\r\n")
    assert not program.has_header and program.encoding == "gbk"
    assert replace(program, slot="OQ", name="home").to_bytes() == b"FILE=oq\r\nhome\r\n9\r\nG06 T=1\r\n"
    headed = ProgramFile.from_bytes(b"FILE=T_1\r\nold\r\n9\r\nG06 T=1\r\n")
    assert replace(headed, name="new").to_bytes() == b"FILE=T_1\r\nnew\r\n9\r\nG06 T=1\r\n"
    assert replace(headed, slot=None).to_bytes() == b"G06 T=1\r\n"


def test_a_change_of_encoding_changes_the_bytes() -> None:
    program = ProgramFile.from_bytes("// 中\r\n".encode("gbk"))
    assert program.encoding == "gbk"
    assert replace(program, encoding="utf-8").to_bytes() == "// 中\r\n".encode()


def test_a_character_the_encoding_lacks_is_refused_naming_its_place(tmp_path) -> None:
    path = tmp_path / "p.txt"
    path.write_bytes(b"before")
    program = ProgramFile(text="G00 J1=0\n// caf\u00e9 \U0001f600\n", encoding="gbk", slot="T_2", name="n")
    with pytest.raises(UnencodableCharacter) as caught:
        program.save(path)
    assert (caught.value.line, caught.value.col, caught.value.char) == (2, 9, "\U0001f600")
    assert "line 2, column 9" in caught.value.message.en and "第 2 行第 9 列" in caught.value.message.zh
    assert path.read_bytes() == b"before"  # nothing written
    assert not list(tmp_path.glob("*.tmp")) and not list(tmp_path.glob(".*.tmp"))
    with pytest.raises(UnencodableCharacter) as in_name:
        replace(program, text="", name="n\U0001f600").to_bytes()
    assert in_name.value.line == 0 and "name" in in_name.value.message.en


def test_an_undecodable_file_is_a_clear_error(tmp_path) -> None:
    path = tmp_path / "p.txt"
    path.write_bytes(b"G00 J1=0\r\n// \xff\xfe\xff\r\n")  # neither GBK nor UTF-8
    with pytest.raises(UndecodableFile) as caught:
        load(path)
    assert (caught.value.line, caught.value.col) == (2, 4)
    assert "0xFF" in caught.value.message.en and "line 2, column 4" in caught.value.message.en
    with pytest.raises(UndecodableFile):
        load(path, encoding="utf-8")
    gbk = "中文".encode("gbk")
    with pytest.raises(UndecodableFile):
        ProgramFile.from_bytes(gbk, "utf-8")  # a file read in the encoding the user chose


def test_a_huge_file_is_refused_before_it_is_read(tmp_path) -> None:
    path = tmp_path / "big.txt"
    path.write_bytes(b"G06 T=1\r\n" * (MAX_PROGRAM_BYTES // 9 + 1))
    with pytest.raises(FileTooLarge):
        load(path)


def test_mixed_line_ends_take_the_most_used() -> None:
    program = ProgramFile.from_bytes(b"a\r\nb\nc\r\n")
    assert program.line_end is LineEnd.CRLF and program.text == "a\nb\nc\n"
    assert program.to_bytes() == b"a\r\nb\r\nc\r\n"
