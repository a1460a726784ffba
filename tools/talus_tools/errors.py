"""The error the readers raise for missing or malformed output: one line that names the file."""


class ReadError(Exception):
    pass
