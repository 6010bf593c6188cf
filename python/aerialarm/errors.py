"""The one base class of every error a user can cause (a bad scenario, FMU, path or option).

The command line prints these as one `error: …` line and an exit status instead of a
traceback; anything else escaping is a bug of this package and keeps its traceback.
"""


class UserError(Exception):
    """A mistake in what the user gave (files, FMUs, options), with a message saying which."""
