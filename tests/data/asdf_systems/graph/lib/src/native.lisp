(defun native-loaded () t)
