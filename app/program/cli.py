"""`python -m app lint FILE…`: check program files from a shell, one finding a line or as JSON."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from app.command_line import display_language, json_text
from app.findings import Finding
from app.program.checker import check
from app.program.parser import parse_program
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.base import Kinematics
from app.robot.params.document import ParamDocument
from app.robot.params.model import ParameterError, RobotParameters

EXIT_OK = 0
EXIT_FINDINGS = 1  # an error (not only warnings) was found
EXIT_TROUBLE = 2  # a file that cannot be read, a parameter file that gives no parameters
ENCODINGS = ("gbk", "utf-8")


def register(sub: argparse._SubParsersAction) -> None:
    """Add `lint` to the subcommands of `python -m app`."""
    add_arguments(sub.add_parser("lint", help="check program files (findings P001–P023)"))


def main(argv: Sequence[str] | None = None) -> int:
    """Run as `python -m app lint` would, e.g. `main(["prog.txt", "--json"])`."""
    parser = argparse.ArgumentParser(prog="python -m app lint")
    add_arguments(parser)
    args = parser.parse_args(argv)
    return int(args.run(args))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE", help="program files (UTF-8 or GBK)")
    parser.add_argument("--params", metavar="INI", help="a Parameter.ini: check soft limits and reach too")
    parser.add_argument("--json", action="store_true", help="print a JSON list of the findings")
    parser.add_argument("--lang", choices=("en", "zh"), help="language of messages (default: the system's)")
    parser.add_argument(
        "--encoding",
        choices=ENCODINGS,
        default="gbk",
        help="encoding of an upload, for the header length (default: gbk, the controller's)",
    )
    parser.set_defaults(run=run_lint)


def default_lang() -> str:
    """The user's display language (Windows's, or the locale's elsewhere), as the window speaks it."""
    return display_language()


def decode(data: bytes) -> str:
    """UTF-8 where the bytes are strictly UTF-8 (a BOM dropped), else GBK (a file typed on a Chinese
    Windows); bytes GBK cannot read either become U+FFFD, which the checker then points at."""
    try:
        return data.decode("utf-8").removeprefix("\ufeff")
    except UnicodeDecodeError:
        return data.decode("gbk", "replace")


def run_lint(args: argparse.Namespace) -> int:
    lang = args.lang or default_lang()
    params: RobotParameters | None = None
    kinematics: Kinematics | None = None
    if args.params:
        params = _load_params(args.params, lang)
        if params is None:
            return EXIT_TROUBLE
        kinematics = make_kinematics(params)
    status = EXIT_OK
    results: list[tuple[str, list[Finding]]] = []
    for name in args.files:
        try:
            with open(name, "rb") as handle:
                data = handle.read()
        except OSError as error:
            print(_cannot_read(name, error, lang), file=sys.stderr)
            status = EXIT_TROUBLE
            continue
        findings = check(parse_program(decode(data)), params, kinematics, args.encoding)
        results.append((name, findings))
        if status == EXIT_OK and any(f.is_error for f in findings):
            status = EXIT_FINDINGS
    if args.json:
        listed = [f.to_json(name, lang) for name, findings in results for f in findings]
        print(json_text(listed))
    else:
        for name, findings in results:
            for finding in findings:
                print(finding.format(name, lang))
    return status


def _cannot_read(name: str, error: OSError, lang: str) -> str:
    reason = error.strerror or str(error)
    return f"{name}: 无法读取：{reason}" if lang == "zh" else f"{name}: cannot read: {reason}"


def _load_params(path: str, lang: str) -> RobotParameters | None:
    try:
        return ParamDocument.load(path).parameters()
    except OSError as error:
        print(_cannot_read(path, error, lang), file=sys.stderr)
    except ParameterError as error:
        if lang == "zh":
            print(f"{path}: 参数文件无法使用：{error}", file=sys.stderr)
        else:
            print(f"{path}: the parameter file gives no parameters: {error}", file=sys.stderr)
    return None
