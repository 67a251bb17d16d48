"""Write the files of every registered scene: ``python -m quatbook.scenes [DIR]``.

Without DIR the files go where :func:`quatbook.scenes.show_scene` puts them
(the book's ``_static/scenes``, found from the current directory's
``_config.yml``). Useful after deleting that directory while the execution
cache still holds the notebooks.
"""

import sys
import time

from . import SCENES, write_scene


def main(argv=None):
    """Write every scene's files, printing each name, size and time."""
    argv = sys.argv[1:] if argv is None else argv
    out = argv[0] if argv else None
    for name in SCENES:
        start = time.perf_counter()
        files = write_scene(name, out)
        sizes = ", ".join(f"{k} {v.stat().st_size / 1024:.0f} KB" for k, v in files.items()
                          if k != "viewer")
        print(f"{name}: {sizes} ({time.perf_counter() - start:.1f} s)")


if __name__ == "__main__":
    main()
