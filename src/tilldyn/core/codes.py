"""Integer codes by which the compiled core knows variants, dynamic-part kinds and laws.

The names live in ``tilldyn.models`` and ``tilldyn.control``; only the numbers live here.
"""

# How a term's static part acts (docs/physics.md, "Variants").
CLASSIC = 0  # C, always (paper eqs. 4, 6, 9)
MODIFIED = 1  # C * H(v), H(0) = 0 (paper eqs. 5, 7, 10)
SMOOTH = 2  # C * tanh(v / v_s)
EXACT = 3  # C sign(v); at v = 0 anything in [-C, C] (Coulomb: stick until the force exceeds C)

# How a dynamic part c * v**p is extended to v < 0.
LITERAL = 0  # v**p as written (integer p only: eps * v**2 stays even)
ODD = 1  # sign(v) * |v|**p: opposes motion

# Traction laws.
RELAY = 0  # paper eqs. 11-12
CONSTANT = 1
RAMP = 2
SERIES = 3

LAW_PARAMETERS = 8  # length of every law's parameter vector, padded with zeros
