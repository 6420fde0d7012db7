"""The self-check a student runs, ``from autograder import check``, on the public cases of every exercise."""

import pytest

import kinelib
from autograder import check, specs

EXERCISES = specs.available()


def named(name, body):
    """``body`` under the name of a graded function (check() finds functions by their name)."""
    body.__name__ = name
    return body


def test_every_exercise_has_its_self_check():
    assert EXERCISES == [f"ex{k:02d}" for k in range(1, 11)]


@pytest.mark.parametrize("exercise", EXERCISES)
def test_a_blank_stub_is_not_implemented_yet(exercise, capsys):
    def stub(*args):
        raise NotImplementedError("your code here")

    for g in specs.load(exercise).functions:
        assert check(exercise, named(g.name, stub))[g.name] is None
        assert f"{g.name}: not implemented yet" in capsys.readouterr().out


@pytest.mark.parametrize("exercise", EXERCISES)
def test_a_wrong_answer_fails_every_public_case_and_says_what_was_expected(exercise, capsys):
    for g in specs.load(exercise).functions:
        result = check(exercise, named(g.name, lambda *args: None))[g.name]
        assert result.total == len(g.public) >= 1 and result.passed == 0 and result.score == 0
        out = capsys.readouterr().out
        assert out.startswith(f"{g.name}: 0/{result.total} cases passed") and "expected" in out


def test_a_known_mistake_is_named(capsys):
    """The slides' transposed rotation (kinelib keeps it as rot_z_slides) is recognised."""
    result = check("ex01", named("rot_z", lambda theta: kinelib.rot_z_slides(theta)))["rot_z"]
    assert result.mistake == "transposed rotation (slides' form)"
    assert "known mistake" in capsys.readouterr().out


def test_calling_kinelib_s_own_version_earns_nothing(capsys):
    result = check("ex01", named("rot_z", lambda theta: kinelib.rot_z(theta)))["rot_z"]
    assert result.passed == result.total and result.score == 0
    assert "off limits" in capsys.readouterr().out
