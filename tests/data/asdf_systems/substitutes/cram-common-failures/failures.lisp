(defun failures-loaded () t)
