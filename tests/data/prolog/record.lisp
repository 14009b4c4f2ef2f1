;;;; Runs the Prolog cases with CRAM's real cram-prolog in SBCL and prints, for each line of
;;;; queries.txt, a JSON line {"query": ..., "solutions": ...}: the solutions printed as
;;;; cram-sfi's tests print them (each solution's bindings sorted by variable name, lazy
;;;; lists expanded).
;;;;
;;;;   sbcl --script record.lisp CRAM_ROOT > expected.jsonl
;;;;
;;;; The systems are loaded from source with LOAD, in the order of their .asd files (no
;;;; ASDF, no Quicklisp). synchronization-tools does not load on SBCL 2.2 (it interns into
;;;; SB-KERNEL); cram-utilities only re-exports its barrier symbols, so a package with those
;;;; stands in.

(require :sb-concurrency)
(require :sb-posix)

(defvar *root* (second sb-ext:*posix-argv*))
(defvar *here* (directory-namestring *load-truename*))

(defun load-sources (directory names)
  (dolist (name names)
    (load (concatenate 'string *root* "/" directory name ".lisp"))))

(handler-bind ((warning #'muffle-warning))
  (load-sources "cram_3rdparty/alexandria/src/"
                '("package" "definitions" "binding" "strings" "conditions" "symbols" "macros"
                  "hash-tables" "control-flow" "functions" "lists" "types" "io" "arrays"
                  "sequences" "numbers" "features"))
  (defpackage :synchronization-tools
    (:export #:barrier #:cyclic-barrier #:make-synchronization-barrier
             #:with-synchronization-barrier #:with-synchronization-barriers #:enter-barrier
             #:break-barrier #:reset-cyclic-barrier #:increment-barrier-threshold
             #:decrement-barrier-threshold))
  (load-sources "cram_core/cram_utilities/src/"
                '("package" "utils" "macros" "threads" "lazy" "patmatch" "data-pool" "clos"
                  "time" "quad-tree" "deprecation" "file-cache"))
  (load-sources "cram_core/cram_prolog/src/"
                '("package" "prolog-handlers" "fact-groups" "prolog-facts" "prolog"
                  "built-in-predicates" "utils"))
  (load (concatenate 'string *here* "definitions.lisp")))

(in-package :prolog-cases)

(defun forced (term)
  "TERM with its lazy lists expanded."
  (cond ((and (consp term) (typep (cdr term) 'cut::lazy-cons-elem)) (forced (cut:force-ll term)))
        ((consp term) (cons (forced (car term)) (forced (cdr term))))
        (t term)))

(defun printed-solutions (query)
  (let ((*package* (find-package :prolog-cases))
        (*print-pretty* nil))
    (prin1-to-string
     (mapcar (lambda (solution)
               (sort (mapcar (lambda (binding) (cons (car binding) (forced (cdr binding))))
                             solution)
                     #'string< :key (lambda (binding) (symbol-name (car binding)))))
             (forced (prolog query))))))

(defun json-string (text)
  (with-output-to-string (out)
    (write-char #\" out)
    (loop for char across text
          do (case char
               (#\" (write-string "\\\"" out))
               (#\\ (write-string "\\\\" out))
               (#\Newline (write-string "\\n" out))
               (t (write-char char out))))
    (write-char #\" out)))

(with-open-file (queries (concatenate 'string cl-user::*here* "queries.txt"))
  (loop for line = (read-line queries nil)
        while line
        do (let ((solutions (let ((*standard-output* (make-broadcast-stream))
                                  (*error-output* (make-broadcast-stream)))
                              (handler-bind ((warning #'muffle-warning))
                                (printed-solutions
                                 (let ((*package* (find-package :prolog-cases)))
                                   (read-from-string line)))))))
             (format t "{\"query\": ~a, \"solutions\": ~a}~%"
                     (json-string line) (json-string solutions)))))
