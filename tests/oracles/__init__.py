"""The tests' oracles: the cross-check code against the independent libraries (crosscheck: the
robots, the shared seeded sampler, casadyn's command line from Python, the Pinocchio and
PyBullet models), where example-robot-data's robots are (robot_data), and the long validation
that runs the same checks on more samples (validate, writes docs/accuracy.md).

The tests import it as `from oracles import crosscheck`: tests/conftest.py is pytest's rootdir
conftest, and pytest puts its folder, tests/, on sys.path. Programs outside tests/ (bench/,
validate.py run as a script) put tests/ on sys.path themselves. Importing the package imports
none of its modules.
"""
