"""tests/check_control.py's numpy model and loops (the paper aircraft assembled from its
equations, independent of flexfly), without running its checks: for the other checks and the
peer benchmark that work on the same loop.

    import control_model
    ns = control_model.load(exe)      # check_control.py's names: closed_loop, v_dc, W, ...
"""
import sys
from pathlib import Path

CHECK_CONTROL = Path(__file__).resolve().parent / "check_control.py"


def load(exe: str) -> dict:
    """check_control.py's definitions (everything before its checks) as a namespace; `exe` is
    the flexfly binary its scenario helpers name."""
    src = CHECK_CONTROL.read_text().split("\nworst = 0.0\n")[0]
    ns = {"__file__": str(CHECK_CONTROL), "__name__": "check_control"}
    argv = sys.argv
    sys.argv = [argv[0], exe]
    try:
        exec(compile(src, "check_control.py", "exec"), ns)
    finally:
        sys.argv = argv
    return ns
