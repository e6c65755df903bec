"""`python -m app params check|set|diff`: check, change and compare Parameter.ini files from a shell."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from app.command_line import display_language
from app.findings import Text
from app.robot.params.atomic_file import ReadOnlyFile
from app.robot.params.charset import ENCODINGS, shown
from app.robot.params.document import ParamDocument, diff
from app.robot.params.validate import validate

EXIT_OK = 0
EXIT_FINDINGS = 1  # check: an error found; set: refused; diff: the files differ
EXIT_TROUBLE = 2  # a file that cannot be read or written, a malformed argument


def register(sub: argparse._SubParsersAction) -> argparse._SubParsersAction:
    """Add `params` with its actions to the subcommands of `python -m app`; returns the actions, to which
    `app/__main__.py` adds those of other rooms (`commission` talks to a controller: app/device)."""
    parser = sub.add_parser("params", help="check, change, compare and commission Parameter.ini files")
    return add_actions(parser)


def main(argv: Sequence[str] | None = None) -> int:
    """Run one action as `python -m app params` would, e.g. `main(["check", "Parameter.ini"])`."""
    parser = argparse.ArgumentParser(prog="python -m app params")
    add_actions(parser)
    args = parser.parse_args(argv)
    return int(args.run(args))


def add_actions(parser: argparse.ArgumentParser) -> argparse._SubParsersAction:
    actions = parser.add_subparsers(dest="params_action", metavar="ACTION", required=True)

    check = actions.add_parser("check", help="report the findings of a parameter file (R001–R013)")
    check.add_argument("file", help="the Parameter.ini to check")
    check.add_argument("--json", action="store_true", help="print the findings as a JSON list")
    _common(check)
    check.set_defaults(run=run_check)

    change = actions.add_parser("set", help="change values, keeping everything else byte for byte")
    change.add_argument("file", help="the Parameter.ini to change")
    change.add_argument("assignments", nargs="+", metavar="KEY=VALUE", help="e.g. _vp=20 _sLp1=95")
    change.add_argument("-o", "--output", help="write the result here instead of over FILE")
    change.add_argument("--add", action="store_true", help="append keys the file does not define")
    _common(change)
    change.set_defaults(run=run_set)

    compare = actions.add_parser("diff", help="what differs between two parameter files, by key")
    compare.add_argument("old", help="the first file")
    compare.add_argument("new", help="the second file")
    compare.add_argument("--json", action="store_true", help="print a JSON list of {key, old, new}")
    _common(compare)
    compare.set_defaults(run=run_diff)
    return actions


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--lang", choices=("en", "zh"), help="language of messages (default: the system's)")
    parser.add_argument("--encoding", choices=ENCODINGS, help="encoding of the file(s) (default: detect)")


def default_lang() -> str:
    """The user's display language (Windows's, or the locale's elsewhere), as the window speaks it."""
    return display_language()


# --- actions -------------------------------------------------------------------------------------
def run_check(args: argparse.Namespace) -> int:
    lang = args.lang or default_lang()
    doc = _load(args.file, args.encoding, lang)
    if doc is None:
        return EXIT_TROUBLE
    findings = validate(doc)
    if args.json:
        print(json.dumps([f.to_json(args.file, lang) for f in findings], indent=2))
    else:
        for finding in findings:
            print(finding.format(args.file, lang))
    return EXIT_FINDINGS if any(f.is_error for f in findings) else EXIT_OK


def run_set(args: argparse.Namespace) -> int:
    lang = args.lang or default_lang()
    assignments = []
    for item in args.assignments:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            _say(Text(en=f"not KEY=VALUE: {item!r}", zh=f"格式应为 参数=值：{item!r}"), lang)
            return EXIT_TROUBLE
        assignments.append((key.strip(), value))
    doc = _load(args.file, args.encoding, lang)
    if doc is None:
        return EXIT_TROUBLE
    changes = []
    for key, value in assignments:
        old = doc.get(key)
        try:
            if doc.get(key) is None and args.add:
                doc.add(key, value)
            else:
                doc.set(key, value)
        except KeyError:
            hint = Text(
                en=f"{key} is not in {args.file} (--add appends it)",
                zh=f"{args.file} 中没有 {key}（--add 可追加）",
            )
            _say(hint, lang)
            return EXIT_FINDINGS
        except ValueError as error:
            _say(Text(en=f"{key}: {error}", zh=f"{key}：{error}"), lang)
            return EXIT_FINDINGS
        changes.append((key, old, doc.get(key)))
    errors = [f for f in validate(doc) if f.is_error]
    if errors:
        for finding in errors:
            print(finding.format(args.file, lang))
        _say(Text(en=f"not saved: the result would have {len(errors)} error(s); {args.file} is unchanged",
                  zh=f"未保存：结果将有 {len(errors)} 个错误；{args.file} 未改动"), lang)  # fmt: skip
        return EXIT_FINDINGS
    out = args.output or args.file
    try:
        doc.save(out)
    except ReadOnlyFile:
        _say(Text(en=f"{out}: the file is read-only; nothing was written (save with -o to another file)",
                  zh=f"{out}：文件为只读，未写入任何内容（可用 -o 另存为其他文件）"), lang)  # fmt: skip
        return EXIT_TROUBLE
    except OSError as error:
        _say(Text(en=f"{out}: cannot write ({error.strerror or error})",
                  zh=f"{out}：无法写入（{error.strerror or error}）"), lang)  # fmt: skip
        return EXIT_TROUBLE
    for key, old, new in changes:
        print(f"{key}: {_side(old, lang)} -> {_side(new, lang)}")
    return EXIT_OK


def run_diff(args: argparse.Namespace) -> int:
    lang = args.lang or default_lang()
    old = _load(args.old, args.encoding, lang)
    new = _load(args.new, args.encoding, lang)
    if old is None or new is None:
        return EXIT_TROUBLE
    changes = diff(old, new)
    if args.json:
        rows = [{"key": c.key, "old": _json_side(c.old), "new": _json_side(c.new)} for c in changes]
        print(json.dumps(rows, indent=2))
    else:
        for c in changes:
            print(f"{c.key}: {_side(c.old, lang)} -> {_side(c.new, lang)}")
    return EXIT_FINDINGS if changes else EXIT_OK


# --- helpers -------------------------------------------------------------------------------------
def _load(path: str, encoding: str | None, lang: str) -> ParamDocument | None:
    try:
        return ParamDocument.load(path, encoding)
    except OSError as error:
        reason = error.strerror or str(error)
        _say(Text(en=f"{path}: cannot read the file ({reason})", zh=f"{path}：无法读取文件（{reason}）"),
             lang)  # fmt: skip
        return None


def _say(text: Text, lang: str) -> None:
    print(text.pick(lang), file=sys.stderr)


def _side(value: str | None, lang: str) -> str:
    if value is None:
        return Text(en="(missing)", zh="（缺失）").pick(lang)
    return shown(value)


def _json_side(value: str | None) -> str | None:
    return None if value is None else shown(value)
