(defun threads-loaded () t)
