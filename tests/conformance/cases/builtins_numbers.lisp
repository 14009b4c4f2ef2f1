;;;; Arithmetic and comparison.

;;; case: plus-variadic
(list (+) (+ 1) (+ 1 2 3))

;;; case: minus-negate-and-subtract
(list (- 5) (- 10 3 2))

;;; case: times-variadic
(list (*) (* 2 3 4))

;;; case: divide-integers-gives-ratio
(/ 6 4)

;;; case: divide-exact
(/ 12 4)

;;; case: divide-reciprocal
(/ 4)

;;; case: divide-by-zero
(/ 1 0)

;;; case: divide-float-by-zero
(/ 1.0 0)

;;; case: ratio-arithmetic
(+ 1/3 1/6)

;;; case: float-contagion
(+ 1 0.5)

;;; case: integer-bignum
(* 99999999999 99999999999)

;;; case: expt-integer
(expt 2 100)

;;; case: numeric-equal-variadic
(list (= 1 1 1) (= 1 1 2) (= 1 1.0))

;;; case: less-greater-chains
(list (< 1 2 3) (< 1 3 2) (> 3 2 1) (<= 1 1 2) (>= 2 2 3))

;;; case: not-equal
(list (/= 1 2) (/= 1 1))

;;; case: min-max
(list (min 3 1 2) (max 3 1 2) (max 1 2.0))

;;; case: abs-values
(list (abs -5) (abs 5) (abs -1/2))

;;; case: floor-two-values
(multiple-value-list (floor 7 2))

;;; case: floor-negative
(multiple-value-list (floor -7 2))

;;; case: truncate-negative
(multiple-value-list (truncate -7 2))

;;; case: ceiling-values
(multiple-value-list (ceiling 7 2))

;;; case: round-half-to-even
(list (round 2.5) (round 3.5) (round -2.5) (round 7 2))

;;; case: floor-of-float
(floor 3.7)

;;; case: floor-by-zero
(floor 1 0)

;;; case: mod-and-rem
(list (mod 7 3) (mod -7 3) (rem -7 3) (rem 7 -3))

;;; case: mod-by-zero
(mod 5 0)

;;; case: one-plus-one-minus
(list (1+ 5) (1- 5) (1+ 1/2))

;;; case: zerop-plusp-minusp
(list (zerop 0) (zerop 0.0) (zerop 1) (plusp 1) (minusp -1))

;;; case: evenp-oddp
(list (evenp 2) (oddp 2) (evenp 0) (oddp -3))

;;; case: sqrt-perfect-square
(sqrt 16)

;;; case: sqrt-irrational
(sqrt 2.0)

;;; case: sqrt-double-float
(sqrt 2d0)

;;; case: atan-two-args
(atan 1 1)

;;; case: sin-cos-zero
(list (sin 0) (cos 0) (sin 0.0) (cos 0.0))

;;; case: float-conversion
(float 1/4)

;;; case: plus-on-symbol-is-type-error
(+ 'a 1)

;;; case: less-than-on-string-is-type-error
(< "a" 1)

;;; case: numberp-integerp-floatp
(list (numberp 1) (integerp 1) (integerp 1.0) (floatp 1.0) (rationalp 1/2))

;;; case: gcd-lcm
(list (gcd 12 18) (lcm 4 6))

;;; case: max-of-floats
(max 1.5 2.5)

;;; case: min-max-single-arg
(list (min 4) (max 4))

;;; case: signum-values
(list (signum -3) (signum 0) (signum 7))

;;; case: integer-division-by-truncate
(truncate 17 5)

;;; case: exponent-zero
(expt 5 0)

;;; case: number-comparisons-with-ratios
(list (< 1/3 0.5) (= 1/2 0.5))
