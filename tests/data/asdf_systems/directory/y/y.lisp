(defun y-loaded () t)
