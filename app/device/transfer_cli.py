"""Command-line subcommands for integrators: `upload`, `read`, `backup` and `restore` of controller slots.

Each opens a Session on `--port` exactly as the window does (a serial port, socket://host:port, sim://),
runs one job, and ends with an exit code a production-line script can test (EXIT_HELP below)."""

from __future__ import annotations

import argparse
import contextlib
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from app.command_line import display_language, json_text
from app.device import conventions
from app.device.events import JobProgress, SessionEvent
from app.device.jobs import Job, JobCancelled, JobFailed
from app.device.protocol import Slot, SlotKind
from app.findings import Text

EXIT_OK = 0
EXIT_FAILED = 1  # the operation failed: refused by the controller, a verification mismatch, a lost line
EXIT_USAGE = 2  # a bad argument, a file that cannot be read, a backup folder that is not valid
EXIT_NO_CONTROLLER = 3  # the port cannot be opened, or nothing answers 0x05 there
EXIT_CHECK_ERRORS = 4  # upload: the checker reports errors in the program (see --force)
EXIT_NOT_CONFIRMED = 5  # restore: not confirmed (no --yes, and no terminal to ask on, or answered no)

EXIT_HELP = """exit codes:
  0  done (an upload or restore verified by read-back)
  1  failed: the controller refused, verification found a difference, the connection was lost
  2  usage: bad argument, unreadable file, invalid or changed backup folder
  3  no controller: the port cannot be opened or nothing answers on it
  4  upload refused: the checker reports errors in the program (--force uploads anyway)
  5  restore not confirmed (--yes, or answer y on a terminal)"""

_CONNECT_TIMEOUT_S = 10.0
_MODE_TIMEOUT_S = 3.0
_JOB_TIMEOUT_S = 600.0  # a backup of every slot at the line rate; the job's own timeouts end it sooner


class _Failure(Exception):
    """Ends a subcommand with `code` and `text` on stderr (or in the JSON object)."""

    def __init__(self, code: int, text: Text) -> None:
        super().__init__(text.en)
        self.code = code
        self.text = text


def register(sub: argparse._SubParsersAction) -> None:
    formatter = argparse.RawDescriptionHelpFormatter
    upload = sub.add_parser(
        "upload",
        help="upload a program to a controller slot, verified by read-back",
        description="Upload FILE to a slot (a FILE=/WR= header in it is stripped; its length is computed), "
        "then read it back and compare byte for byte. The program is checked first, against the "
        "controller's own parameter file (or --params): errors refuse it.",
        epilog=EXIT_HELP,
        formatter_class=formatter,
    )
    upload.add_argument("file", metavar="FILE")
    _common(upload)
    upload.add_argument("--slot", required=True, help="T_0 … T_120, ST (= T_0) or oq")
    upload.add_argument("--name", help="the file name line (default: the header's, else the file's stem)")
    upload.add_argument("--force", action="store_true", help="upload even where the checker reports errors")
    upload.add_argument(
        "--params",
        metavar="INI",
        help="check soft limits and reach against this Parameter.ini (default: the controller's own, read "
        "once connected)",
    )
    upload.set_defaults(run=run_upload)

    read = sub.add_parser(
        "read",
        help="read a controller slot",
        description="Read a slot's stored body (written to --out, else to standard output).",
        epilog=EXIT_HELP,
        formatter_class=formatter,
    )
    _common(read)
    read.add_argument("--slot", required=True, help="T_0 … T_120, ST, oq or INI")
    read.add_argument("--out", metavar="FILE", help="write the body to FILE")
    read.set_defaults(run=run_read)

    backup = sub.add_parser(
        "backup",
        help="back up the controller's parameter file, homing file and every non-empty slot",
        description="Read INI, oq and T_0 … T_120 into a new folder DIR/backup-YYYYmmdd-HHMMSS with a "
        "manifest.json (date, firmware line, per slot: name, length, sha256).",
        epilog=EXIT_HELP,
        formatter_class=formatter,
    )
    _common(backup)
    backup.add_argument("--to", required=True, metavar="DIR", help="the folder the backup folder goes in")
    backup.set_defaults(run=run_backup)

    restore = sub.add_parser(
        "restore",
        help="write slots back from a backup folder, each verified",
        description="Compare a backup with the controller and write the slots that differ (or only those "
        "of --only), each verified by read-back; stops at the first failure.",
        epilog=EXIT_HELP,
        formatter_class=formatter,
    )
    restore.add_argument("folder", metavar="DIR", help="a backup folder (with manifest.json)")
    _common(restore)
    restore.add_argument("--only", metavar="SLOTS", help="comma-separated slots: T_1,T_5,oq,INI")
    restore.add_argument("--yes", action="store_true", help="do not ask for confirmation")
    restore.set_defaults(run=run_restore)


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--port", required=True, metavar="URL", help="COM3, /dev/ttyUSB0, socket://host:port or sim://…"
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object with the outcome")
    parser.add_argument(
        "--encoding",
        default=conventions.WIRE_ENCODING_DEFAULT,
        choices=conventions.WIRE_ENCODINGS,
        help="the controller's text encoding (default gbk)",
    )
    parser.add_argument("--lang", choices=("en", "zh"), help="language of messages (default: the system's)")


# --- the terminal -------------------------------------------------------------------------------
class _Progress:
    """A one-line bar on stderr where it is a terminal; nothing otherwise (a script's log stays clean)."""

    def __init__(self) -> None:
        self.enabled = bool(getattr(sys.stderr, "isatty", lambda: False)())
        self._shown = False

    def __call__(self, event: SessionEvent) -> None:
        if not self.enabled or not isinstance(event, JobProgress) or event.total <= 0:
            return
        share = min(1.0, event.done / event.total)
        bar = "#" * int(share * 30)
        detail = f" {event.detail}" if event.detail else ""
        sys.stderr.write(f"\r[{bar:<30}] {share:4.0%} {event.done}/{event.total}{detail}   ")
        sys.stderr.flush()
        self._shown = True

    def end(self) -> None:
        if self._shown:
            sys.stderr.write("\n")
            sys.stderr.flush()
            self._shown = False


@dataclass
class _Run:
    """What every subcommand shares: the language, the JSON switch, the progress bar, the clock."""

    lang: str
    json: bool
    progress: _Progress
    started: float

    def seconds(self) -> float:
        return round(time.monotonic() - self.started, 3)


def _lang(args: argparse.Namespace) -> str:
    return args.lang or display_language()


def _main(args: argparse.Namespace, command: str, body: Callable[[Any, _Run], dict[str, Any]]) -> int:
    """Connect, run `body(session, run)` and report: a JSON object, or a line on stderr for a failure."""
    run = _Run(_lang(args), bool(args.json), _Progress(), time.monotonic())
    session = None
    code = EXIT_OK
    try:
        session = _connect(args.port, args.encoding, run.progress)
        result = body(session, run)
        result = {"result": "ok", "command": command, **result, "seconds": run.seconds()}
    except _Failure as failure:
        code = failure.code
        result = {"result": "error", "command": command, "exit": code, "error": failure.text.pick(run.lang)}
        result.update(getattr(failure, "extra", {}))
        result["seconds"] = run.seconds()
    finally:
        run.progress.end()
        if session is not None:
            session.close()
    if run.json:
        print(json_text(result))
    elif code != EXIT_OK:
        print(f"{command}: {result['error']}", file=sys.stderr)
    return code


def _connect(url: str, encoding: str, listener: Callable[[SessionEvent], None]) -> Any:
    from app.device.session import Session, SessionOptions

    session = Session(listener, SessionOptions(encoding=encoding))
    try:
        session.connect(url).result(_CONNECT_TIMEOUT_S)
    except (JobFailed, JobCancelled, TimeoutError) as exc:
        session.close()
        raise _Failure(
            EXIT_NO_CONTROLLER,
            Text(f"cannot open {url}: {exc}", f"无法打开 {url}：{exc}"),
        ) from exc
    deadline = time.monotonic() + _MODE_TIMEOUT_S
    while session.mode is None and time.monotonic() < deadline:
        time.sleep(0.02)
    if session.mode is None:
        session.close()
        raise _Failure(
            EXIT_NO_CONTROLLER,
            Text(
                f"nothing answers 0x05 on {url}: check the cable and that the controller is powered",
                f"{url} 上无设备应答 0x05：请检查串口线和控制器电源",
            ),
        )
    return session


def _outcome(job: Job) -> Any:
    """The job's result; a failure becomes _Failure(EXIT_FAILED) with the job's own words."""
    try:
        return job.result(_JOB_TIMEOUT_S)
    except (JobFailed, JobCancelled) as exc:
        failure = _Failure(EXIT_FAILED, exc.text)
        failure.extra = _failure_extra(exc)  # type: ignore[attr-defined]
        raise failure from exc
    except TimeoutError as exc:
        job.cancel()
        raise _Failure(
            EXIT_FAILED, Text("the operation did not end in time", "操作未在规定时间内完成")
        ) from exc


def _failure_extra(exc: Exception) -> dict[str, Any]:
    from app.device.backup import RestoreFailed

    if isinstance(exc, RestoreFailed):
        return {
            "slot": exc.slot.wire_name,
            "written": [s.wire_name for s in exc.written],
            "not_written": [s.wire_name for s in exc.not_written],
        }
    return {}


def _slot(text: str) -> Slot:
    try:
        return Slot.parse(text)
    except ValueError as exc:
        raise _Failure(
            EXIT_USAGE,
            Text(f"{exc}", f"不是控制器的文件槽：{text!r}（应为 T_0 … T_120、ST、INI 或 oq）"),
        ) from exc


# --- upload -------------------------------------------------------------------------------------
def run_upload(args: argparse.Namespace) -> int:
    from app.device.upload_checks import UploadRefused, load_parameter_file, refuse_unsendable

    lang = _lang(args)
    started = time.monotonic()
    try:
        slot, name, text = _upload_source(args)
        refuse_unsendable(slot, name, text, args.encoding)
        given = load_parameter_file(args.params) if args.params else None
    except UploadRefused as refused:
        return _early(args, "upload", _Failure(EXIT_USAGE, refused.text), lang, started)
    except _Failure as failure:
        return _early(args, "upload", failure, lang, started)

    def body(session: Any, run: _Run) -> dict[str, Any]:
        from app.device import protocol
        from app.device.file_transfer import upload
        from app.device.slot_records import content_hash
        from app.device.upload_checks import NO_LIMITS_CHECKED, check_program, controller_parameters

        # Checked once connected: the limits are those of the parameter file the controller holds.
        params, source = given, args.params
        if params is None:
            params, warning = controller_parameters(session, _JOB_TIMEOUT_S)
            source = "controller" if params is not None else None
            if warning is not None:
                print(f"upload: {warning.pick(run.lang)}", file=sys.stderr)
        checked: dict[str, Any] = {"parameters": source}
        if params is None:
            checked["parameters_warning"] = NO_LIMITS_CHECKED.pick(run.lang)
        findings = check_program(text, session.encoding, params)
        errors = [f for f in findings if f.is_error]
        if errors and not args.force:
            for finding in errors:
                print(finding.format(args.file, run.lang), file=sys.stderr)
            failure = _Failure(
                EXIT_CHECK_ERRORS,
                Text(
                    f"{args.file} has {len(errors)} error(s): not uploaded (--force uploads it anyway)",
                    f"{args.file} 有 {len(errors)} 个错误：未上传（--force 可强制上传）",
                ),
            )
            listed = [f.to_json(args.file, run.lang) for f in errors]
            failure.extra = {"findings": listed, **checked}  # type: ignore[attr-defined]
            raise failure
        data = protocol.upload_body(text, session.encoding)  # sendable: refuse_unsendable said so
        result = _outcome(upload(session, slot, name, text))
        return {
            "slot": slot.wire_name,
            "name": name,
            "bytes": len(data),
            "sha256": content_hash(data),
            "verified": bool(result.verified),
            "warnings": len(findings) - len(errors),
            **checked,
        }

    return _main(args, "upload", body)


def _upload_source(args: argparse.Namespace) -> tuple[Slot, str, str]:
    from app.program import program_file

    slot = _slot(args.slot)
    if slot.kind is SlotKind.PARAMETERS:
        raise _Failure(
            EXIT_USAGE,
            Text(
                "upload takes programs (T_0 … T_120, oq); a parameter file is restored from a backup",
                "upload 只上传程序（T_0 … T_120、oq）；参数文件请从备份恢复",
            ),
        )
    try:
        loaded = program_file.load(args.file)
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise _Failure(
            EXIT_USAGE, Text(f"{args.file}: cannot read: {reason}", f"{args.file}：无法读取：{reason}")
        ) from exc
    except program_file.ProgramFileError as exc:
        raise _Failure(EXIT_USAGE, exc.message) from exc
    name = args.name or loaded.name or Path(args.file).stem
    return slot, name, loaded.text


def _early(args: argparse.Namespace, command: str, failure: _Failure, lang: str, started: float) -> int:
    """A failure found before any port was opened."""
    if args.json:
        out = {"result": "error", "command": command, "exit": failure.code, "error": failure.text.pick(lang)}
        out.update(getattr(failure, "extra", {}))
        out["seconds"] = round(time.monotonic() - started, 3)
        print(json_text(out))
    else:
        print(f"{command}: {failure.text.pick(lang)}", file=sys.stderr)
    return failure.code


# --- read ---------------------------------------------------------------------------------------
def run_read(args: argparse.Namespace) -> int:
    lang = _lang(args)
    started = time.monotonic()
    try:
        slot = _slot(args.slot)
    except _Failure as failure:
        return _early(args, "read", failure, lang, started)

    def body(session: Any, run: _Run) -> dict[str, Any]:
        from app.device.file_transfer import read_back
        from app.device.slot_records import content_hash
        from app.robot.params.atomic_file import write_atomic

        n = (
            conventions.PARAMETER_READ_MAX_BYTES
            if slot.kind is SlotKind.PARAMETERS
            else conventions.SLOT_READ_MAX_BYTES
        )
        data: bytes = _outcome(read_back(session, slot, n))
        out: dict[str, Any] = {"slot": slot.wire_name, "bytes": len(data), "sha256": content_hash(data)}
        if args.out:
            try:
                write_atomic(args.out, data)  # never half a file; the one it replaces kept as .bak
            except OSError as exc:
                reason = exc.strerror or str(exc)
                raise _Failure(
                    EXIT_USAGE, Text(f"{args.out}: cannot write: {reason}", f"{args.out}：无法写入：{reason}")
                ) from exc
            out["out"] = args.out
        elif run.json:
            out["text"] = data.decode(session.encoding, errors="replace")
        else:
            sys.stdout.flush()
            sys.stdout.buffer.write(data)
        return out

    return _main(args, "read", body)


# --- backup -------------------------------------------------------------------------------------
def run_backup(args: argparse.Namespace) -> int:
    def body(session: Any, run: _Run) -> dict[str, Any]:
        from app.device.backup import backup
        from app.device.controller_parameters import read_firmware

        firmware = _firmware(session, read_firmware)
        made = _outcome(backup(session, Path(args.to), firmware, None))
        if not run.json:
            stored, empty, seconds = len(made.stored), len(made.entries) - len(made.stored), run.seconds()
            print(made.folder)
            print(
                Text(
                    f"{stored} slots backed up ({empty} empty) in {seconds:.1f} s",
                    f"已备份 {stored} 个文件槽（{empty} 个为空），用时 {seconds:.1f} 秒",
                ).pick(run.lang),
                file=sys.stderr,
            )
        return {
            "folder": str(made.folder),
            "firmware": made.firmware,
            "slots": [
                {
                    "slot": e.slot.wire_name,
                    "name": e.name,
                    "bytes": e.length,
                    "sha256": e.sha256,
                    "file": e.file,
                    "empty": e.empty,
                }
                for e in made.entries
            ],
        }

    return _main(args, "backup", body)


def _firmware(session: Any, read_firmware: Callable[[Any], Job]) -> str | None:
    """The firmware line for the manifest. `G09 COPYRIGHT` is asked in debug mode (lines are ignored in
    idle), so from idle the controller goes to debug and back, as the window does on connect; in any
    other mode it is not asked (None)."""
    from app.device.messages import Mode

    mode = session.mode
    try:
        if mode is Mode.IDLE:
            session.set_mode(Mode.DEBUG).result(5)
        if session.mode is not Mode.DEBUG:
            return None
        return read_firmware(session).result(5)
    except (JobFailed, JobCancelled, TimeoutError):
        return None
    finally:
        if mode is Mode.IDLE:
            # A controller that does not answer here is reported by the backup's own mode change.
            with contextlib.suppress(JobFailed, JobCancelled, TimeoutError):
                session.set_mode(Mode.IDLE).result(5)


# --- restore ------------------------------------------------------------------------------------
def run_restore(args: argparse.Namespace) -> int:
    from app.device.backup import BackupError, load_backup

    lang = _lang(args)
    started = time.monotonic()
    try:
        loaded = load_backup(Path(args.folder))
        only = [_slot(s) for s in args.only.split(",") if s.strip()] if args.only else None
        if only is not None:
            missing = [s for s in only if s not in loaded.bodies]
            if missing:
                raise _Failure(
                    EXIT_USAGE,
                    Text(
                        f"the backup holds nothing for {', '.join(map(str, missing))}",
                        f"备份中没有 {'、'.join(map(str, missing))} 的内容",
                    ),
                )
    except BackupError as exc:
        return _early(args, "restore", _Failure(EXIT_USAGE, exc.text), lang, started)
    except _Failure as failure:
        return _early(args, "restore", failure, lang, started)

    def body(session: Any, run: _Run) -> dict[str, Any]:
        from app.device.backup import restore, restore_plan
        from app.device.file_transfer import read_slots

        wanted = only if only is not None else [e.slot for e in loaded.stored]
        current = _outcome(read_slots(session, wanted, conventions.SLOT_READ_MAX_BYTES))
        plan = {item.slot: item for item in restore_plan(loaded, current, session.encoding)}
        # Without --only, what is already the same is left alone; --only writes what it names.
        todo = wanted if only is not None else [s for s in wanted if plan[s].changed]
        entries = [
            {"slot": s.wire_name, "changed": plan[s].changed, "written": False, "verified": False}
            for s in wanted
        ]
        if todo and not args.yes and not _confirmed(todo, plan, run.lang):
            failure = _Failure(
                EXIT_NOT_CONFIRMED,
                Text(
                    f"not confirmed: nothing written ({len(todo)} slot(s) would be); --yes to restore",
                    f"未确认：未写入任何内容（将写入 {len(todo)} 个文件槽）；使用 --yes 进行恢复",
                ),
            )
            failure.extra = {"slots": entries}  # type: ignore[attr-defined]
            raise failure
        try:
            result = _outcome(restore(session, loaded, todo))
        except _Failure as failure:
            written = set(getattr(failure, "extra", {}).get("written", []))
            for entry in entries:
                entry["written"] = entry["slot"] in written
            failure.extra = {**getattr(failure, "extra", {}), "slots": entries}  # type: ignore[attr-defined]
            raise
        done = {s.wire_name for s in result.written}
        for entry in entries:
            entry["written"] = entry["written"] or entry["slot"] in done
            entry["verified"] = entry["slot"] in done
        if not run.json:
            print(
                Text(
                    f"{len(done)} slot(s) written and verified, {len(wanted) - len(todo)} unchanged",
                    f"已写入并校验 {len(done)} 个文件槽，{len(wanted) - len(todo)} 个未变",
                ).pick(run.lang),
                file=sys.stderr,
            )
        return {"folder": str(loaded.folder), "slots": entries, "written": sorted(done)}

    return _main(args, "restore", body)


def _confirmed(todo: list[Slot], plan: dict[Slot, Any], lang: str) -> bool:
    """Ask on the terminal; no terminal (a script) is no answer."""
    if not (sys.stdin.isatty() and sys.stderr.isatty()):
        return False
    for slot in todo:
        mark = "*" if plan[slot].changed else "="
        print(f"  {mark} {slot}", file=sys.stderr)
    question = Text(f"Write these {len(todo)} slot(s)? [y/N] ", f"写入这 {len(todo)} 个文件槽？[y/N] ")
    sys.stderr.write(question.pick(lang))
    sys.stderr.flush()
    return sys.stdin.readline().strip().lower() in ("y", "yes", "是")
