"""Exceptions shared by the core modules and the CLI."""


class BadInput(ValueError):
    """Input that the caller must fix (bad file, NaN pose, unknown frame, ...).

    The CLI maps it to exit code 2 with the message as a one-line reason on stderr;
    nodes log it, publish it on their status topic and keep their last valid state.
    """
