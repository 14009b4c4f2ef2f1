"""SETF and the macros built on places (PSETF PSETQ PUSH POP PUSHNEW INCF DECF ROTATEF SHIFTF
MULTIPLE-VALUE-SETQ WITH-SLOTS WITH-ACCESSORS): each expansion must behave under SBCL as the
original does. Conses and vectors are immutable in the machine, so where a case observes the
sharing CL's mutation would show, its reference states the functional result instead."""

import pytest

from cram_sfi.lisp.data import cl_symbol, lisp_list
from expander_support import Case, DifferentialSuite, read_form

POINT = ("(defclass point () ((x :initarg :x :accessor point-x) "
         "(y :initarg :y :accessor point-y)))\n")

CASES = [Case(*spec) for spec in [
    ("setf-variable", "(let ((x 1)) (list (setf x 2) x))"),
    ("setf-pairs", "(let (x y) (list (setf x 1 y (+ x 1)) x y))"),
    ("setf-nothing", "(setf)"),
    ("setf-values-of-value", "(let (x) (multiple-value-list (setf x (values 1 2))))"),
    ("setf-gethash", "(let ((h (make-hash-table))) (list (setf (gethash 'k h) 5) "
                     "(gethash 'k h)))"),
    ("setf-gethash-default", "(let ((h (make-hash-table))) (setf (gethash 'k h 0) 7) "
                             "(gethash 'k h))"),
    ("setf-gethash-order", "(let ((h (make-hash-table)) (n 0)) (setf (gethash (incf n) h) "
                           "(* 10 n)) (list n (gethash 1 h)))"),
    ("setf-slot-value", POINT + "(let ((p (make-instance 'point :x 1))) "
                                "(list (setf (slot-value p 'x) 5) (slot-value p 'x)))"),
    ("setf-accessor", POINT + "(let ((p (make-instance 'point :x 1))) (setf (point-x p) 8) "
                              "(point-x p))"),
    ("setf-symbol-value", "(defvar *v* 1)\n(list (setf (symbol-value '*v*) 3) *v*)"),
    ("setf-user-setf-function", "(defun (setf my-head) (new list) (cons new (cdr list)))\n"
                                "(let ((l (list 1 2))) (setf (my-head l) 9))"),
    ("setf-car", "(let ((l (list 1 2 3))) (list (setf (car l) 'a) l))"),
    ("setf-cdr", "(let ((l (list 1 2 3))) (setf (cdr l) '(b)) l)"),
    ("setf-first-rest", "(let ((l (list 1 2 3))) (setf (first l) 'a (rest l) '(z)) l)"),
    ("setf-cadr", "(let ((l (list 1 2 3))) (setf (cadr l) 'b) l)"),
    ("setf-cddr", "(let ((l (list 1 2 3 4))) (setf (cddr l) nil) l)"),
    ("setf-caar", "(let ((l (list (list 1 2) 3))) (setf (caar l) 'x) l)"),
    ("setf-cadddr", "(let ((l (list 1 2 3 4 5))) (setf (cadddr l) 'd) l)"),
    ("setf-second-third", "(let ((l (list 1 2 3))) (setf (second l) 'b (third l) 'c) l)"),
    ("setf-tenth", "(let ((l (list 1 2 3 4 5 6 7 8 9 10))) (setf (tenth l) 'x) l)"),
    ("setf-nth", "(let ((l (list 1 2 3))) (setf (nth 1 l) 'b) l)"),
    ("setf-nth-order", "(let ((l (list 1 2 3)) (i 0)) (setf (nth (incf i) l) (* 10 i)) l)"),
    ("setf-nth-too-short", "(let ((l (list 1 2))) (setf (nth 5 l) 'x) l)"),
    ("setf-car-of-nil", "(let ((l nil)) (setf (car l) 1) l)"),
    ("setf-nthcdr", "(let ((l (list 1 2 3))) (setf (nthcdr 1 l) '(x y)) l)",
     "(list 1 'x 'y)"),
    ("setf-getf-existing", "(let ((p (list :a 1 :b 2))) (setf (getf p :b) 20) p)"),
    ("setf-getf-missing", "(let ((p (list :a 1))) (list (setf (getf p :c) 3) p))"),
    ("setf-getf-empty", "(let ((p nil)) (setf (getf p :a) 1) p)"),
    ("setf-getf-default", "(let ((p nil)) (setf (getf p :a 0) 1) p)"),
    ("setf-aref", "(let ((v (vector 1 2 3))) (list (setf (aref v 1) 'b) v))"),
    ("setf-aref-order", "(let ((v (vector 1 2 3)) (i 0)) (setf (aref v (incf i)) (* 10 (incf i)))"
                        " (list i v))"),
    ("setf-svref", "(let ((v (vector 1 2 3))) (setf (svref v 0) 'a) v)"),
    ("setf-char", "(let ((s (copy-seq \"abc\"))) (setf (char s 1) #\\x) s)"),
    ("setf-elt-list", "(let ((l (list 1 2 3))) (setf (elt l 2) 'c) l)"),
    ("setf-elt-vector", "(let ((v (vector 1 2 3))) (setf (elt v 0) 'a) v)"),
    ("setf-nested-gethash", "(let ((h (make-hash-table))) (setf (gethash 'k h) (list 1 2 3)) "
                            "(setf (cadr (gethash 'k h)) 'b) (gethash 'k h))"),
    ("setf-nested-slot", POINT + "(let ((p (make-instance 'point :x (list 1 2)))) "
                                 "(setf (car (slot-value p 'x)) 'a) (point-x p))"),
    ("setf-nested-accessor", POINT + "(let ((p (make-instance 'point :x (vector 1 2)))) "
                                     "(setf (aref (point-x p) 1) 'b) (point-x p))"),
    ("setf-nested-aref-in-list", "(let ((l (list (vector 1 2) 3))) (setf (aref (car l) 0) 'a) l)"),
    ("setf-getf-in-gethash", "(let ((h (make-hash-table))) (setf (getf (gethash 'k h) :a) 1) "
                             "(setf (getf (gethash 'k h) :b) 2) (gethash 'k h))"),
    ("setf-values", "(let (a b) (list (multiple-value-list (setf (values a b) (floor 7 2))) "
                    "a b))"),
    ("setf-values-fewer", "(let (a b c) (setf (values a b c) (values 1 2)) (list a b c))"),
    ("setf-values-places", "(let ((l (list 1 2)) x) (setf (values (car l) x) (values 'a 'b)) "
                           "(list l x))"),
    ("setf-the", "(let ((x 1)) (setf (the integer x) 5) x)"),
    ("setf-the-car", "(let ((l (list 1 2))) (setf (the integer (car l)) 5) l)"),
    ("setf-macro-place", "(defmacro my-second (x) (list 'car (list 'cdr x)))\n"
                         "(let ((l (list 1 2 3))) (setf (my-second l) 'b) l)"),
    ("setf-shared-structure", "(let* ((a (list 1 2)) (b a)) (setf (car a) 9) (list a b))",
     "(list (list 9 2) (list 1 2))"),
    ("psetf-swap", "(let ((a 1) (b 2)) (list (psetf a b b a) a b))"),
    ("psetf-list", "(let ((l (list 1 2 3))) (psetf (car l) (caddr l) (caddr l) (car l)) l)"),
    ("psetf-same-cons", "(let ((l (list 1 2))) (psetf (car l) 'a (cdr l) '(b)) l)"),
    ("psetf-order", "(let ((n 0) (v (vector 0 0 0 0 0))) (psetf (aref v (incf n)) (incf n) "
                    "(aref v (incf n)) (incf n)) (list n v))"),
    ("psetq-swap", "(let ((a 1) (b 2)) (list (psetq a b b a) a b))"),
    ("psetq-rotate", "(let ((a 1) (b 2) (c 3)) (psetq a b b c c a) (list a b c))"),
    ("psetq-nothing", "(psetq)"),
    ("push-variable", "(let ((l '(2))) (list (push 1 l) l))"),
    ("push-car", "(let ((l (list nil 'x))) (push 1 (car l)) (push 2 (car l)) l)"),
    ("push-gethash", "(let ((h (make-hash-table))) (push 1 (gethash 'k h)) (push 2 (gethash 'k h))"
                     " (gethash 'k h))"),
    ("push-order", "(let ((v (vector nil nil))) (push (progn (princ 'item) 1) "
                   "(aref v (progn (princ 'index) 1))) v)"),
    ("push-item-changes-place", "(let ((l (list 1))) (push (progn (setq l (list 'new)) 0) l) l)"),
    ("push-slot", POINT + "(let ((p (make-instance 'point :x nil))) (push 1 (point-x p)) "
                          "(push 2 (slot-value p 'x)) (point-x p))"),
    ("pop-variable", "(let ((l (list 1 2 3))) (list (pop l) l))"),
    ("pop-empty", "(let ((l nil)) (list (pop l) l))"),
    ("pop-cdr", "(let ((l (list 1 2 3))) (list (pop (cdr l)) l))"),
    ("pop-gethash", "(let ((h (make-hash-table))) (setf (gethash 'k h) (list 1 2)) "
                    "(list (pop (gethash 'k h)) (gethash 'k h)))"),
    ("pushnew-absent", "(let ((l (list 1 2))) (pushnew 3 l) l)"),
    ("pushnew-present", "(let ((l (list 1 2))) (pushnew 2 l) l)"),
    ("pushnew-test", "(let ((l (list \"a\"))) (pushnew \"a\" l :test #'equal) "
                     "(pushnew \"b\" l :test #'equal) l)"),
    ("pushnew-key", "(let ((l (list '(a . 1)))) (pushnew '(a . 2) l :key #'car) l)"),
    ("pushnew-order", "(let ((l nil)) (pushnew (progn (princ 'i) 1) l :test (progn (princ 't) "
                      "#'eql)) l)"),
    ("pushnew-gethash", "(let ((h (make-hash-table))) (pushnew 1 (gethash 'k h)) "
                        "(pushnew 1 (gethash 'k h)) (gethash 'k h))"),
    ("incf-variable", "(let ((x 1)) (list (incf x) x))"),
    ("incf-delta", "(let ((x 1)) (incf x 10) x)"),
    ("incf-delta-modifies", "(let ((x 1)) (incf x (incf x)) x)"),
    ("decf-variable", "(let ((x 5)) (list (decf x) (decf x 2) x))"),
    ("incf-aref", "(let ((v (vector 1 2)) (i 0)) (incf (aref v (incf i)) 10) (list i v))"),
    ("incf-gethash-default", "(let ((h (make-hash-table))) (incf (gethash 'k h 0)) "
                             "(incf (gethash 'k h 0) 5) (gethash 'k h))"),
    ("incf-car", "(let ((l (list 1 2))) (incf (car l)) (decf (cadr l) 3) l)"),
    ("incf-slot", POINT + "(let ((p (make-instance 'point :x 1))) (incf (point-x p) 4) "
                          "(incf (slot-value p 'x)) (point-x p))"),
    ("incf-getf", "(let ((p (list :n 1))) (incf (getf p :n)) (incf (getf p :m 0) 5) p)"),
    ("incf-float", "(let ((x 1)) (incf x 0.5) x)"),
    ("rotatef-two", "(let ((a 1) (b 2)) (list (rotatef a b) a b))"),
    ("rotatef-three", "(let ((a 1) (b 2) (c 3)) (rotatef a b c) (list a b c))"),
    ("rotatef-list", "(let ((l (list 1 2 3))) (rotatef (car l) (caddr l)) l)"),
    ("rotatef-vector", "(let ((v (vector 'a 'b 'c))) (rotatef (aref v 0) (aref v 2)) v)"),
    ("rotatef-one", "(let ((a 1)) (rotatef a) a)"),
    ("rotatef-none", "(rotatef)"),
    ("rotatef-gethash", "(let ((h (make-hash-table))) (setf (gethash 1 h) 'one (gethash 2 h) 'two)"
                        " (rotatef (gethash 1 h) (gethash 2 h)) (list (gethash 1 h) "
                        "(gethash 2 h)))"),
    ("shiftf-two", "(let ((a 1) (b 2)) (list (shiftf a b 3) a b))"),
    ("shiftf-one", "(let ((a 1)) (list (shiftf a 2) a))"),
    ("shiftf-list", "(let ((l (list 1 2 3))) (list (shiftf (car l) (cadr l) 'new) l))"),
    ("shiftf-order", "(let ((a 1) (b 2)) (shiftf a b (progn (princ (list a b)) 9)) (list a b))"),
    ("mv-setq-basic", "(let (q r) (list (multiple-value-setq (q r) (floor 7 2)) q r))"),
    ("mv-setq-fewer-values", "(let ((a 1) (b 2)) (multiple-value-setq (a b) (values 9)) "
                             "(list a b))"),
    ("mv-setq-no-vars", "(multiple-value-setq () (values 1 2))"),
    ("mv-setq-primary", "(let (a) (multiple-value-list (multiple-value-setq (a) "
                        "(values 1 2))))"),
    ("with-slots-read", POINT + "(let ((p (make-instance 'point :x 1 :y 2))) "
                                "(with-slots (x y) p (list x y)))"),
    ("with-slots-renamed", POINT + "(let ((p (make-instance 'point :x 1 :y 2))) "
                                   "(with-slots ((a x) (b y)) p (+ a b)))"),
    ("with-slots-setf", POINT + "(let ((p (make-instance 'point :x 1 :y 2))) "
                                "(with-slots (x y) p (setf x 10) (incf y)) "
                                "(list (point-x p) (point-y p)))"),
    ("with-slots-setq", POINT + "(let ((p (make-instance 'point :x 1 :y 2))) "
                                "(with-slots (x) p (setq x 7)) (point-x p))"),
    ("with-slots-push", POINT + "(let ((p (make-instance 'point :x nil))) "
                                "(with-slots (x) p (push 1 x) (push 2 x)) (point-x p))"),
    ("with-slots-once", POINT + "(let ((n 0) (p (make-instance 'point :x 1))) "
                                "(with-slots (x) (progn (incf n) p) (list x x n)))"),
    ("with-slots-shadowed", POINT + "(let ((p (make-instance 'point :x 1))) "
                                    "(with-slots (x) p (let ((x 5)) (setf x 6)) (point-x p)))"),
    ("with-slots-declare", POINT + "(let ((p (make-instance 'point :x 1))) "
                                   "(with-slots (x) p (declare (ignorable x)) 'ok))"),
    ("with-accessors-read", POINT + "(let ((p (make-instance 'point :x 1 :y 2))) "
                                    "(with-accessors ((a point-x) (b point-y)) p (list a b)))"),
    ("with-accessors-setf", POINT + "(let ((p (make-instance 'point :x 1 :y 2))) "
                                    "(with-accessors ((a point-x)) p (setf a 5) (incf a)) "
                                    "(point-x p))"),
]]


def my_second(form, env):
    """The test's own macro place, also defined under SBCL: (my-second x) = (car (cdr x))."""
    return lisp_list([cl_symbol("CAR"), lisp_list([cl_symbol("CDR"), form.cdr.car])])


SUITE = DifferentialSuite("places", CASES, {read_form("my-second"): my_second})


@pytest.fixture(scope="module")
def sbcl_run():
    return SUITE.sbcl_run()


@pytest.mark.parametrize("case", CASES, ids=lambda case: case.name)
def test_expansion_agrees_with_sbcl(case, sbcl_run):
    SUITE.check_against_sbcl(case, sbcl_run)


def test_expansions_call_no_macro_but_core(sbcl_run):
    assert sbcl_run.leftover_macros == []


@pytest.mark.parametrize("case", CASES, ids=lambda case: case.name)
def test_expansion_is_the_recorded_one(case):
    SUITE.check_recorded(case)
