"""What floe's plot scripts share: matplotlib without a display (under
Debian's python3 if the first python3 on PATH lacks it, debian_python.py)
and their command line, OUTPUT_DIR [--title T], and when a load has a
period to draw."""
import sys

import debian_python  # noqa: F401  (re-executes under Debian's python3 if needed)

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401


def output_dir_and_title(doc):
    """The folder to plot and the optional --title; the usage (doc) if none."""
    if len(sys.argv) < 2:
        sys.exit(doc)
    title = sys.argv[sys.argv.index("--title") + 1] if "--title" in sys.argv else None
    return sys.argv[1], title


def periodic(n_peaks):
    """Whether a load with n_peaks peaks has a period to report: the rule of
    the run's summary (analysis::LoadAnalysis::periodic(), three peaks)."""
    return int(n_peaks) >= 3
