# The pure-Python part of the `isph2` package, next to the wrapped extension module.
configure_file(__init__.py.in "${ISPH2_PYTHON_DIR}/isph2/__init__.py" @ONLY)
