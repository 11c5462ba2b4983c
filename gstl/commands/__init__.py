"""Subcommands of the ``gstl`` CLI, one module each (see :mod:`gstl.cli`)."""
