;;;; Type names of COMMON-LISP defined as SBCL defines them, by DEFTYPE.

(in-package :common-lisp-user)

(deftype * () 't)

(deftype signed-byte (&optional size)
  (if (eq size '*)
      'integer
      `(integer ,(- (expt 2 (1- size))) ,(1- (expt 2 (1- size))))))

(deftype unsigned-byte (&optional size)
  (if (eq size '*)
      '(integer 0)
      `(integer 0 ,(1- (expt 2 size)))))

(deftype array-rank () '(integer 0 128))
(deftype array-total-size () '(integer 0 4611686018427387900))
(deftype char-code () '(integer 0 1114111))
(deftype float-digits () '(integer 0 53))
(deftype float-radix () '(integer 2 2))
(deftype extended-char () '(and character (not base-char)))

(deftype pathname-host () 't)
(deftype pathname-device () '(or string (member nil :unspecific :unc)))
(deftype pathname-directory () 'list)
(deftype pathname-name () '(or string (member nil :unspecific :wild)))
(deftype pathname-type () '(or string (member nil :unspecific :wild)))
(deftype pathname-version () '(or integer (member nil :newest :wild :unspecific)))
