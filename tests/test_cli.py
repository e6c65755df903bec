"""`python -m app` as a technician runs it: every subcommand is there and answers."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "app", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=60)  # fmt: skip


def test_help_lists_every_subcommand() -> None:
    out = _run("--help")
    assert out.returncode == 0
    for command in ("sim", "ports", "params", "kin", "lint"):
        assert command in out.stdout


def test_ports_always_offers_the_simulator() -> None:
    out = _run("ports")
    assert out.returncode == 0
    assert "sim://\tSimulated controller" in out.stdout


def test_lint_reports_a_full_width_colon_with_its_place(tmp_path) -> None:
    program = tmp_path / "loop.txt"
    program.write_bytes("G08 MOV V0=#2\r\nG08 LABEL1：\r\n".encode("gbk"))
    out = _run("lint", str(program))
    assert out.returncode == 1
    assert f"{program}:2:11: error P003" in out.stdout


def test_kin_fk_at_the_power_on_pose() -> None:
    out = _run("kin", "fk", "0", "0", "-90", "0", "-90", "0")
    assert out.returncode == 0
    assert out.stdout.split() == ["368.000", "0.000", "438.500", "0.000", "180.000", "0.000"]


def test_params_check_of_the_vendor_file_is_clean() -> None:
    out = _run("params", "check", str(ROOT / "app/resources/Parameter.ini"))
    assert out.returncode == 0, out.stdout
    assert out.stdout == ""
