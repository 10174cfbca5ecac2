"""What every solver gives back."""

from __future__ import annotations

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
