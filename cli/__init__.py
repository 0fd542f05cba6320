"""The ``kbpaint`` command line: thin commands over the engine and renderer APIs."""
