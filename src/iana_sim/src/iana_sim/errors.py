"""Errors the simulator core reports to its caller."""


class WorldError(ValueError):
    """A world (or map) file that cannot be used; says which file, which line (1-based) and why."""

    def __init__(self, path, line, reason):
        self.path = path
        self.line = line
        self.reason = reason
        where = '%s:%d' % (path, line) if line else str(path)
        super().__init__('%s: %s' % (where, reason))
