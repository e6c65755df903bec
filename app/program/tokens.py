"""The token kinds of the program language and the token record the lexer, parser and highlighter share."""

from __future__ import annotations

from enum import Enum
from typing import NamedTuple


class TokenKind(Enum):
    INSTRUCTION = "instruction"  # G00 … G41 (GG6 reads as G06); value: the normalised code
    KEYWORD = "keyword"  # MOV AJMP IF_ELSE DEGREE SCAN EQ01 COM2 ENC… ; value: upper case
    AXIS = "axis"  # an axis or key before `=`: J1 X VE _h0 T I O X1 JH1 …; value: canonical spelling
    ASSIGN = "assign"  # =
    RELATIVE = "relative"  # ' (J2'4: a relative target)
    REGISTER = "register"  # V10; value: the register number
    MEMORY = "memory"  # U30100; value: the address
    IMMEDIATE = "immediate"  # #12, #-3.5; value: the number
    NUMBER = "number"  # 12, -90, 35.2; value: the number
    PORT = "port"  # P1.1, P14 ; value: upper case text
    HEX_BYTE = "hex byte"  # 10H of `COM2 10H`; value: the byte
    LABEL_DEF = "label definition"  # NAME: ; value: the name without the colon
    LABEL_REF = "label reference"  # the name after AJMP / ACALL; value: the name
    NAME = "name"  # any other word
    COMPARE = "compare"  # >= <= == != > < and the slips => =< <>
    OPERATOR = "operator"  # + - * /
    QUESTION = "question"  # ? of IF_ELSE
    COLON = "colon"  # : of IF_ELSE
    COMMA = "comma"  # , between targets
    TEXT = "text"  # the verbatim text of `G09 COM2=…` and of `G09 ENC…`
    COMMENT = "comment"  # // to the end of the line
    FULLWIDTH = "full-width"  # a run of full-width characters; value: their ASCII equivalents
    ERROR = "error"  # characters that are no token


class Token(NamedTuple):
    """One token of a line. `start` and `end` are 0-based character columns (end exclusive).

    A NamedTuple, like the standard library's `tokenize.TokenInfo`: tokens are the most numerous object
    of a lint run and a tuple is made three times as fast as a frozen dataclass; it is just as immutable."""

    kind: TokenKind
    text: str
    start: int
    end: int
    value: str | int | float | None = None
