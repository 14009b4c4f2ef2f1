"""The calendar: universal time (seconds since 1900-01-01 00:00 GMT) to and from decoded time.

Both directions are exact. A time zone is a rational number of hours west of Greenwich, in
[-24, 24]; without one the host's zone would be used, and the host's zone is taken to be UTC
(docs/semantics.md). Two-digit years (0 to 99) name the year within 50 years of 2000.
"""

from __future__ import annotations

import datetime
import math
from fractions import Fraction

from cram_sfi.lisp.data import NIL
from cram_sfi.machine.builtins.registry import Values, builtin, type_error

EPOCH = datetime.datetime(1900, 1, 1)
SECONDS_PER_DAY = 86400
CENTURY_PIVOT = 2000


def require_time_zone(zone: object) -> int | Fraction:
    if not isinstance(zone, int | Fraction) or not -24 <= zone <= 24:
        raise type_error(zone, "(RATIONAL -24 24)")
    return zone


def _zone_seconds(zone: int | Fraction) -> int:
    return math.floor(zone * 3600)


@builtin("DECODE-UNIVERSAL-TIME")
def decode_universal_time(universal_time: object, time_zone: object = 0) -> Values:
    """(decode-universal-time universal-time [time-zone]): second, minute, hour, date, month,
    year, day of the week (0 is Monday), daylight-saving-p (NIL) and the zone."""
    if type(universal_time) is not int or universal_time < 0:
        raise type_error(universal_time, "UNSIGNED-BYTE")
    zone = require_time_zone(time_zone)
    days, seconds = divmod(universal_time - _zone_seconds(zone), SECONDS_PER_DAY)
    date = EPOCH + datetime.timedelta(days=days)
    hour, rest = divmod(seconds, 3600)
    minute, second = divmod(rest, 60)
    return Values((second, minute, hour, date.day, date.month, date.year, date.weekday(), NIL,
                   zone))


@builtin("ENCODE-UNIVERSAL-TIME")
def encode_universal_time(second: object, minute: object, hour: object, date: object,
                          month: object, year: object, time_zone: object = 0) -> int:
    for value, low, high in ((second, 0, 59), (minute, 0, 59), (hour, 0, 23), (date, 1, 31),
                             (month, 1, 12)):
        if type(value) is not int or not low <= value <= high:
            raise type_error(value, f"(INTEGER {low} {high})")
    if type(year) is not int or year < 0:
        raise type_error(year, "UNSIGNED-BYTE")
    zone = require_time_zone(time_zone)
    # A date past the end of its month counts on into the next, as in SBCL (February 30).
    days = (datetime.date(_full_year(year), month, 1) - EPOCH.date()).days + date - 1
    return days * SECONDS_PER_DAY + hour * 3600 + minute * 60 + second + _zone_seconds(zone)


def _full_year(year: int) -> int:
    if year >= 100:
        return year
    return CENTURY_PIVOT - 50 + (year - CENTURY_PIVOT + 50) % 100

