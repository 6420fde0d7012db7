"""Every docstring example in kinelib (every module, found by walking the package) runs and prints what it
says; so do those of ``autograder.selfcheck``, the students' one-line check built on kinelib."""

import doctest
import importlib
import pkgutil

import numpy as np
import pytest

import kinelib


def _kinelib_modules():
    names = ["kinelib"]
    for info in pkgutil.walk_packages(kinelib.__path__, prefix="kinelib."):
        names.append(info.name)
    return sorted(names)


MODULES = _kinelib_modules() + ["autograder.selfcheck"]
#: numpy's own print options: the examples print as a fresh interpreter prints, whatever an earlier test set
NUMPY_DEFAULTS = dict(edgeitems=3, threshold=1000, floatmode="maxprec", precision=8, suppress=False,
                      linewidth=75, nanstr="nan", infstr="inf", sign="-", formatter=None, legacy=False)


def test_every_module_is_collected():
    # the walk finds the subpackage and the modules that were once left out
    for name in ("kinelib.ik", "kinelib.ik.numerical", "kinelib.ik.planar", "kinelib.ik.robots",
                 "kinelib.ik.result", "kinelib.workspace", "kinelib.display", "kinelib.tree"):
        assert name in MODULES


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    module = importlib.import_module(name)
    with np.printoptions(**NUMPY_DEFAULTS):
        result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE,
                                 verbose=False, report=True)
    assert result.failed == 0, f"{result.failed} of {result.attempted} doctest examples failed in {name}"


def test_examples_exist():
    # the public API documents itself by example
    finder = doctest.DocTestFinder()
    for name in ["translate", "rot_x", "rot_y", "rot_z", "rot_z_slides", "scale", "general_xy", "rotate_about",
                 "invert_transform", "point", "direction", "to_cartesian", "dh_matrix", "chain_fk",
                 "frame_to_frame"]:
        tests = finder.find(getattr(kinelib, name))
        assert any(t.examples for t in tests), f"kinelib.{name} has no docstring example"


def test_doctests_were_found():
    # a module list that silently found nothing would pass every test above
    finder = doctest.DocTestFinder()
    count = sum(len(t.examples) for name in MODULES for t in finder.find(importlib.import_module(name)))
    assert count >= 140, count
