"""Reader speed: generates a large plan file in CRAM style, reads it, prints lines per second.

Usage: python benchmarks/reader_speed.py [--lines N] [--repeat R]
"""

from __future__ import annotations

import argparse
import time

from cram_sfi.lisp.data import PackageRegistry
from cram_sfi.reader import read_all

HEADER = """;;; Generated for the reader benchmark.
(defpackage :bench-plans
  (:nicknames #:bp)
  (:use #:common-lisp #:cram-prolog)
  (:export #:fetch-0))

(in-package :bench-plans)
"""

PLAN = '''
#| Plan {n}: fetch an object, with nested handlers.
   #| A nested comment. |# |#
(cpl:def-cram-function fetch-{n} (?object-designator ?search-location
                                  &key (retries {n}) ((:arm ?arm) :left) (speed 1.5d0))
  "Fetch the object of ?OBJECT-DESIGNATOR, searching near ?SEARCH-LOCATION."
  (declare (type desig:object-designator ?object-designator))
  (let ((?pose (desig:reference ?search-location))
        (attempts 0)
        (ratio 1/3))
    (cpl:with-retry-counters ((relocation-retries retries)
                              (regrasp-retries 1))
      (cpl:with-failure-handling
          (((or common-fail:navigation-low-level-failure
                common-fail:perception-object-not-found) (e)
             (roslisp:ros-warn (fetch plan) "Failure ~a, retrying (~d left)." e attempts)
             (incf attempts)
             (cpl:do-retry relocation-retries
               (setf ?search-location (desig:next-solution ?search-location))
               (when ?search-location
                 (cpl:retry)))
             (cpl:fail 'common-fail:object-unfetchable :object ?object-designator))
           (desig:designator-error (e)
             (declare (ignore e))
             (return nil)))
        (exe:perform (desig:an action
                               (type navigating)
                               (location (desig:a location (pose ?pose)))))
        #+cram-debug (format t "Looking at ~a~%" ?pose)
        #-(or sbcl ccl) (error "Unsupported Lisp")
        (let ((?object (exe:perform (desig:an action
                                              (type detecting)
                                              (object ?object-designator)))))
          (exe:perform (desig:a motion
                                (type moving-tcp)
                                (left-pose ?pose)
                                (speed speed)
                                (offset #(0.0 0.1 -0.25e0))
                                (gripper #\\Space)
                                (mask #xFF)))
          `(,?object :retries ,@(list retries ratio)))))))

(defun helper-{n} (x &optional (y 'default) &rest more)
  ;; A plain helper.
  (if (and (numberp x) (> x {n}))
      (list* x y more)
      (mapcar #'identity (list :too-small x "string with \\"escapes\\" in it"))))

(def-fact-group fetch-groundings-{n} (desig:action-grounding)
  (<- (desig:action-grounding ?action-designator (fetch-{n} ?object ?location))
    (spec:property ?action-designator (:type :fetching))
    (spec:property ?action-designator (:object ?object))
    (once (or (spec:property ?action-designator (:location ?location))
              (equal ?location nil)))))
'''


def generate(lines: int) -> str:
    """A file of at least `lines` lines: a package header and numbered plans."""
    chunks = [HEADER]
    count = HEADER.count("\n")
    number = 0
    while count < lines:
        chunk = PLAN.format(n=number)
        chunks.append(chunk)
        count += chunk.count("\n")
        number += 1
    return "".join(chunks)


def measure(text: str, repeat: int) -> tuple[float, float]:
    """The best wall-clock and the best CPU time of `repeat` reads of `text`, in seconds."""
    best_wall = best_cpu = float("inf")
    for _ in range(repeat):
        registry = PackageRegistry()
        wall, cpu = time.perf_counter(), time.process_time()
        read_all(text, "bench.lisp", registry)
        best_wall = min(best_wall, time.perf_counter() - wall)
        best_cpu = min(best_cpu, time.process_time() - cpu)
    return best_wall, best_cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lines", type=int, default=50_000)
    parser.add_argument("--repeat", type=int, default=3)
    options = parser.parse_args()
    text = generate(options.lines)
    lines = text.count("\n")
    wall, cpu = measure(text, options.repeat)
    print(f"read {lines} lines ({len(text)} characters) in {wall:.3f} s: "
          f"{lines / wall:,.0f} lines/s ({lines / cpu:,.0f} lines per CPU second)")


if __name__ == "__main__":
    main()
