"""The native builtins: importing this package registers every one in `registry.BUILTINS`."""

import importlib
import importlib.util

from cram_sfi.machine.builtins import (
    arrays,
    bits,
    environment,
    files,
    floats,
    hash_tables,
    lists,
    numbers,
    output_streams,
    packages,
    pathnames,
    places,
    predicates,
    pretty,
    random_states,
    sbcl,
    sequences,
    strings,
    symbols,
    times,
)

# Registered when present (the format engine is being written alongside).
OPTIONAL_MODULES = ("format", "printing", "places")

for _module in OPTIONAL_MODULES:
    if importlib.util.find_spec(f"{__name__}.{_module}") is not None:
        importlib.import_module(f"{__name__}.{_module}")

__all__ = ["arrays", "bits", "environment", "files", "floats", "hash_tables", "lists",
           "numbers", "output_streams", "packages", "pathnames", "places", "predicates",
           "pretty", "random_states", "sbcl", "sequences", "strings", "symbols", "times"]
