;;; case: pathname-components-of-unix-namestrings
(mapcar (lambda (s)
          (let ((p (pathname s)))
            (list (pathname-directory p) (pathname-name p) (pathname-type p)
                  (pathname-version p) (pathname-device p) (namestring p))))
        '("/a/b/c.lisp" "a/b" "" "/" "../a" "./a" ".emacs" "a.b.c" "*" "*.lisp"
          "/a/**/b.*" "~/foo" "~bob/x" "foo." "a\\*b" "/a//b" "a/../b" "..." ".." "."
          "/a/b/" "foo.tar.gz" "a/b.c/d" ".a.b" "x;y" "C:/foo" "/a/b/.."))

;;; case: parse-namestring-returns-the-end-position
(list (multiple-value-bind (p end) (parse-namestring "/a/b.c") (list (namestring p) end))
      (multiple-value-bind (p end) (parse-namestring "xx/a/b.cyy" nil *default-pathname-defaults*
                                                     :start 2 :end 8)
        (list (namestring p) end)))

;;; case: merge-pathnames-fills-missing-components
(list (namestring (merge-pathnames "a.lisp" "/x/y/"))
      (pathname-version (merge-pathnames "a.lisp" "/x/y/"))
      (namestring (merge-pathnames "b/c.lisp" "/x/y/z.txt"))
      (namestring (merge-pathnames "../c.lisp" "/x/y/"))
      (namestring (merge-pathnames "/abs/c" "/x/y/z.txt"))
      (namestring (merge-pathnames "c" "/x/y/z.txt"))
      (namestring (merge-pathnames (make-pathname :type "fasl") "/x/y/z.lisp"))
      (namestring (merge-pathnames "a" "b/"))
      (namestring (merge-pathnames "a/" "/b/c/"))
      (pathname-directory (merge-pathnames "../../c" "/x/y/")))

;;; case: make-pathname-builds-from-components-and-defaults
(list (namestring (make-pathname :directory '(:absolute "a" "b") :name "c" :type "d"))
      (namestring (make-pathname :directory '(:relative "a") :name "c"))
      (namestring (make-pathname :name "c" :defaults "/x/y/z.txt"))
      (namestring (make-pathname :directory "foo" :name "c"))
      (namestring (make-pathname :directory '(:absolute :up "a") :name "c"))
      (namestring (make-pathname :directory '(:absolute :wild-inferiors :wild) :name :wild
                                 :type :wild))
      (namestring (make-pathname :name "c" :directory '(:relative "a") :defaults "/x/"))
      (pathname-version (make-pathname :name "c"))
      (namestring (make-pathname :directory :wild :name "c"))
      (namestring (make-pathname :name "a*b"))
      (namestring (make-pathname :name "a.b")))

;;; case: namestring-of-a-back-directory-is-an-error
(namestring (make-pathname :directory '(:absolute :back "a") :name "c"))

;;; case: file-directory-and-host-namestrings
(list (file-namestring "/a/b/c.d") (directory-namestring "/a/b/c.d")
      (host-namestring "/a/b/c.d"))

;;; case: enough-namestring-drops-the-shared-directory
(list (enough-namestring "/a/b/c.d" "/a/") (enough-namestring "/a/b/c.d" "/x/")
      (enough-namestring "/a/b/c.d" "/a/b/c.d") (enough-namestring "/a/b/c.d" "/a/b/x.d")
      (enough-namestring "a/b/c.d" "/a/"))

;;; case: wild-pathname-p-finds-wildcards
(mapcar (lambda (x) (and x t))
        (list (wild-pathname-p "/a/*.d") (wild-pathname-p "/a/b.d")
              (wild-pathname-p "/a/*.d" :name) (wild-pathname-p "/a/*.d" :type)
              (wild-pathname-p "/**/a")))

;;; case: pathname-match-p-matches-wildcards
(list (pathname-match-p "/a/b.lisp" "/a/*.lisp") (pathname-match-p "/a/b.lisp" "/**/*.lisp")
      (pathname-match-p "/a/b.lisp" "/x/*.lisp") (pathname-match-p "/a/b/c.lisp" "/a/*.*")
      (pathname-match-p "/a/b.lisp" "*.lisp") (pathname-match-p "b.lisp" "/a/*.lisp")
      (pathname-match-p "/a/b.lisp" "/a/b"))

;;; case: translate-pathname-fills-the-wild-parts
(list (namestring (translate-pathname "/a/b.lisp" "/a/*.lisp" "/x/*.fasl"))
      (namestring (translate-pathname "/a/b/c/d.lisp" "/a/**/*.lisp" "/x/**/*.fasl"))
      (namestring (translate-pathname "/a/b/c.lisp" "/a/**/*.*" "/z/**/x-*.*")))

;;; case: pathnamep-and-pathname-types
(list (pathnamep (pathname "/a")) (pathnamep "/a") (typep (pathname "/a") 'pathname)
      (type-of (pathname "/a")) (typep (pathname "/a") 'logical-pathname))

;;; case: pathname-of-a-number-is-a-type-error
(pathname 5)

;;; case: pathnames-of-the-same-namestring-are-equal
(list (equal (pathname "/a/b") (pathname "/a/b")) (equal (pathname "/a/b") (pathname "/a/c"))
      (namestring (pathname (pathname "/a/b"))))

;;; case: compile-file-pathname-gives-the-fasl
(list (namestring (compile-file-pathname "/a/b.lisp"))
      (namestring (compile-file-pathname "/a/b.lisp" :output-file "/c/d.x")))

;;; case: logical-pathname-translations-define-a-host
(progn
  (setf (logical-pathname-translations "MYH")
        '(("SRC;**;*.*.*" "/home/x/src/**/*.*") ("**;*.*.*" "/other/**/*.*")))
  (let ((p (logical-pathname "MYH:SRC;A;B.LISP")))
    (list (pathname-directory p) (pathname-name p) (pathname-type p) (pathname-version p)
          (namestring p) (typep p 'logical-pathname) (typep p 'pathname) (type-of p)
          (logical-pathname-translations "MYH")
          (load-logical-pathname-translations "MYH")
          (namestring (logical-pathname "myh:src;x.lisp"))
          (pathname-directory (logical-pathname "MYH:;A;B")))))

;;; case: translate-logical-pathname-uses-the-first-matching-translation
(progn
  (setf (logical-pathname-translations "MYH2")
        '(("SRC;**;*.*.*" "/home/x/src/**/*.*") ("**;*.*.*" "/other/**/*.*")))
  (list (namestring (translate-logical-pathname "MYH2:SRC;A;B.LISP"))
        (namestring (translate-logical-pathname "MYH2:FOO.TXT"))
        (namestring (translate-logical-pathname "/a/b.c"))))

;;; case: logical-pathname-translations-of-an-unknown-host-is-a-type-error
(logical-pathname-translations "NO-SUCH-HOST")

;;; case: logical-pathname-of-an-unknown-host-is-a-type-error
(logical-pathname "NOPE:A")

;;; case: load-logical-pathname-translations-of-an-unknown-host-is-a-file-error
(handler-case (load-logical-pathname-translations "NOPE") (file-error () :file-error))

;;; case: make-pathname-of-a-non-string-name-is-a-type-error
(make-pathname :name 5)

;;; case: make-pathname-of-a-bad-directory-is-an-error
(handler-case (make-pathname :directory '(:absolute 5)) (error () :error))

;;; case: pathname-component-types
(mapcar (lambda (x)
          (list (typep x 'pathname-name) (typep x 'pathname-type) (typep x 'pathname-version)
                (typep x 'pathname-directory) (typep x 'pathname-device)))
        (list nil "a" :wild :newest 3 -1 '(:absolute "a") :unspecific :foo))
