;;;; Records, for every function of the COMMON-LISP package, the shape SBCL declares for each
;;;; positional argument: what a value of unknown shape must be taken to be when it is passed
;;;; there (src/cram_sfi/machine/builtins/argument_shapes.txt).
;;;; Run: sbcl --script tools/record-argument-shapes.lisp > src/cram_sfi/machine/builtins/argument_shapes.txt
(require :sb-introspect)

(defun shape-of-type (type)
  "The shape class of an argument type: the coarsest one of ours the type fits in."
  (flet ((within (super) (ignore-errors (values (subtypep type super)))))
    (cond ((eq type t) "T")
          ((within 'null) "T")
          ((within 'cons) "CONS")
          ((within 'list) "LIST")
          ((within 'integer) "INTEGER")
          ((within 'number) "NUMBER")
          ((within 'sequence) "SEQUENCE")
          ((and (within '(or function symbol)) (subtypep 'function type)) "FUNCTION")
          (t "T"))))

(defun positional-shapes (lambda-list)
  "Shapes of the required and optional arguments, then \"&REST\" and the rest's shape; keyword
arguments are left out (their values are rarely of unknown shape)."
  (let ((shapes '()))
    (loop for rest on lambda-list
          for item = (car rest)
          do (cond ((eq item '&optional))
                   ((eq item '&rest)
                    (push "&REST" shapes)
                    (push (shape-of-type (cadr rest)) shapes)
                    (return))
                   ((eq item '&key) (return))
                   ((member item lambda-list-keywords) (return))
                   (t (push (shape-of-type item) shapes))))
    (nreverse shapes)))

(let ((lines '()))
  (do-external-symbols (symbol :common-lisp)
    (when (and (fboundp symbol) (not (macro-function symbol)) (not (special-operator-p symbol)))
      (let ((type (sb-introspect:function-type symbol)))
        (when (and (consp type) (eq (first type) 'function) (listp (second type)))
          (let ((shapes (positional-shapes (second type))))
            (when (some (lambda (shape) (not (member shape '("T" "&REST") :test #'string=)))
                        shapes)
              (push (format nil "~a~{ ~a~}" (symbol-name symbol) shapes) lines)))))))
  (format t ";; Written by tools/record-argument-shapes.lisp from SBCL ~a.~%"
          (lisp-implementation-version))
  (format t "~{~a~%~}" (sort lines #'string<)))
