(defun second-loaded () t)
