(defun plain-loaded () t)
