"""The compiled core: plain floats in SI units, integer codes instead of names.

It imports nothing from the rest of tilldyn. Every variant and traction law runs through the
same compiled functions, compiled once and cached on disk.
"""
