(defun package-loaded () t)
