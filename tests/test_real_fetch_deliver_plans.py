"""CRAM's real fetch-and-deliver plans (cram_pr2/cram_pr2_fetch_deliver_plans with everything it
depends on, by its .asd), analysed unmodified with --assume-unknown and the default limits
(skipped when CRAM_ROOT, the root of a CRAM checkout, is not set).

Each action's verdict and findings are pinned, each with the reason it really escapes, worked
out from reading the plan code (paths below: fetch-and-deliver-plans.lisp of the plans,
check-collisions.lisp of cram_pr2_projection_reasoning, atomic-action-plans.lisp of
cram_common/cram_mobile_pick_place_plans)."""

from __future__ import annotations

import functools
import json

import pytest

from cram_sfi.cli import main
from cram_tree import cram_root

FETCH_DELIVER = "cram_pr2/cram_pr2_fetch_deliver_plans/cram-pr2-fetch-deliver-plans.asd"
CF = "COMMON-FAIL:"


@functools.cache
def _reports(root: str, actions: tuple[str, ...]) -> dict[str, dict]:
    """One load of the plans, every action analysed in it (the load takes most of the time)."""
    import contextlib
    import io

    out = io.StringIO()
    argv = ["check", "--quiet", "--assume-unknown", "--systems", root,
            f"{root}/{FETCH_DELIVER}", "--format", "json"]
    for action in actions:
        argv += ["--action", action]
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
        main(argv)
    return {plan["plan"]: plan for plan in json.loads(out.getvalue())["plans"]}


PINNED = ("navigating", "turning-towards")


@pytest.fixture
def report():
    root = str(cram_root())
    return lambda action: _reports(root, PINNED)[action]


def findings(plan: dict) -> set[tuple[str, str | None]]:
    return {(f["failure"], f["origin"] and f"{f['origin']['file'].rsplit('/', 1)[-1]}:"
                                           f"{f['origin']['line']}")
            for f in plan["findings"]}


def test_navigating_is_complete(report):
    plan = report("navigating")
    assert plan["incomplete_reasons"] == []
    assert plan["verdict"] == "escapes"


def test_navigating_lets_the_collision_check_failures_escape(report):
    # go-without-collisions calls check-navigating-collisions outside any handler of its own.
    # There a location that cannot be referenced (designator-error) becomes
    # NAVIGATION-GOAL-IN-COLLISION (:46); a pose in collision (drive's
    # navigation-pose-unreachable) is retried with the next sample, and when the designator
    # has none left (:65) or the 30 retries are used up (:71) it fails the same way. The
    # going action's own low-level failures are handled by `(return)`.
    assert findings(report("navigating")) == {
        (f"{CF}NAVIGATION-GOAL-IN-COLLISION", "check-collisions.lisp:46"),
        (f"{CF}NAVIGATION-GOAL-IN-COLLISION", "check-collisions.lisp:65"),
        (f"{CF}NAVIGATION-GOAL-IN-COLLISION", "check-collisions.lisp:71")}


def test_turning_towards_is_complete(report):
    plan = report("turning-towards")
    assert plan["incomplete_reasons"] == []
    assert plan["verdict"] == "escapes"


def test_turning_towards_lets_the_ptu_failure_of_its_recovery_escape(report):
    # turn-towards looks at the target (look-at, atomic-action-plans.lisp:281). look-at's own
    # with-failure-handling has an empty body (its parentheses close after the handler), so a
    # PTU failure of the motion leaves look-at. turn-towards's handler (ptu-low-level-failure)
    # then turns the base (navigating) and looks forward (:293) inside the handler, where no
    # handler of its own cluster applies: the PTU failures of that look escape (:293). The
    # outer handlers turn a designator-error of referencing the target (:74) and a navigation
    # high-level failure of the turn (:81) into LOOKING-HIGH-LEVEL-FAILURE; when the one
    # retry is used up, the handler fails the same way (:103).
    assert findings(report("turning-towards")) == {
        (f"{CF}PTU-LOW-LEVEL-FAILURE", "atomic-action-plans.lisp:293"),
        (f"{CF}PTU-GOAL-NOT-REACHED", "atomic-action-plans.lisp:293"),
        (f"{CF}LOOKING-HIGH-LEVEL-FAILURE", "fetch-and-deliver-plans.lisp:74"),
        (f"{CF}LOOKING-HIGH-LEVEL-FAILURE", "fetch-and-deliver-plans.lisp:81"),
        (f"{CF}LOOKING-HIGH-LEVEL-FAILURE", "fetch-and-deliver-plans.lisp:103")}
