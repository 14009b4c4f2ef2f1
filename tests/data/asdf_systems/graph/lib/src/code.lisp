(defun code-loaded () t)
