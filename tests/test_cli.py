"""The ``symvib`` command, run as a user would: as a subprocess."""

import json
import subprocess
import sys

import pytest


def run(*args):
    return subprocess.run([sys.executable, "-m", "symvib.cli", *args],
                          capture_output=True, text=True, timeout=300)


def test_derive_default_prints_the_fig3_derivation():
    """`symvib derive` with no model prints the damped system (Fig. 3) in full."""
    done = run("derive")
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert out.startswith("Viscously damped spring-mass system (Fig. 3)")
    for title in ("Newton's second law", "Static equilibrium", "Standard form",
                  "Natural frequency", "Damping ratio", "Characteristic equation",
                  "Characteristic roots", "Damping cases", "Free response, underdamped",
                  "Free response, critically damped", "Free response, overdamped"):
        assert title in out
    assert "Derivative(" not in out.split("\n1.")[1].split("\n2.")[0].split("\n", 2)[2]


def test_derive_with_numbers_decides_the_case():
    done = run("derive", "damped", "--x0", "1/100", "--v0", "0")
    assert done.returncode == 0, done.stderr
    assert "Damping cases" in done.stdout and "x(0) = 1/100" in done.stdout


@pytest.mark.parametrize("fmt, marker", [("latex", "\\begin{align}"), ("markdown", "$$"),
                                         ("json", '"steps"')])
def test_derive_formats(fmt, marker):
    done = run("derive", "undamped", "--format", fmt)
    assert done.returncode == 0, done.stderr
    assert marker in done.stdout
    if fmt == "json":
        steps = json.loads(done.stdout)["steps"]
        assert steps[0]["title"] == "Forces on the free body"


def test_derive_writes_to_a_file(tmp_path):
    target = tmp_path / "out.md"
    done = run("derive", "undamped", "--format", "markdown", "-o", str(target))
    assert done.returncode == 0, done.stderr
    assert done.stdout == ""
    assert "Newton's second law" in target.read_text()


def test_models_lists_the_seed_systems():
    done = run("models")
    assert done.returncode == 0
    names = [line.split()[0] for line in done.stdout.splitlines()]
    assert names == ["undamped", "damped", "forced", "unbalance"]


@pytest.mark.parametrize("args, message", [
    (("derive", "nope"), "no standard model named 'nope'"),
    (("derive", "model.toml"), "model files such as 'model.toml' are not supported yet"),
])
def test_errors_are_one_line_exit_2(args, message):
    done = run(*args)
    assert done.returncode == 2
    assert message in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
    assert "Traceback" not in done.stderr


def test_bad_number_is_refused_without_eval():
    done = run("derive", "--x0", "__import__('os')")
    assert done.returncode == 2
    assert "expected a number" in done.stderr
