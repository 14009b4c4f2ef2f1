;;; case: make-package-uses-no-package-by-default
(package-use-list (make-package "PK-DEFAULT-USE"))

;;; case: make-package-of-an-existing-name-is-a-package-error
(make-package "COMMON-LISP-USER")

;;; case: make-package-takes-nicknames-and-use
(let ((p (make-package "PK-NICK" :nicknames '("PK-N1") :use '("COMMON-LISP"))))
  (list (package-nicknames p) (eq (find-package "PK-N1") p)
        (mapcar #'package-name (package-use-list p))))

;;; case: export-makes-a-symbol-external
(let ((p (make-package "PK-EXPORT")))
  (export (intern "X" p) p)
  (nth-value 1 (find-symbol "X" p)))

;;; case: export-of-an-inaccessible-symbol-is-a-package-error
(progn (make-package "PK-EXPORT2")
       (export (intern "Y" (make-package "PK-OTHER")) "PK-EXPORT2"))

;;; case: export-imports-an-inherited-symbol
(let ((p (make-package "PK-EXPORT3" :use '("COMMON-LISP"))))
  (export 'car p)
  (list (nth-value 1 (find-symbol "CAR" p)) (eq (find-symbol "CAR" p) 'car)))

;;; case: exported-symbol-is-inherited-by-users
(let* ((lib (make-package "PK-LIB")) (user (make-package "PK-USER" :use (list lib))))
  (export (intern "F" lib) lib)
  (multiple-value-list (find-symbol "F" user)))

;;; case: export-with-a-conflict-in-a-user-is-a-package-error
(let* ((lib (make-package "PK-LIB2")) (user (make-package "PK-USER2" :use (list lib))))
  (intern "G" user)
  (handler-case (export (intern "G" lib) lib) (package-error () :conflict)))

;;; case: unexport-makes-a-symbol-internal-again
(let* ((lib (make-package "PK-LIB3")) (user (make-package "PK-USER3" :use (list lib))))
  (export (intern "H" lib) lib)
  (list (unexport (find-symbol "H" lib) lib) (nth-value 1 (find-symbol "H" lib))
        (find-symbol "H" user)))

;;; case: use-package-with-a-name-conflict-is-a-package-error
(let ((p (make-package "PK-USE")))
  (intern "CAR" p)
  (handler-case (use-package "COMMON-LISP" p) (package-error () :conflict)))

;;; case: use-package-and-unuse-package
(let ((p (make-package "PK-USE2")))
  (list (use-package "COMMON-LISP" p) (eq (find-symbol "CAR" p) 'car)
        (unuse-package "COMMON-LISP" p) (package-use-list p) (find-symbol "CAR" p)))

;;; case: use-package-of-a-missing-package-is-a-package-error
(use-package "PK-NO-SUCH-PACKAGE" (make-package "PK-USE3"))

;;; case: package-used-by-list-lists-the-users
(let* ((lib (make-package "PK-LIB4")))
  (make-package "PK-USER4" :use (list lib))
  (mapcar #'package-name (package-used-by-list lib)))

;;; case: import-makes-a-symbol-present
(let ((p (make-package "PK-IMPORT")))
  (list (import 'car p) (multiple-value-list (find-symbol "CAR" p))))

;;; case: import-gives-a-homeless-symbol-a-home
(let ((p (make-package "PK-IMPORT2")) (s (make-symbol "HOMELESS")))
  (import s p)
  (package-name (symbol-package s)))

;;; case: import-with-a-name-conflict-is-a-package-error
(let ((p (make-package "PK-IMPORT3" :use '("COMMON-LISP"))))
  (handler-case (import (intern "CAR" (make-package "PK-IMPORT4")) p)
    (package-error () :conflict)))

;;; case: import-of-a-non-symbol-is-a-type-error
(import 5)

;;; case: shadow-hides-an-inherited-symbol
(let ((p (make-package "PK-SHADOW" :use '("COMMON-LISP"))))
  (shadow "CAR" p)
  (list (eq (find-symbol "CAR" p) 'car) (package-name (symbol-package (find-symbol "CAR" p)))
        (mapcar #'symbol-name (package-shadowing-symbols p))))

;;; case: shadowing-import-replaces-a-present-symbol
(let* ((p (make-package "PK-SHIMPORT")) (old (intern "CAR" p)))
  (shadowing-import 'car p)
  (list (eq (find-symbol "CAR" p) 'car) (symbol-package old)
        (equal (package-shadowing-symbols p) '(car))))

;;; case: shadowing-import-allows-use-of-a-conflicting-package
(let ((p (make-package "PK-SHIMPORT2")))
  (shadowing-import (intern "CAR" (make-package "PK-SHIMPORT3")) p)
  (use-package "COMMON-LISP" p)
  (eq (find-symbol "CAR" p) 'car))

;;; case: unintern-removes-a-symbol-and-its-home
(let* ((p (make-package "PK-UNINTERN")) (s (intern "U" p)))
  (list (unintern s p) (symbol-package s) (unintern s p) (find-symbol "U" p)))

;;; case: rename-package-replaces-name-and-nicknames
(let ((p (make-package "PK-RENAME" :nicknames '("PK-R1"))))
  (rename-package p "PK-RENAMED" '("PK-R2"))
  (list (package-name p) (package-nicknames p) (find-package "PK-RENAME")
        (find-package "PK-R1") (eq (find-package "PK-R2") p)))

;;; case: rename-package-to-a-taken-name-is-a-package-error
(rename-package (make-package "PK-RENAME2") "COMMON-LISP-USER")

;;; case: delete-package-unhomes-its-symbols
(let* ((p (make-package "PK-DELETE")) (s (intern "S" p)))
  (list (delete-package p) (package-name p) (symbol-package s) (delete-package p)
        (find-package "PK-DELETE")))

;;; case: delete-package-of-a-missing-name-is-a-package-error
(delete-package "PK-NO-SUCH-PACKAGE")

;;; case: delete-package-used-by-another-is-a-package-error
(let ((lib (make-package "PK-LIB5")))
  (make-package "PK-USER5" :use (list lib))
  (handler-case (delete-package lib) (package-error () :used)))

;;; case: list-all-packages-includes-made-packages
(let ((p (make-package "PK-LISTED")))
  (list (and (member p (list-all-packages)) t)
        (and (member (find-package "COMMON-LISP") (list-all-packages)) t)))

;;; case: find-all-symbols-finds-symbols-of-a-name
(let ((a (intern "PK-FIND-ALL" (make-package "PK-FA1")))
      (b (intern "PK-FIND-ALL" (make-package "PK-FA2"))))
  (let ((found (find-all-symbols "PK-FIND-ALL")))
    (list (and (member a found) t) (and (member b found) t))))

;;; case: do-symbols-visits-present-and-inherited-symbols
(let* ((lib (make-package "PK-DO1")) (p (make-package "PK-DO2" :use (list lib))))
  (export (intern "E" lib) lib)
  (intern "I" p)
  (let ((names '()))
    (do-symbols (s p) (push (symbol-name s) names))
    (sort names #'string<)))

;;; case: do-external-symbols-visits-external-symbols-only
(let ((p (make-package "PK-DO3")))
  (export (intern "E1" p) p)
  (intern "I1" p)
  (let ((names '()))
    (do-external-symbols (s p (sort names #'string<)) (push (symbol-name s) names))))

;;; case: do-all-symbols-reaches-symbols-of-every-package
(let ((s (intern "PK-DO-ALL-MARK" (make-package "PK-DO4"))) (seen nil))
  (do-all-symbols (x) (when (eq x s) (setq seen t)))
  seen)

;;; case: with-package-iterator-gives-symbol-status-and-package
(let ((p (make-package "PK-ITER")))
  (export (intern "A" p) p)
  (with-package-iterator (next p :external)
    (multiple-value-bind (more symbol status package) (next)
      (list more (symbol-name symbol) status (eq package p) (multiple-value-list (next))))))

;;; case: package-functions-take-the-current-package-by-default
(let ((*package* (make-package "PK-CURRENT")))
  (export (intern "X"))
  (nth-value 1 (find-symbol "X")))
