"""Make sure matplotlib is importable: tools/install-dependencies.sh installs
it for Debian's /usr/bin/python3, while another python3 first on PATH (a
pyenv one, say) may lack it. Importing this module re-executes the calling
script under /usr/bin/python3 in that case."""
import os
import sys

try:
    import matplotlib  # noqa: F401
except ImportError:
    debian = "/usr/bin/python3"
    if os.path.exists(debian) and os.path.realpath(sys.executable) != os.path.realpath(debian):
        os.execv(debian, [debian] + sys.argv)
    raise
