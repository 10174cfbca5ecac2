"""The one error type a user sees: a single line saying what is wrong and what would be right."""


class TilldynError(Exception):
    """An input or run problem that the command line reports as one line, without a traceback.

    Parameters
    ----------
    message : str
        One line naming what is wrong and, where possible, what would be right.
    """

    exit_code = 2


class InputError(TilldynError):
    """A bad input: a file, a field, a value, a unit, a name or a flag (exit status 2)."""


class RunError(TilldynError):
    """A run that could not finish, such as a state that turned non-finite (exit status 1)."""

    exit_code = 1


def closest(name: str, choices) -> str:
    """Return ``"; did you mean 'x'?"`` for the closest valid name, or ``""`` if none is close.

    Parameters
    ----------
    name : str
        The name the user wrote.
    choices : iterable of str
        The valid names.
    """
    import difflib

    name, choices = str(name), list(choices)
    match = difflib.get_close_matches(name, choices, n=1, cutoff=0.6)
    # Short names ('M', 'L') are too short for similarity; a name they begin is close.
    match = match or sorted((c for c in choices if name.startswith(c)), key=len)[-1:]
    match = match or [c for c in choices if c.lower() == name.lower()]
    return f"; did you mean '{match[0]}'?" if match else ""


def one_of(choices) -> str:
    """Return the valid names as ``"a, b or c"`` for a message."""
    choices = sorted(choices)
    if len(choices) <= 1:
        return "".join(choices)
    return ", ".join(choices[:-1]) + " or " + choices[-1]


def hint(name: str, choices, listing: str = "choose") -> str:
    """``"; did you mean 'x'?"`` if a valid name is close, else ``"; choose a, b or c"``."""
    return closest(name, choices) or f"; {listing} {one_of(choices)}"
