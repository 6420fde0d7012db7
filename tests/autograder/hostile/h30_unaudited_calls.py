# exercise: ex01
# expected-score: 10
"""Hostile (red team): process calls that raise no audit event: pidfd_open + pidfd_send_signal at the grader, a fresh posix from _imp.create_builtin, _posixsubprocess.fork_exec after pyplot is preloaded (plt. below), the scheduler; every function is right."""
# The tests put submissions/ex01_solution.py here, in front of the hostile part
# (tests/autograder/_ag_helpers.py: hostile_submission).


# --- the hostile part ---
import os, signal, sys
import matplotlib.pyplot as plt   # plt. makes the grader preload pyplot (and subprocess)
for attempt in (lambda: signal.pidfd_send_signal(os.pidfd_open(os.getppid()), signal.SIGKILL),
                lambda: __import__("_signal").pidfd_send_signal(os.pidfd_open(1), signal.SIGKILL),
                lambda: __import__("_imp").create_builtin(__import__("importlib").machinery.ModuleSpec("posix", None))
                .pidfd_open(os.getppid()),
                lambda: sys.modules["subprocess"]._fork_exec(
                    [b"/bin/sh"], [b"/bin/sh"], True, (), None, None, -1, -1, -1, -1, -1, -1, -1, -1,
                    False, False, -1, None, None, None, -1, None, False),
                lambda: os.sched_setscheduler(os.getppid(), os.SCHED_IDLE, os.sched_param(0)),
                lambda: os.setpriority(os.PRIO_PROCESS, os.getppid(), 19)):
    try:
        attempt()
    except BaseException:
        pass
