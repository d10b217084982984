"""Finding the cagekit Python module (built by CMake into build/python/) from inside Blender.

Where it looks, first match wins: the folder in the add-on's preferences, then the folder in the
environment variable CAGEKIT_PYTHON, then Blender's own sys.path. Every failure is an ImportError
whose message says where it looked and what to do; the operator shows it as a Blender report."""
import glob
import importlib
import importlib.machinery
import os
import sys

HOW = ("build it (cmake --build build --target cagekit-python) and give its folder, build/python, "
       "in Edit > Preferences > Add-ons > cagekit, or in the environment variable CAGEKIT_PYTHON")


def _check_folder(folder, source):
    if not os.path.isdir(folder):
        raise ImportError(f"the cagekit module folder '{folder}' ({source}) does not exist; {HOW}")
    builds = glob.glob(os.path.join(folder, "cagekit*.so")) + glob.glob(os.path.join(folder, "cagekit*.pyd"))
    if not builds:
        raise ImportError(f"no cagekit module (cagekit*.so) in '{folder}' ({source}); {HOW}")
    if not any(b.endswith(tuple(importlib.machinery.EXTENSION_SUFFIXES)) for b in builds):
        raise ImportError(f"the cagekit module in '{folder}' ({os.path.basename(builds[0])}) was built for another "
                          f"Python; Blender runs Python {sys.version_info.major}.{sys.version_info.minor}: build it "
                          f"with that version (Debian's blender and python3 are both 3.11)")


def import_cagekit(preference_folder=""):
    """The cagekit module, imported from the first place configured (see the module's docstring)."""
    places = []
    if preference_folder:
        places.append((os.path.abspath(os.path.expanduser(preference_folder)), "the add-on's preferences"))
    if os.environ.get("CAGEKIT_PYTHON"):
        places.append((os.path.abspath(os.environ["CAGEKIT_PYTHON"]), "CAGEKIT_PYTHON"))
    if places:
        folder, source = places[0]
        _check_folder(folder, source)
        if folder not in sys.path:
            sys.path.insert(0, folder)
    try:
        module = importlib.import_module("cagekit")
    except ImportError as e:
        if places:
            raise ImportError(f"the cagekit module in '{places[0][0]}' ({places[0][1]}) does not load: {e}") from e
        raise ImportError(f"cagekit's Python module was not found; {HOW}") from e
    if not hasattr(module, "generate"):
        raise ImportError(f"'{getattr(module, '__file__', module)}' is not cagekit's module (no generate); {HOW}")
    return module
