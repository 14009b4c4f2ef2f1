"""A Lisp condition raised from Python code: the machine signals it where the code was called."""

from __future__ import annotations


class LispError(Exception):
    """A Lisp condition to signal at the builtin's call site.

    `condition_type` names a condition class (a standard one such as "TYPE-ERROR" is looked up in
    COMMON-LISP; "PKG:NAME" elsewhere); `message` is the report text; `slots` maps initarg names
    (without the colon, upper case, e.g. "DATUM", "EXPECTED-TYPE") to Lisp values.
    """

    def __init__(self, condition_type: str, message: str, **slots: object):
        super().__init__(message)
        self.condition_type = condition_type
        self.message = message
        self.slots = slots
