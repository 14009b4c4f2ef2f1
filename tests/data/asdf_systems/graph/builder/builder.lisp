(defun builder-loaded () t)
