"""cram-sfi: symbolic fault injection for plans in the CRAM Planning Language."""

__version__ = "0.1.0"
