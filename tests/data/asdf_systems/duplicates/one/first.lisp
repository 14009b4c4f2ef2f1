(defun first-loaded () t)
