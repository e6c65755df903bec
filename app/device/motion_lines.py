"""Whether bytes the host writes set the arm moving (or change its counters): what starts position polling."""

from __future__ import annotations

import re

# Debug-mode lines of protocol.md section 3 that move the arm, stop it (it decelerates) or set a counter;
# and program lines (`G..`, or `GGn` for `G0n`: protocol.md section 5) but settings, flow and data (G07, G08,
# G09), which move nothing.
_MOTION_LINE = re.compile(
    rb"""(?: [0.]                       # stop all motion
         | J[1-6][-+<>0]                # jog, swing, joint stop
         | T[XYZABC][-+]                # Cartesian jog
         | P\s*J[1-6]\s*=.*             # position counter set
         | CLR\s*=\s*ST_PUL             # counters to zero
         | G(?:G(?![789]\b)\d           # a program line typed or taught: GG0 to GG6,
             | (?!0[789]\b)\d+)\b.*       # G00 to G41 (and codes the parser does not know)
         )""",
    re.VERBOSE | re.IGNORECASE,
)


def moves_arm(data: bytes) -> bool:
    """True where one of the lines in `data` moves the arm or changes its position counters."""
    return any(_MOTION_LINE.fullmatch(line.strip()) for line in data.split(b"\n"))
