"""Shared fixtures."""

import os
import shutil

import pytest


@pytest.fixture
def pdflatex():
    """The path of pdflatex: skipped when it is missing locally, a failure in CI."""
    found = shutil.which("pdflatex")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is required in CI (.ci/run installs TeX Live)")
        pytest.skip("pdflatex is not installed (Debian: texlive-latex-base, -recommended)")
    return found
