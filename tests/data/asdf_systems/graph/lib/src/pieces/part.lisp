(defun part-loaded () t)
