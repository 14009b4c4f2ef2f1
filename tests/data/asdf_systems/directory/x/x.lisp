(defun x-loaded () t)
