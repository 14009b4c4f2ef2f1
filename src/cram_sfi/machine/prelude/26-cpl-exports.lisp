;;;; After 25-packages (DO-EXTERNAL-SYMBOLS).
;;; As the real CPL does, CRAM-LANGUAGE exports all of COMMON-LISP besides its own symbols:
;;; CRAM's packages (:use :cpl) alone. (The real one also shadows the arithmetic and
;;; comparison operators with versions that take fluents; here they are COMMON-LISP's.)
(do-external-symbols (symbol :common-lisp)
  (unless (string= (symbol-name symbol) "SLEEP")
    (export (list symbol) :cram-language)))
