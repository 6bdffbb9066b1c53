"""What one reading of the five line elements can say: the elements lit, and whether one line lit them."""

from __future__ import annotations

SENSORS = 5
CENTRE = 2
INNER = (1, 2, 3)
INNER_SET = frozenset(INNER)

ONE_LINE: frozenset[frozenset[int]] = frozenset(
    frozenset(s) for s in ((), (0,), (1,), (2,), (3,), (4,), (1, 2), (2, 3))
)
"""The lit sets one 2 cm line can make under the bar: one element, or two inner neighbours.

Inner neighbours are 12 mm apart, so a 2 cm line lights both when it lies between them; an outer
element is 24 mm from its neighbour, with a 4 mm band between where neither sees a line, so one line
never lights an outer element together with another.
"""

# The lit set of each reading while no element is masked (the usual case), looked up, not built.
_LIT: dict[tuple[bool, ...], frozenset[int]] = {}


def lit_set(bits: tuple[bool, ...], masked: list[bool]) -> frozenset[int]:
    """The elements that read the line, leaving out the masked ones."""
    if True not in masked:
        found = _LIT.get(bits)
        if found is None:
            found = _LIT[bits] = frozenset(i for i in range(SENSORS) if bits[i])
        return found
    return frozenset(i for i in range(SENSORS) if bits[i] and not masked[i])
