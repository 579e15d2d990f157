"""Tests of the command line (a package, so that module names like test_check do not clash with tests/stl)."""
