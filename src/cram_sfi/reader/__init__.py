"""The Lisp reader: plan files as text -> Lisp data with source spans."""

from cram_sfi.reader.errors import ReaderError
from cram_sfi.reader.features import DEFAULT_FEATURES, feature_name
from cram_sfi.reader.reader import EOF, Reader, read_all
from cram_sfi.reader.readtable import Readtable, standard_readtable

__all__ = ["DEFAULT_FEATURES", "EOF", "Reader", "ReaderError", "Readtable", "feature_name",
           "read_all", "standard_readtable"]
