"""The shipped models' derivations, derived once per test process for the tests that only
read them (the LaTeX document, the prose, the parse-back and the JSON round trips, the
80-column text): a whole set costs about a second even with SymPy's caches warm, and five
test files asked for it. A Derivation is immutable; the tests of derive itself (its time
limit, its steps patched) derive their own.
"""

from __future__ import annotations

import functools

from symvib import derive, load_model, models
from symvib.modelfile import example_path


@functools.cache
def derivation(name: str):
    """``derive`` of the standard model ``name`` as symvib.models builds it (symbols only)."""
    return derive(models.get_model(name).build())


@functools.cache
def file_derivation(name: str):
    """``load_model(example_path(name)).derive()``: the shipped model file, as the file says."""
    return load_model(example_path(name)).derive()
