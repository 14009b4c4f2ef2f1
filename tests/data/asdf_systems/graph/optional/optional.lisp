(defun optional-loaded () t)
