"""The lexer on every example program of the vendor's document, against reviewed golden token files.

`data/*.txt` hold the vendor's examples as written in controller-commands.zh.txt (section 指令说明 and the
vision, input-signal and C-loop examples; descriptions that are not `//` comments left out, placeholders
such as `VXX` and `....` kept). Each `data/X.tokens` lists, for every line, a `# N | text` heading and
then one token a line: `KIND start-end text`, and ` -> value` where the normalised value differs from
the text. After a deliberate change of the lexer, regenerate them with

    .venv/bin/python tests/program/test_program_lexer_goldens.py

and review the diff line by line before committing it: a golden is right, not merely what the code says.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from app.program.lexer import lex_line
from app.program.tokens import Token

DATA = Path(__file__).resolve().parent / "data"
EXAMPLES = sorted(DATA.glob("*.txt"))


def render_token(token: Token) -> str:
    text = f"{token.kind.name} {token.start}-{token.end} {token.text}"
    if token.value is not None and str(token.value) != token.text:
        text += f" -> {token.value!r}" if not isinstance(token.value, str) else f" -> {token.value}"
    return text


def render(program: str) -> str:
    out: list[str] = []
    for number, line in enumerate(program.splitlines(), start=1):
        out.append(f"# {number} | {line}")
        out += [render_token(t) for t in lex_line(line)]
    return "\n".join(out) + "\n"


def test_every_example_has_a_golden() -> None:
    assert len(EXAMPLES) >= 12
    missing = [p.name for p in EXAMPLES if not p.with_suffix(".tokens").exists()]
    assert missing == []


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.stem)
def test_tokens_match_the_golden(example: Path) -> None:
    expected = example.with_suffix(".tokens").read_text(encoding="utf-8")
    assert render(example.read_text(encoding="utf-8")) == expected


def regenerate() -> None:
    for example in EXAMPLES:
        example.with_suffix(".tokens").write_text(
            render(example.read_text(encoding="utf-8")), encoding="utf-8"
        )
        print(f"wrote {example.with_suffix('.tokens').name}", file=sys.stderr)


if __name__ == "__main__":
    regenerate()
