"""Every docstring example in kinelib runs and prints what it says (display and ik are tested elsewhere)."""

import doctest
import importlib

import numpy as np
import pytest

MODULES = ["kinelib", "kinelib._backend", "kinelib.transforms", "kinelib.dh", "kinelib.frames",
           "kinelib.tree", "kinelib.robots"]


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    module = importlib.import_module(name)
    with np.printoptions(legacy=False):
        result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE,
                                 verbose=False, report=True)
    assert result.failed == 0, f"{result.failed} of {result.attempted} doctest examples failed in {name}"


def test_examples_exist():
    # the public API documents itself by example
    import kinelib

    finder = doctest.DocTestFinder()
    for name in ["translate", "rot_x", "rot_y", "rot_z", "rot_z_slides", "scale", "general_xy", "rotate_about",
                 "invert_transform", "point", "direction", "to_cartesian", "dh_matrix", "chain_fk",
                 "frame_to_frame"]:
        tests = finder.find(getattr(kinelib, name))
        assert any(t.examples for t in tests), f"kinelib.{name} has no docstring example"
