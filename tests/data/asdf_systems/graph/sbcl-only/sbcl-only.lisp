(defun sbcl-only-loaded () t)
