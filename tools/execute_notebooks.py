#!/usr/bin/env python3
"""Re-execute notebooks in place, as they are committed: a fresh kernel, top to bottom, no timestamps.

    python3 tools/execute_notebooks.py lectures/03_frames_chains_trees.ipynb ...
    python3 tools/execute_notebooks.py lectures        # every notebook of a folder

Each notebook runs in its own folder (its relative paths work as in JupyterLab)
and is saved with nbformat.  nbclient is told not to record per-cell execution
times, which would change the file on every run.  A cell that raises stops the
command; that notebook is left as it was.  ``python3 course.py exercises``
runs the solutions this way before it regenerates the exercises.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import nbformat

#: The longest a single cell may run (seconds) before nbclient gives up on it.
CELL_TIMEOUT = 600


def execute(path: Path, timeout: int = CELL_TIMEOUT) -> None:
    """Run the notebook at ``path`` in a fresh kernel, in its folder, and save it with its new outputs.

    Raises
    ------
    nbclient.exceptions.CellExecutionError
        When a cell raises (the file is then left as it was).
    """
    from nbclient import NotebookClient

    path = Path(path)
    nb = nbformat.read(str(path), as_version=4)
    kernel = nb.metadata.get("kernelspec", {}).get("name", "python3")
    NotebookClient(nb, timeout=timeout, kernel_name=kernel, record_timing=False,
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    path.write_text(nbformat.writes(nb) + "\n", encoding="utf-8")


def notebooks(names) -> list:
    """The notebook files ``names`` stand for: files as given, folders by their ``*.ipynb``, in order."""
    out = []
    for name in names:
        p = Path(name)
        if p.is_dir():
            out += sorted(p.glob("*.ipynb"))
        elif p.suffix == ".ipynb" and p.is_file():
            out.append(p)
        else:
            raise SystemExit(f"execute_notebooks: {name} is neither a notebook nor a folder of notebooks")
    return out


def run(paths, say=print) -> int:
    """Execute each of ``paths`` with a progress line; 1 at the first failure, else 0."""
    from nbclient.exceptions import CellExecutionError

    for k, path in enumerate(paths, 1):
        say(f"[{k}/{len(paths)}] executing {path} ...")
        start = time.monotonic()
        try:
            execute(path)
        except CellExecutionError as exc:
            print(f"{path}: a cell raised; the notebook was left as it was\n{exc}", file=sys.stderr)
            return 1
        except Exception as exc:  # noqa: BLE001 - the kernel died, timed out or did not start
            print(f"{path}: the kernel failed ({type(exc).__name__}: {exc}); the notebook was left as it was",
                  file=sys.stderr)
            return 1
        say(f"[{k}/{len(paths)}] {path}: done in {time.monotonic() - start:.0f} s")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+", help="notebooks, or folders of notebooks")
    args = parser.parse_args(argv)
    return run(notebooks(args.paths))


if __name__ == "__main__":
    sys.exit(main())
