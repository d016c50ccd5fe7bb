"""The thesis' task interrupt table (§4.4.3) as data.

INTERRUPTIBLE_BY maps a running task type to the task types that must NOT interrupt it
("Alle Tasks, ausser ..."); a type missing from the table cannot be interrupted at all,
which is the thesis' default for a task that does not override InterruptibleBy.

GoToLabel is not in the thesis (it came with door-sign reading); it is a GoTo whose goal
comes from a label, so it gets the GoTo row, and the GoTo exception covers both.
"""

# Thesis rows, in the thesis' order: task type -> types excluded from interrupting it.
_GO_TO_FAMILY = frozenset({"GoTo", "GoToLabel"})

INTERRUPTIBLE_BY = {
    "Explore": frozenset(),          # Alle Tasks
    "ExploreRandom": frozenset(),    # Alle Tasks
    "GoTo": _GO_TO_FAMILY,           # Alle Tasks, ausser andere Goto Tasks
    "GoToLabel": _GO_TO_FAMILY,      # (extension) like GoTo
    "GreetKnown": frozenset(),       # Alle Tasks
    "GreetUnknown": frozenset(),     # Alle Tasks
    "GoodbyeKnown": frozenset(),     # Alle Tasks
    "GoodbyeUnknown": frozenset(),   # Alle Tasks
    "GetToKnow": frozenset(),        # Alle Tasks
}


def may_interrupt(running_type, new_type, table=INTERRUPTIBLE_BY):
    """True if a task of new_type may interrupt a running task of running_type."""
    excluded = table.get(running_type)
    return excluded is not None and new_type not in excluded
