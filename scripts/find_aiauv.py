"""Imports the Python package aiauv (docs/python.md) for the scripts of scripts/.

    from find_aiauv import aiauv

Looked for, in order: next to the simulator named by AIAUV_SIM (its build tree's python/
folder: build/aiauv-sim -> build/python; for a symbolic link, also beside its target), then
where Python finds it (PYTHONPATH or an installed package), then in this checkout's
build/python. Without it the script stops with
exit code 2 and says how to build it.
"""
import os
import sys

_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _has_package(folder):
    return os.path.isfile(os.path.join(folder, "aiauv", "__init__.py"))


def _load():
    sim = os.environ.get("AIAUV_SIM")
    if sim:
        # A link to a build's simulator (tools/aiauv-sim -> build/aiauv-sim) names that build:
        # its python/ folder is looked for beside the link and beside what it points at.
        for path in (os.path.abspath(sim), os.path.realpath(sim)):
            beside = os.path.join(os.path.dirname(path), "python")
            if _has_package(beside):
                sys.path.insert(0, beside)
                break
    try:
        import aiauv as package
        return package
    except ImportError as e:
        first = e
    checkout = os.path.join(_ROOT, "build", "python")
    if _has_package(checkout) and checkout not in sys.path:
        sys.path.insert(0, checkout)
        try:
            import aiauv as package
            return package
        except ImportError as e:
            first = e
    script = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "script"
    sys.stderr.write(f"{script}: needs the Python package aiauv ({first}): build it with "
                     "cmake --build build (pybind11-dev and python3-dev, scripts/setup.sh), "
                     "or set PYTHONPATH=BUILD/python or AIAUV_SIM=BUILD/aiauv-sim "
                     "(docs/python.md)\n")
    sys.exit(2)


aiauv = _load()
