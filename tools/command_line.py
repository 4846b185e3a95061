"""The one way floe's analysis scripts read a `--name VALUE` option."""
import sys


def option(name, default, convert=float):
    """The value after `name` on the command line, converted; default if absent."""
    return convert(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default
