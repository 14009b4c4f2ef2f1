(defun user-loaded () t)
