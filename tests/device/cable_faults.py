"""A fault for one direction of the simulated cable (its `_dice_in` / `_dice_out` hook), for tests."""

from __future__ import annotations


class FlipFirst:
    """The first `byte` that passes has a bit flipped; `done` once it has."""

    def __init__(self, byte: int) -> None:
        self._byte = byte
        self.done = False

    def apply(self, byte: int) -> int:
        if byte == self._byte and not self.done:
            self.done = True
            return byte ^ 0x01
        return byte
