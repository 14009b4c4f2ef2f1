(defun app-loaded () t)
