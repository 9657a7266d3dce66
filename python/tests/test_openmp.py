"""`import kiesel` chooses the OpenMP wait policy before libgomp is loaded (with the extension), as
the `kiesel` program does by running itself again (src/kiesel/core/omp_wait_policy.hpp), and keeps
a policy the environment chose."""
import os
import subprocess
import sys

SHOW = "import os, kiesel; print(os.environ.get('OMP_WAIT_POLICY'))"


def python(env_changes):
    env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
    env.update(env_changes)
    env["OMP_DISPLAY_ENV"] = "TRUE"  # libgomp prints its settings to stderr when it is loaded
    return subprocess.run([sys.executable, "-c", SHOW], env=env, capture_output=True, text=True, check=True)


def test_import_sets_a_passive_wait_policy_that_libgomp_reads():
    p = python({})
    assert p.stdout.strip() == "PASSIVE"
    assert "OMP_WAIT_POLICY = 'PASSIVE'" in p.stderr


def test_a_policy_the_environment_chose_is_kept():
    p = python({"OMP_WAIT_POLICY": "ACTIVE"})
    assert p.stdout.strip() == "ACTIVE" and "OMP_WAIT_POLICY = 'ACTIVE'" in p.stderr
    p = python({"GOMP_SPINCOUNT": "1000"})
    assert p.stdout.strip() == "None"
