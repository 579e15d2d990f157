"""The ``autotamp`` command line."""
