"""The ``pysph-f`` command line (also ``python -m pysph_f``): :mod:`.commands` parses
and runs the commands, :mod:`.report` writes the text of ``cases`` and ``info``."""

from .commands import main

__all__ = ["main"]
