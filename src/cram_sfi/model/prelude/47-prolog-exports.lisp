;;;; cram-prolog exports what the real one exports (its package.lisp), what this substitute
;;;; defines or not: code over it reads the same symbols as over the real one. A name it does
;;;; not define is unknown (an unknown function; a top-level form it heads is skipped with an
;;;; unknown-operator warning): the Rete network (def-production, rete-assert, ...) is not
;;;; modelled.

(export (mapcar (lambda (name) (intern name :cram-prolog))
                '("AND" "OR" "NOT" "->" "*->" "CUT" "LISP-FUN" "LISP-PRED" "ASSERT-TYPE"
                  "BOUND" "GROUND" "TRUE" "FAIL" "ONCE" "CALL" "FINDALL" "BAGOF" "SETOF"
                  "EVERY" "FORALL" "MEMBER" "TAKE" "FILTER-BINDINGS" "GENERATE-VALUES" "=="
                  "EQUAL" "LENGTH" "APPEND" "SORT" "REDUCE" "MAX" "STRING-CONCAT" "FORMAT"
                  "WARN" "ERROR" "SLOT-VALUE" "GET-SLOT-VALUE" "INSTANCE-OF" "LISP-TYPE"
                  "SYMBOL-VALUE" "SET-SYMBOL-VALUE" "?_" "<" ">" "<=" ">=" "UNIFY" "UNIFY-P"
                  "PROLOG" "DEF-FACT-GROUP" "<-" "DEF-PROLOG-HANDLER" "*BREAK-ON-LISP-ERRORS*"
                  "QUERY-VAR" "CLEAR-ALPHA-NETWORK" "RETE-ASSERT" "RETE-RETRACT"
                  "WITH-FACTS-ASSERTED" "OBJECT-ID" "RETE-HOLDS" "ALPHA-NETWORK-SIZE"
                  "DEF-PRODUCTION" "REGISTER-PRODUCTION" "CLEAR-PRODUCTIONS"
                  "REMOVE-PRODUCTION" "WITH-PRODUCTIONS" "REMOVE-PRODUCTION-HANDLER"
                  "REGISTER-PRODUCTION-HANDLER" "WITH-PRODUCTION-HANDLERS" "RETE-PROVE"))
        :cram-prolog)
