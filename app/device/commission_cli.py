"""`python -m app params commission FILE --port URL`: a parameter file to a controller, as the window does it.

Check the file, connect, back up the controller's own file, show the changes by key (risky first), ask,
upload to INI, read back and compare byte for byte. Connection, JSON outcome and exit codes are those of
the transfer commands (transfer_cli); registered under `params` by `app/__main__.py`."""

from __future__ import annotations

import argparse
import os
import shlex
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from app.device import transfer_cli as transfer
from app.device.commissioning import (
    CommissionFailed,
    CommissionRefused,
    ControllerFileState,
    Prepared,
    commission,
    parameter_backup_folder,
    prepare_commissioning,
    wire_body,
)
from app.device.protocol import Slot
from app.device.slot_records import content_hash
from app.findings import Text
from app.robot.params.charset import shown
from app.robot.params.document import KeyChange, ParamDocument
from app.robot.params.risk import RiskyChange

COMMAND = "params commission"
CONFIRM_WORD = "YES"  # typed in full for risky changes: a reflex `y` must not turn a protection off

EXIT_HELP = f"""confirmation:
  Without --yes the changes are shown and "Upload? [y/N]" asked on the terminal; where a change is
  risky (a protection turned off, a motor direction flipped, pulses per revolution changed, a soft
  limit widened) a second question names each consequence and takes only {CONFIRM_WORD}. With no
  terminal (a script) nothing is uploaded unless --yes, which confirms every change, risky ones too.

exit codes:
  {transfer.EXIT_OK}  done: the controller holds FILE, verified by read-back (or held it already)
  {transfer.EXIT_FAILED}  FILE has errors (listed; nothing is sent), or commissioning failed: the message
     (--json: "state") says what the controller's parameter file is now: previous, new, other or
     unknown; the backup folder printed puts the previous file back with
     `python -m app restore FOLDER --only INI --port URL`
  {transfer.EXIT_USAGE}  usage: a bad argument, FILE cannot be read
  {transfer.EXIT_NO_CONTROLLER}  no controller: the port cannot be opened or nothing answers on it
  {transfer.EXIT_NOT_CONFIRMED}  not confirmed: nothing uploaded"""


def register(actions: argparse._SubParsersAction, data_folder: Callable[[], Path]) -> None:
    """Add `commission` to the `params` actions; the backups go under `data_folder()` by default."""
    parser = actions.add_parser(
        "commission",
        help="upload a parameter file to a controller: backup, diff, confirmation, verified by read-back",
        description="Check FILE, read the controller's own parameter file and keep it as a backup folder "
        "(DIR/backup-YYYYmmdd-HHMMSS, with the firmware line), show what changes by key (risky changes "
        "first, each with its consequence), then upload FILE to INI, read it back and compare byte for "
        "byte.",
        epilog=EXIT_HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("file", metavar="FILE", help="the Parameter.ini to commission")
    transfer._common(parser)
    parser.add_argument("--yes", action="store_true", help="do not ask (confirms risky changes too)")
    parser.add_argument(
        "--backup-dir",
        metavar="DIR",
        help="where the backup folder goes (default: parameter-backups in the user's data folder)",
    )
    parser.set_defaults(run=lambda args: run_commission(args, data_folder))


def run_commission(args: argparse.Namespace, data_folder: Callable[[], Path]) -> int:
    lang = transfer._lang(args)
    started = time.monotonic()
    try:
        new = _checked_file(args.file, args.encoding, lang)
    except transfer._Failure as failure:
        return transfer._early(args, COMMAND, failure, lang, started)
    backups = Path(args.backup_dir) if args.backup_dir else parameter_backup_folder(data_folder())

    def body(session: Any, run: transfer._Run) -> dict[str, Any]:
        from app.device.controller_parameters import read_firmware

        firmware = transfer._firmware(session, read_firmware)
        prepared: Prepared = transfer._outcome(prepare_commissioning(session, new, backups, firmware))
        run.progress.end()  # the changes and the question start on lines of their own, not after the bar
        previous = prepared.backup.bodies.get(Slot.parameters())
        data = wire_body(new, session.encoding)
        report: dict[str, Any] = {
            "file": args.file,
            "backup": str(prepared.backup.folder),
            "firmware": firmware,
            "changes": [_change_json(change, risk, run.lang) for change, risk in prepared.changes],
            "bytes": len(data),
            "sha256": content_hash(data),
        }
        if not run.json:
            _print_changes(prepared, run.lang)
        if data == previous:
            if not run.json:
                print(_ALREADY.pick(run.lang))
            return {**report, "uploaded": False, "verified": True}
        if not args.yes and not _confirmed(prepared.changes, run.lang):
            failure = transfer._Failure(transfer.EXIT_NOT_CONFIRMED, _NOT_CONFIRMED)
            failure.extra = {**report, "uploaded": False, "verified": False}  # type: ignore[attr-defined]
            raise failure
        try:
            transfer._outcome(commission(session, new, previous))
        except transfer._Failure as failure:
            run.progress.end()
            cause = failure.__cause__
            state = cause.state if isinstance(cause, CommissionFailed) else ControllerFileState.UNKNOWN
            # "uploaded": whether INI holds the new file now (null: not known), as `state` says in words.
            holds_new = None if state is ControllerFileState.UNKNOWN else state is ControllerFileState.NEW
            extra = {**report, "uploaded": holds_new, "verified": False, "state": state.value}
            failure.extra = {**getattr(failure, "extra", {}), **extra}  # type: ignore[attr-defined]
            # Where it still holds its previous file there is nothing to put back.
            if not run.json and state is not ControllerFileState.PREVIOUS:
                print(_restore_hint(prepared.backup.folder, args.port).pick(run.lang), file=sys.stderr)
            raise
        run.progress.end()
        if not run.json:
            print(_DONE.pick(run.lang).format(file=args.file, bytes=len(data)))
        return {**report, "uploaded": True, "verified": True}

    return transfer._main(args, COMMAND, body)


def _checked_file(path: str, encoding: str, lang: str) -> ParamDocument:
    """FILE read and checked before any port is opened: its errors printed on stderr."""
    try:
        new = ParamDocument.load(path)
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise transfer._Failure(
            transfer.EXIT_USAGE, Text(f"{path}: cannot read: {reason}", f"{path}：无法读取：{reason}")
        ) from exc
    try:
        wire_body(new, encoding)
    except CommissionRefused as refused:
        for finding in refused.findings:
            print(finding.format(path, lang), file=sys.stderr)
        text = Text(f"{path}: {refused.text.en}", f"{path}：{refused.text.zh}")
        failure = transfer._Failure(transfer.EXIT_FAILED, text)
        listed = [f.to_json(path, lang) for f in refused.findings]
        failure.extra = {"findings": listed}  # type: ignore[attr-defined]
        raise failure from refused
    return new


# --- the terminal ---------------------------------------------------------------------------------
_ALREADY = Text(
    "the controller already holds this parameter file, byte for byte: nothing uploaded",
    "控制器已保存完全相同的参数文件：未上传",
)
_NOT_CONFIRMED = Text(
    "not confirmed: nothing uploaded (--yes to upload without asking)",
    "未确认：未上传（使用 --yes 可不经询问直接上传）",
)
_DONE = Text(
    "uploaded and verified: the controller holds {file} ({bytes} bytes, read back byte for byte)",
    "已上传并校验：控制器已保存 {file}（{bytes} 字节，逐字节读回一致）",
)
_MISSING = Text("(missing)", "（缺失）")
_BACKUP = Text("backup of the controller's parameter file: {folder}", "控制器参数文件的备份：{folder}")
_NO_VALUE_CHANGES = Text(
    "no value changes (only comments or layout differ)", "没有数值变化（仅注释或格式不同）"
)


def _side(value: str | None, lang: str) -> str:
    return _MISSING.pick(lang) if value is None else shown(value)


def _change_json(change: KeyChange, risk: RiskyChange | None, lang: str) -> dict[str, Any]:
    return {
        "key": change.key,
        "old": None if change.old is None else shown(change.old),
        "new": None if change.new is None else shown(change.new),
        "risky": risk is not None,
        "risk": None if risk is None else risk.kind.value,
        "consequence": None if risk is None else risk.consequence.pick(lang),
    }


def _print_changes(prepared: Prepared, lang: str) -> None:
    print(_BACKUP.pick(lang).format(folder=prepared.backup.folder))
    count = len(prepared.changes)
    risky = sum(1 for _, risk in prepared.changes if risk is not None)
    summary = Text(f"{count} change(s), {risky} risky:", f"{count} 处变化，其中 {risky} 处有风险：")
    print((summary if count else _NO_VALUE_CHANGES).pick(lang))
    for change, risk in prepared.changes:
        mark = "!" if risk is not None else " "
        print(f"  {mark} {change.key}: {_side(change.old, lang)} -> {_side(change.new, lang)}")
        if risk is not None:
            print(f"      {risk.consequence.pick(lang)}")


def _confirmed(changes: list[tuple[KeyChange, RiskyChange | None]], lang: str) -> bool:
    """Ask on the terminal: y to upload, and the full word for risky changes. No terminal is no answer."""
    if not sys.stdin.isatty():
        return False
    if _ask(Text("Upload? [y/N] ", "上传？[y/N] "), lang).lower() not in ("y", "yes", "是"):
        return False
    risky = [risk for _, risk in changes if risk is not None]
    if not risky:
        return True
    sys.stderr.write(Text("These changes are risky:\n", "以下变化有风险：\n").pick(lang))
    for risk in risky:
        sys.stderr.write(f"  {risk.consequence.pick(lang)}\n")
    question = Text(f"Type {CONFIRM_WORD} to upload them: ", f"输入 {CONFIRM_WORD} 以上传这些变化：")
    return _ask(question, lang) == CONFIRM_WORD


def _ask(question: Text, lang: str) -> str:
    sys.stderr.write(question.pick(lang))
    sys.stderr.flush()
    return sys.stdin.readline().strip()


def _restore_hint(folder: Path, port: str) -> Text:
    # Quoted for the shell it is pasted into: a data folder under "C:\Users\Li Wei", a URL with `&`.
    command = _command_line(["python", "-m", "app", "restore", str(folder), "--only", "INI", "--port", port])
    return Text(
        f"the previous parameter file is kept in {folder}; to put it back: {command}",
        f"原来的参数文件保存在 {folder}；恢复方法：{command}",
    )


def _command_line(words: list[str]) -> str:
    if os.name == "nt":
        return subprocess.list2cmdline(words)
    return shlex.join(words)
