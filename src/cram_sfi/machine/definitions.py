"""The modules whose primitives the image installs besides primitives.py's: importing this
module registers them in PRIMITIVES."""

from cram_sfi.machine import setf, structures  # noqa: F401
