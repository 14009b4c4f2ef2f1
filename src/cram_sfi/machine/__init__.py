"""The symbolic machine: executes the core language on concrete and symbolic values."""
