"""The result model: one call, one graded function, one submission.

Plain dataclasses, built only by the grader (trusted) from what it chose, what
it computed and what it read at the wire.  :meth:`Report.to_dict` and
:meth:`Report.from_dict` are exact inverses on every field the reports use, so
a report read back from the journal is the report that was written.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .child.wire import Value, clean_text

__all__ = ["CaseResult", "TestResult", "Report"]


@dataclass
class CaseResult:
    """One call of one graded function."""

    args: tuple
    expected: object
    value: Value | None = None
    reason: str | None = None           # why there is no value (timeout, crash, ...)
    used: list = field(default_factory=list)
    outcome: object = None              # a specs.base.Outcome once judged


@dataclass
class TestResult:
    """One graded function: a test in the reports."""

    name: str
    score: float
    max_score: float
    passed: int
    total: int
    output: str
    mistake: str | None = None
    off_limits: list = field(default_factory=list)
    public: int = 0
    #: Up to 3 failing (args, expected, Value) for ``--html``'s pictures; not in --json/--gradescope.
    failing: list = field(default_factory=list, repr=False, compare=False)
    #: How many of the ``public`` cases (the first ones) passed.
    public_passed: int = 0
    #: The feedback on the public cases alone, and on the hidden cases alone (Gradescope's two tests).
    public_output: str = ""
    hidden_output: str = ""

    @property
    def status(self) -> str:
        return "passed" if self.passed == self.total and self.score >= self.max_score else "failed"

    def add_feedback(self, line: str, first: bool = False) -> None:
        """Add ``line`` to every feedback text of this test (all cases, public cases, hidden cases).

        Parameters
        ----------
        line : str
            One line about the whole function (a rule it broke, a helper to fix first).
        first : bool
            Put it before the feedback rather than after it.
        """
        def joined(text):
            if not text:
                return text
            return f"{line}\n{text}" if first else f"{text}\n{line}"

        self.output = joined(self.output) or line
        self.public_output = joined(self.public_output)
        self.hidden_output = joined(self.hidden_output)


def _num(x, default=0.0) -> float:
    return float(x) if type(x) in (int, float) else default


def _int(x, default=0) -> int:
    return x if type(x) is int else default


def _str(x, default="") -> str:
    return clean_text(x) if isinstance(x, str) else default


@dataclass
class Report:
    """Everything the reports need about one graded submission.

    ``grader_trouble`` is set by the grader alone, when part of the report is
    its own failure rather than the submission's (such a report is never kept
    in the journal).  ``weak_isolation`` says the child ran without a real
    confinement of its files (see ``launcher.py``); every report format says so.
    """

    path: str
    exercise: str | None
    score: float = 0.0
    max_score: float = 0.0
    tests: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    isolation: str = ""
    seed: int = 0
    spec_version: str = ""
    execution_time: float = 0.0
    error: str | None = None
    stdout: str = ""
    sha256: str = ""
    grader_trouble: bool = False
    weak_isolation: bool = False

    def to_dict(self) -> dict:
        return {"submission": self.path, "exercise": self.exercise, "score": self.score,
                "max_score": self.max_score,
                "tests": [{"name": t.name, "score": t.score, "max_score": t.max_score, "status": t.status,
                           "passed_cases": t.passed, "cases": t.total, "mistake": t.mistake,
                           "off_limits": list(t.off_limits), "public_cases": t.public,
                           "public_passed_cases": t.public_passed, "output": t.output,
                           "public_output": t.public_output, "hidden_output": t.hidden_output}
                          for t in self.tests],
                "notes": list(self.notes), "isolation": self.isolation, "weak_isolation": self.weak_isolation,
                "seed": self.seed, "spec_version": self.spec_version,
                "execution_time": round(self.execution_time, 3), "error": self.error, "sha256": self.sha256,
                "grader_trouble": self.grader_trouble, "stdout": self.stdout}

    @classmethod
    def from_dict(cls, d: dict) -> "Report":
        """The inverse of :meth:`to_dict`; ``KeyError``/``TypeError`` on a dict it did not write."""
        if not isinstance(d, dict) or not isinstance(d.get("tests"), list) or not isinstance(d.get("notes"), list):
            raise TypeError("not a report")
        tests = []
        for t in d["tests"]:
            if not isinstance(t, dict) or not isinstance(t.get("name"), str):
                raise TypeError("not a test")
            tests.append(TestResult(
                t["name"], _num(t["score"]), _num(t["max_score"]), _int(t["passed_cases"]), _int(t["cases"]),
                _str(t["output"]), t.get("mistake") if isinstance(t.get("mistake"), str) else None,
                [x for x in t.get("off_limits", []) if isinstance(x, str)], _int(t.get("public_cases", 0)),
                public_passed=_int(t.get("public_passed_cases", 0)), public_output=_str(t.get("public_output", "")),
                hidden_output=_str(t.get("hidden_output", ""))))
        exercise = d["exercise"] if isinstance(d["exercise"], str) else None
        return cls(path=_str(d["submission"]), exercise=exercise, score=_num(d["score"]),
                   max_score=_num(d["max_score"]), tests=tests, notes=[_str(n) for n in d["notes"]],
                   isolation=_str(d["isolation"]), seed=_int(d["seed"]), spec_version=_str(d["spec_version"]),
                   execution_time=_num(d["execution_time"]),
                   error=d["error"] if isinstance(d["error"], str) else None, stdout=_str(d.get("stdout", "")),
                   sha256=_str(d.get("sha256", "")), grader_trouble=d.get("grader_trouble") is True,
                   weak_isolation=d.get("weak_isolation") is True)
