;;; case: probe-file-of-a-missing-file-is-nil
(probe-file "/nonexistent/x")

;;; case: open-of-a-missing-file-for-input-is-a-file-error
(handler-case (open "/nonexistent/x") (file-error () :file-error))

;;; case: open-with-if-does-not-exist-nil-returns-nil
(open "/nonexistent/x" :if-does-not-exist nil)

;;; case: with-open-file-for-output-writes-to-a-stream
(with-open-file (s "/dev/null" :direction :output :if-exists :overwrite
                                :if-does-not-exist :create)
  (list (format s "hello ~a" 1) (write-line "x" s) (output-stream-p s)
        (typep s 'file-stream) (streamp s)))

;;; case: with-open-file-closes-its-stream
(let ((kept nil))
  (with-open-file (s "/dev/null" :direction :output :if-exists :overwrite
                                  :if-does-not-exist :create)
    (setq kept s))
  (open-stream-p kept))

;;; case: open-for-probe-of-a-missing-file-is-nil
(open "/nonexistent/x" :direction :probe)

;;; case: truename-of-a-missing-file-is-a-file-error
(handler-case (truename "/nonexistent/x") (file-error () :file-error))

;;; case: delete-file-of-a-missing-file-is-a-file-error
(handler-case (delete-file "/nonexistent/x") (file-error () :file-error))

;;; case: rename-file-of-a-missing-file-is-a-file-error
(handler-case (rename-file "/nonexistent/x" "/nonexistent/y") (file-error () :file-error))

;;; case: file-write-date-of-a-missing-file-is-a-file-error
(handler-case (file-write-date "/nonexistent/x") (file-error () :file-error))

;;; case: file-author-of-a-missing-file-is-a-file-error
(handler-case (file-author "/nonexistent/x") (file-error () :file-error))

;;; case: load-of-a-missing-file-is-a-file-error
(handler-case (load "/nonexistent/x.lisp") (file-error () :file-error))

;;; case: load-with-if-does-not-exist-nil-returns-nil
(load "/nonexistent/x.lisp" :if-does-not-exist nil)

;;; case: directory-of-missing-files-is-empty
(directory "/nonexistent/*.x")

;;; case: load-and-compile-variables-have-sbcl-defaults
(list *load-verbose* *load-print* *compile-verbose* *compile-print* *compile-file-pathname*
      *compile-file-truename* *modules*)

;;; case: provide-adds-to-modules
(let ((*modules* '()))
  (list (provide :my-module) *modules* (provide "MY-MODULE") *modules*))

;;; case: lisp-implementation-type-is-sbcl
(list (lisp-implementation-type) (machine-type) (software-type) (short-site-name)
      (long-site-name))

;;; case: the-features-include-common-lisp-and-sbcl
(list (and (member :common-lisp *features*) t) (and (member :sbcl *features*) t))

;;; case: repl-variables-are-bound
(list (boundp '+) (boundp '++) (boundp '+++) (boundp '*) (boundp '**) (boundp '***)
      (boundp '/) (boundp '//) (boundp '///) (boundp '-))

;;; case: macroexpand-hook-is-funcall
*macroexpand-hook*

;;; case: apropos-list-finds-symbols-by-part-of-their-name
(let ((p (make-package "APROPOS-TEST")))
  (intern "SOME-LONG-NAME-XYZZY" p)
  (intern "OTHER" p)
  (mapcar #'symbol-name (apropos-list "long-name-xyz" p)))

;;; case: development-tools-do-nothing-visible
(list (trace) (untrace) (step (+ 1 2)))

;;; case: file-string-length-counts-utf-8-octets-of-a-file-stream
(with-open-file (s "/dev/null" :direction :output :if-exists :overwrite
                               :if-does-not-exist :create)
  (list (file-string-length s "abc") (file-string-length s #\a)
        (file-string-length s (string (code-char 233))) (stream-element-type s)
        (file-string-length (make-string-output-stream) "a")))

;;; case: a-file-opened-for-bytes-takes-write-byte
(with-open-file (s "/dev/null" :direction :output :if-exists :overwrite
                               :if-does-not-exist :create :element-type '(unsigned-byte 8))
  (list (write-byte 65 s) (stream-element-type s)))

;;; case: apropos-describes-each-symbol-on-a-line
(defpackage :apropos-describe (:use :cl))
(defun apropos-describe::some-xyzzy-fn () 1)
(defvar apropos-describe::*some-xyzzy-var* 2)
(defmacro apropos-describe::some-xyzzy-mac () 4)
(intern "SOME-XYZZY-PLAIN" :apropos-describe)
(let ((*package* (find-package :apropos-describe)))
  (list (with-output-to-string (*standard-output*) (apropos "xyzzy" :apropos-describe))
        (mapcar #'symbol-name (apropos-list "XYZZY" :apropos-describe))))
