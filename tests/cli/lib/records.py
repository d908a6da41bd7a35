"""Shared by the Python of the command-line tests (harness.sh puts this folder on
PYTHONPATH): the header of a strainwatch record or truth file."""


def header(path):
    """The '# key: value' lines before the first other line of path, as a dict of
    stripped keys and values."""
    h = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            k, _, v = line[1:].partition(":")
            h[k.strip()] = v.strip()
    return h
