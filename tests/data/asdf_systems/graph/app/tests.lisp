(defun tests-loaded () t)
