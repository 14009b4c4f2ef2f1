(defun run-loaded () t)
