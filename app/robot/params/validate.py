"""The checks of a Parameter.ini (checks.md R001–R013): each problem a Finding at its line and column."""

from __future__ import annotations

from dataclasses import replace

from app.findings import Finding, Fix, Severity, Text, sort_findings
from app.robot.params.charset import shown
from app.robot.params.document import Entry, ParamDocument
from app.robot.params.model import JOINTS, LISTED_KEYS, SPEC_BY_KEY, KeyKind, KeySpec
from app.robot.params.ranges import LIMIT_SPAN_DEG, NONZERO_DH, POSITIVE_KEYS, in_range, range_wanted
from app.robot.params.syntax import LineKind, Problem
from app.robot.params.value_text import is_whole, parse_number

ERROR, WARNING = Severity.ERROR, Severity.WARNING
_LOWER_KEYS = {spec.key.lower(): spec.key for spec in LISTED_KEYS}


def validate(doc: ParamDocument) -> list[Finding]:
    """Every finding of the document, sorted by place. The vendor's own file gives none."""
    findings = _line_findings(doc) + _header_findings(doc)
    numbers: dict[str, tuple[float, Entry]] = {}  # listed key -> its last readable definition
    for entry in doc.entries():
        spec = SPEC_BY_KEY.get(entry.key)
        if spec is None:
            continue
        number = parse_number(entry.value)
        if number is None:
            finding = _at_value(entry, "R003", ERROR, _not_a_number(entry))
            findings.append(replace(finding, fix=_narrowed(entry)))
            numbers.pop(entry.key, None)
            continue
        numbers[entry.key] = (number, entry)
        findings += _value_findings(spec, number, entry)
    present = doc.values()
    for spec in LISTED_KEYS:
        if spec.key not in present:
            line = max(1, doc.insertion_line(spec.key))
            message = Text(
                en=f"{spec.key} ({spec.section}) is missing",
                zh=f"缺少参数 {spec.key}（{spec.section}）",
            )
            findings.append(Finding("R002", ERROR, line, 1, message))
    findings += _limit_findings(numbers)
    return sort_findings(findings)


# --- lines ---------------------------------------------------------------------------------------
def _line_findings(doc: ParamDocument) -> list[Finding]:
    findings: list[Finding] = []
    first_line: dict[str, int] = {}
    present = doc.values()
    for number, line in enumerate(doc.lines(), start=1):
        if line.kind is LineKind.INVALID:
            col = len(line.text) - len(line.text.lstrip()) + 1
            message = _invalid_line(line.text, line.syntax.problem)
            findings.append(Finding("R012", ERROR, number, col, message))
    for entry in doc.entries():
        if entry.key in first_line:
            kv, first = f"{entry.key}={shown(entry.value)}", first_line[entry.key]
            message = Text(
                en=f"{kv}: {entry.key} is defined again (first on line {first}); "
                "this application reads the last definition",
                zh=f"{kv}：{entry.key} 重复定义（首次在第 {first} 行）；本软件以最后一次为准",
            )
            findings.append(Finding("R010", ERROR, entry.line, entry.key_col, message))
        else:
            first_line[entry.key] = entry.line
        if entry.key not in SPEC_BY_KEY:
            findings.append(_unknown_key(entry, present))
    return findings


def _invalid_line(text: str, problem: Problem | None) -> Text:
    if problem is Problem.BROKEN_HEADER:
        return Text(
            en="incomplete file header: the first three lines of a header are FILE=INI (or WR=INI), "
            "the file name and the body's length",
            zh="文件头不完整：前三行应为 FILE=INI（或 WR=INI）、文件名和文件长度",
        )
    snippet = shown(text.strip())
    snippet = snippet if len(snippet) <= 40 else snippet[:39] + "…"
    en, zh = _fullwidth_hint(text)
    return Text(
        en=f"neither key=value, a comment nor a heading: '{snippet}'{en}",
        zh=f"既不是“参数=值”，也不是注释或标题：“{snippet}”{zh}",
    )


def _unknown_key(entry: Entry, present: dict[str, str]) -> Finding:
    listed = _LOWER_KEYS.get(entry.key.lower())
    fix = None
    if listed is not None and listed not in present:
        end = entry.key_col + len(entry.key)
        fix = Fix(entry.line, entry.key_col, end, listed, Text(en=f"write {listed}", zh=f"改为 {listed}"))
        message = Text(
            en=f"{entry.key} is not a key the controller lists (did you mean {listed}?); kept as it is",
            zh=f"{entry.key} 不是控制器列出的参数（是否应为 {listed}？）；原样保留",
        )
    else:
        message = Text(
            en=f"{entry.key} is not a key the controller lists; kept as it is",
            zh=f"{entry.key} 不是控制器列出的参数；原样保留",
        )
    return Finding("R001", WARNING, entry.line, entry.key_col, message, fix)


def _header_findings(doc: ParamDocument) -> list[Finding]:
    header = doc.header
    if header is None or doc.header_length_ok:
        return []
    real = doc.body_length
    fix = Fix(
        3,
        header.length_start + 1,
        header.length_end + 1,
        str(real),
        Text(en=f"write the real length {real}", zh=f"改为实际长度 {real}"),
    )
    message = Text(
        en=f"the header states a length of {header.stated_length} bytes but the body has {real}; "
        "saving corrects it",
        zh=f"文件头写的长度为 {header.stated_length} 字节，实际为 {real} 字节；保存时自动更正",
    )
    return [Finding("R013", WARNING, 3, header.length_start + 1, message, fix)]


# --- values --------------------------------------------------------------------------------------
def _value_findings(spec: KeySpec, number: float, entry: Entry) -> list[Finding]:
    kv = f"{entry.key}={shown(entry.value)}"

    def at(code: str, en: str, zh: str, severity: Severity = ERROR) -> list[Finding]:
        return [_at_value(entry, code, severity, Text(en=f"{kv}: {en}", zh=f"{kv}：{zh}"))]

    if spec.kind is KeyKind.DIRECTION:
        if number in (-1, 1):
            return []
        return at("R004", "motor direction must be -1 or 1", "电机方向只能是 -1 或 1")
    if spec.section == "JOINT_PUL":
        if number > 0 and is_whole(number):
            return []
        return at("R005", "pulses per revolution must be a positive whole number", "每圈脉冲数必须是正整数")
    if spec.section == "DH_PARAMETER":
        if number < 0:
            return at("R009", "a DH length cannot be negative", "DH 长度不能为负")
        if number == 0 and spec.key in NONZERO_DH:
            return at("R009", "this length of the arm cannot be zero", "该臂长不能为 0")
        return []
    if spec.key in POSITIVE_KEYS:
        return [] if number > 0 else at("R011", "must be above zero", "必须大于 0")
    if spec.section == "LIMIT":
        if abs(number) <= LIMIT_SPAN_DEG:
            return []
        joint = int(spec.key[-1]) + 1
        return at(
            "R006",
            f"soft limit of joint {joint} lies beyond ±360°",
            f"第 {joint} 轴软件限位超出 ±360°",
            WARNING,
        )
    wanted = range_wanted(spec)
    if wanted is None or in_range(spec, number):
        return []
    gap = " " if wanted.zh[:1].isdigit() else ""  # 应为 4～400, but 应为不小于 0
    return at("R008", f"must be {wanted.en}", f"应为{gap}{wanted.zh}")


def _limit_findings(numbers: dict[str, tuple[float, Entry]]) -> list[Finding]:
    """R006 (limits in the wrong order) and R007 (power-on angle outside them), on the values that count."""
    findings: list[Finding] = []
    for j in range(JOINTS):
        low, high = numbers.get(f"_sLn{j}"), numbers.get(f"_sLp{j}")
        if low is None or high is None:
            continue
        (lo, lo_entry), (hi, hi_entry) = low, high
        if lo >= hi:
            message = Text(
                en=f"_sLn{j}={shown(lo_entry.value)} is not below _sLp{j}={shown(hi_entry.value)}: "
                f"the negative soft limit of joint {j + 1} must be below the positive one",
                zh=f"_sLn{j}={shown(lo_entry.value)} 不小于 _sLp{j}={shown(hi_entry.value)}："
                f"第 {j + 1} 轴软件负限位必须小于正限位",
            )
            findings.append(_at_value(lo_entry, "R006", ERROR, message))
            continue
        power_on = numbers.get(f"_rePosJ{j + 1}")
        if power_on is not None and not lo <= power_on[0] <= hi:
            entry = power_on[1]
            kv = f"{entry.key}={shown(entry.value)}"
            span = f"{shown(lo_entry.value)}…{shown(hi_entry.value)}"
            message = Text(
                en=f"{kv}: power-on angle outside joint {j + 1}'s soft limits {span}",
                zh=f"{kv}：上电角度超出第 {j + 1} 轴软件限位 {span}",
            )
            findings.append(_at_value(entry, "R007", ERROR, message))
    return findings


# --- helpers -------------------------------------------------------------------------------------
def _at_value(entry: Entry, code: str, severity: Severity, message: Text) -> Finding:
    return Finding(code, severity, entry.line, entry.col, message)


def _not_a_number(entry: Entry) -> Text:
    en, zh = _fullwidth_hint(entry.value)
    kv = f"{entry.key}={shown(entry.value)}"
    if not entry.value:
        return Text(en=f"{entry.key} has no value", zh=f"{entry.key} 没有值")
    return Text(en=f"{kv}: the value is not a number{en}", zh=f"{kv}：值不是数字{zh}")


def _narrowed(entry: Entry) -> Fix | None:
    """Where the value is a number once its full-width characters are ASCII (`１0`), that number."""
    narrow = "".join(_ascii_of(c) for c in entry.value)
    if narrow == entry.value or parse_number(narrow) is None:
        return None
    text = narrow.strip()
    return Fix(entry.line, entry.col, entry.end_col, narrow, Text(en=f"write {text}", zh=f"改为 {text}"))


def _ascii_of(ch: str) -> str:
    if "\uff01" <= ch <= "\uff5e":
        return chr(ord(ch) - 0xFEE0)
    return " " if ch == "\u3000" else ch


def _fullwidth_hint(text: str) -> tuple[str, str]:
    """Technicians type on Chinese input methods: name the first full-width character, if any."""
    ch = next((c for c in text if "\uff01" <= c <= "\uff5e" or c == "\u3000"), None)
    if ch is None:
        return "", ""
    narrow = _ascii_of(ch)
    return f" (full-width character '{ch}': type '{narrow}')", f"（含全角字符“{ch}”：应输入“{narrow}”）"

