"""`python -m app kin fk|ik`: what a technician types and reads."""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import pytest

from app.resources import vendor_parameter_ini
from app.robot.kinematics import available_backends, cli

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too


def run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="app")
    cli.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(argv)
    return int(args.run(args))


def variant(tmp_path: Path, old: bytes, new: bytes) -> Path:
    data = vendor_parameter_ini()
    assert old in data
    path = tmp_path / "Parameter.ini"
    path.write_bytes(data.replace(old, new))
    return path


def test_fk_prints_x_y_z_a_b_c(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["kin", "fk", "0", "0", "-90", "0", "-90", "0"]) == 0
    assert capsys.readouterr().out == "368.000 0.000 438.500 0.000 180.000 0.000\n"


@pytest.mark.parametrize("backend", ["numpy", "pinocchio"])
def test_fk_json_names_the_backend(capsys: pytest.CaptureFixture[str], backend: str) -> None:
    if backend not in available_backends():
        pytest.skip("the pinocchio backend does not import here")
    assert run(["kin", "fk", "0", "0", "-90", "0", "-90", "0", "--json", "--backend", backend]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["backend"] == backend
    assert {k: data[k] for k in "xyzabc"} == pytest.approx(
        {"x": 368.0, "y": 0.0, "z": 438.5, "a": 0.0, "b": 180.0, "c": 0.0}, abs=1e-9
    )


def test_ik_of_the_power_on_pose_prints_its_angles(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["kin", "ik", "368", "0", "438.5", "0", "180", "0"]) == 0
    assert capsys.readouterr().out == "0.000 0.000 -90.000 0.000 -90.000 0.000\n"


def test_ik_answer_goes_back_through_fk(capsys: pytest.CaptureFixture[str]) -> None:
    assert (
        run(
            [
                "kin",
                "ik",
                "300",
                "-100",
                "400",
                "-10",
                "150",
                "-30",
                "--seed",
                "0",
                "0",
                "-90",
                "0",
                "-90",
                "0",
            ]
        )
        == 0
    )
    angles = capsys.readouterr().out.split()
    assert len(angles) == 6 and all(len(a.split(".")[1]) == 3 for a in angles)
    assert run(["kin", "fk", *angles]) == 0
    pose = [float(v) for v in capsys.readouterr().out.split()]
    assert pose == pytest.approx([300.0, -100.0, 400.0, -10.0, 150.0, -30.0], abs=0.02)


def test_ik_seed_picks_the_solution(capsys: pytest.CaptureFixture[str]) -> None:
    # The same flange pose with J6 at 300° or at −60°: the seed decides.
    assert run(["kin", "fk", "10", "20", "-70", "30", "-50", "300"]) == 0
    pose = capsys.readouterr().out.split()
    for seed_j6, expected in (("290", 300.0), ("-50", -60.0)):
        assert run(["kin", "ik", *pose, "--seed", "10", "20", "-70", "30", "-50", seed_j6]) == 0
        assert float(capsys.readouterr().out.split()[5]) == pytest.approx(expected, abs=0.01)


def test_unreachable_exits_1_with_the_residual(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["kin", "ik", "2000", "0", "0", "0", "180", "0"]) == cli.EXIT_UNREACHABLE
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("unreachable: ")
    assert " mm " in captured.err and "°" in captured.err


def test_unreachable_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["kin", "ik", "2000", "0", "0", "0", "180", "0", "--json"]) == cli.EXIT_UNREACHABLE
    data = json.loads(capsys.readouterr().out)
    assert data["joints"] is None and data["position_error_mm"] > 1000.0


def test_params_file_changes_the_model(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = variant(tmp_path, b"_d6=40;", b"_d6=100;")
    assert run(["kin", "fk", "0", "0", "-90", "0", "-90", "0", "--params", str(path)]) == 0
    assert capsys.readouterr().out == "368.000 0.000 378.500 0.000 180.000 0.000\n"


def test_missing_params_file_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "nope.ini"
    assert run(["kin", "fk", "0", "0", "0", "0", "0", "0", "--params", str(missing)]) == cli.EXIT_BAD_INPUT
    assert str(missing) in capsys.readouterr().err


def test_unreadable_value_exits_2_naming_the_key(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = variant(tmp_path, b"_h2=260;", b"_h2=abc;")
    assert (
        run(["kin", "ik", "368", "0", "438.5", "0", "180", "0", "--params", str(path)]) == cli.EXIT_BAD_INPUT
    )
    assert "_h2" in capsys.readouterr().err


def test_too_few_angles_is_a_usage_error(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_info:
        run(["kin", "fk", "1", "2", "3"])
    assert exit_info.value.code == 2
    assert "J4, J5, J6" in capsys.readouterr().err


def test_python_m_app_kin_fk_takes_negative_angles() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "app", "kin", "fk", "0", "0", "-90", "0", "-90", "0"],
        capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert out.stdout == "368.000 0.000 438.500 0.000 180.000 0.000\n"
