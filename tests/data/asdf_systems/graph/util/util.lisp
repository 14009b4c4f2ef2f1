(defun util-loaded () t)
