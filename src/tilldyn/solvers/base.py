"""What every solver gives back."""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Run:
    """A solver's result, before metrics.

    Attributes
    ----------
    t, x, v : ndarray, shape (K,)
        The record: time [s], position [m], speed [m/s].
    F : ndarray, shape (K,)
        Traction [N] from each record to the next (the last: at the last state).
    R : ndarray, shape (K, n_terms)
        Each term's resistance [N], likewise.
    work : float
        Work done by traction [J].
    dissipated : ndarray, shape (n_terms,)
        Energy taken by each term [J].
    evaluations : int
        Force evaluations the solver made.
    keep : ndarray of int, optional
        The records to output; all by default (the metrics always read every record).
    modes : ndarray of int, optional
        Each record's mode (STUCK, FORWARD, BACKWARD, SLIDING of ``core.events``).
    events : tuple of dict
        Each switch: ``t``, ``x``, ``v``, ``surface``, ``before``, ``after``, ``traction``.
    notes : tuple of str
        What the user should know about how far to trust this run.
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    F: np.ndarray
    R: np.ndarray
    work: float
    dissipated: np.ndarray
    evaluations: int
    keep: np.ndarray | None = None
    modes: np.ndarray | None = None
    events: tuple = ()
    notes: tuple = ()


def check_memory(rows: int, n_terms: int, field: str) -> None:
    """Refuse a record of `rows` rows that would not fit in half the machine's memory."""
    from tilldyn.errors import InputError

    per_row = (n_terms + 4) * 8  # t, x, v, F and each term [bytes]
    try:
        have = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not a POSIX system
        return
    if rows * per_row > have / 2:
        raise InputError(f"{field}: {rows - 1} steps need {rows * per_row / 2**30:.4g} GiB for "
                         f"the trajectory; this machine holds at most about "
                         f"{int(have / 2 / per_row)} steps")
