"""grade(): a class's answers checked in parallel (issue 14 item 6), and ``symvib grade``."""

import csv
import io
import json
import os

import pytest
import sympy as sp

from symvib import GradeReport, grade, models
from symvib.checking import sandbox
from symvib.checking.grading import GradedAnswer
from symvib.cli import main
from symvib.errors import ParseError, SymvibTypeError

KEY = {
    "wn": {"model": models.damped(), "quantity": "natural_frequency"},       # Eq. 7
    "cc": "2*sqrt(k*m)",                                                     # Eq. 22
    "zeta": r"\frac{c}{2\sqrt{k m}}",                                        # Eq. 23
}
SUBMISSIONS = {
    "ann": {"wn": "sqrt(k/m)", "cc": "2*sqrt(k*m)", "zeta": "c/(2*sqrt(k*m))"},
    "bob": {"wn": "sqrt(m/k)", "cc": "-2*sqrt(k*m)", "zeta": "c/(2*sqrt(k*m)"},
    "cy": {"wn": r"\sqrt{\frac{k}{m}}", "cc": "sqrt(k*m)", "zeta": ""},
    "dee": {"wn": "sqrt(k)/sqrt(m)", "cc": "4*sqrt(k*m)"},
}


@pytest.fixture(scope="module")
def report():
    return grade(SUBMISSIONS, KEY, workers=2, timeout=20)


def test_every_answer_gets_its_status(report):
    got = {(a.student, a.question): a.status for a in report.answers}
    assert got == {
        ("ann", "wn"): "right", ("ann", "cc"): "right", ("ann", "zeta"): "right",
        ("bob", "wn"): "wrong", ("bob", "cc"): "wrong", ("bob", "zeta"): "unreadable",
        ("cy", "wn"): "right", ("cy", "cc"): "wrong", ("cy", "zeta"): "unanswered",
        ("dee", "wn"): "right", ("dee", "cc"): "wrong", ("dee", "zeta"): "unanswered",
    }
    assert [a.student for a in report.answers] == ["ann"] * 3 + ["bob"] * 3 + ["cy"] * 3 \
        + ["dee"] * 3


def test_an_unreadable_answer_keeps_its_error_and_does_not_stop_the_class(report):
    bad = report["bob", "zeta"]
    assert bad.verdict is None and not bad.timed_out
    assert bad.error.startswith("cannot read 'c/(2*sqrt(k*m)' as a formula")
    assert report["ann", "zeta"].verdict.equivalent


def test_the_verdicts_are_the_ones_check_gives(report):
    assert report["bob", "cc"].verdict.diagnosis == "sign"
    assert report["ann", "wn"].verdict.method == "exact"
    assert sp.simplify(report["cy", "wn"].verdict.candidate
                       - sp.sqrt(sp.Symbol("k", positive=True) / sp.Symbol("m", positive=True))
                       ) == 0


def test_per_question_summary_with_the_most_common_diagnosis(report):
    cc = {q.question: q for q in report.per_question()}["cc"]
    assert (cc.right, cc.wrong, cc.unreadable, cc.unanswered) == (1, 3, 0, 0)
    assert (cc.diagnosis, cc.diagnosis_count) == ("constant factor", 2)
    zeta = {q.question: q for q in report.per_question()}["zeta"]
    assert (zeta.right, zeta.wrong, zeta.unreadable, zeta.unanswered) == (1, 0, 1, 2)
    assert zeta.diagnosis is None


def test_summary_text(report):
    lines = report.summary().splitlines()
    assert lines[0] == "4 students, 3 questions"
    assert lines[1] == "wn: 3 right, 1 wrong, 0 unreadable; most common mistake: " \
        f"{report['bob', 'wn'].verdict.diagnosis} (1)"
    assert lines[2] == "cc: 1 right, 3 wrong, 0 unreadable; most common mistake: " \
        "constant factor (2)"
    assert lines[3] == "zeta: 1 right, 0 wrong, 1 unreadable, 2 unanswered"
    assert lines[4:] == ["ann: 3/3", "bob: 0/3", "cy: 1/3", "dee: 1/3"]


def test_csv_has_a_row_per_answer(report):
    rows = list(csv.DictReader(io.StringIO(report.to_csv())))
    assert len(rows) == 12
    assert rows[4] == {"student": "bob", "question": "cc", "answer": "-2*sqrt(k*m)",
                       "status": "wrong", "method": report["bob", "cc"].verdict.method,
                       "diagnosis": "sign",
                       "explanation": report["bob", "cc"].verdict.explanation, "error": "",
                       "reference": "2*sqrt(k*m)"}


def test_json_round_trip(report):
    data = json.loads(report.to_json())
    assert data["questions"][1] == {"question": "cc", "right": 1, "wrong": 3, "unreadable": 0,
                                    "unanswered": 0, "diagnosis": "constant factor",
                                    "diagnosis_count": 2}
    back = GradeReport.from_json(report.to_json())
    assert back.questions == report.questions
    assert [(a.student, a.question, a.answer, a.status, a.error) for a in back.answers] == \
        [(a.student, a.question, a.answer, a.status, a.error) for a in report.answers]
    before, after = report["bob", "cc"].verdict, back["bob", "cc"].verdict
    assert (after.equivalent, after.method, after.explanation, after.diagnosis) == \
        (before.equivalent, before.method, before.explanation, before.diagnosis)
    assert after.counterexample.to_dict() == before.counterexample.to_dict()


def test_the_report_is_frozen(report):
    with pytest.raises(AttributeError, match="cannot assign"):
        report.answers = ()


def test_resuming_checks_only_the_new_or_changed_answers(report, tmp_path):
    more = dict(SUBMISSIONS, eve={"wn": "sqrt(k/m)", "cc": "2*sqrt(m*k)", "zeta": "0"})
    more["dee"] = dict(SUBMISSIONS["dee"], cc="2*sqrt(k*m)")
    again = grade(more, KEY, workers=1, timeout=20, previous=report)
    assert again.reused == 11                            # 12 before, dee's cc changed
    assert again["dee", "cc"].status == "right" and again["eve", "cc"].status == "right"
    assert again["eve", "zeta"].status == "wrong"
    assert again["bob", "cc"] is report["bob", "cc"]
    for kind, text in (("json", report.to_json()), ("csv", report.to_csv())):
        path = tmp_path / f"earlier.{kind}"
        path.write_text(text, encoding="utf-8")
        resumed = grade(SUBMISSIONS, KEY, workers=1, previous=path)
        assert resumed.reused == 12
        assert [a.status for a in resumed.answers] == [a.status for a in report.answers]


def test_a_changed_reference_is_graded_again_on_resume(report):
    fixed = dict(KEY, cc="sqrt(k*m)")
    again = grade(SUBMISSIONS, fixed, workers=1, timeout=20, previous=report)
    assert again.reused == 8
    assert [again[s, "cc"].status for s in SUBMISSIONS] == ["wrong", "wrong", "right", "wrong"]
    assert again["ann", "wn"].reference == "sqrt(k)/sqrt(m)"


def test_a_timed_out_answer_is_checked_again_on_resume():
    earlier = GradeReport((GradedAnswer("ann", "cc", "2*sqrt(k*m)", error="too slow",
                                        timed_out=True, reference="2*sqrt(k*m)"),),
                          ("cc",))
    again = grade({"ann": {"cc": "2*sqrt(k*m)"}}, {"cc": "2*sqrt(k*m)"}, workers=1,
                  previous=earlier)
    assert again.reused == 0 and again["ann", "cc"].status == "right"


def test_a_check_that_runs_out_of_time_is_recorded():
    x = sp.Symbol("x", positive=True)
    huge = sp.Add(sp.Pow(sp.Integer(7), sp.Integer(10**9), evaluate=False), x, evaluate=False)
    result = grade({"ann": {"q": "x"}, "bob": {"q": "2*x"}}, {"q": huge}, workers=2,
                   timeout=0.5)
    for student in ("ann", "bob"):
        assert result[student, "q"].status == "unreadable" and result[student, "q"].timed_out
        assert "time limit of 0.5 s" in result[student, "q"].error


class _InProcessPool:
    """A stand-in for a worker pool of grade's own: records its size, runs jobs here."""

    sizes: list = []

    def __init__(self, size):
        self.sizes.append(size)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def start(self):
        pass

    def run(self, function, *args, timeout):
        return function(*args)


def test_a_class_is_graded_in_the_shared_workers_when_they_are_enough(monkeypatch):
    """Up to os.cpu_count() workers, grade starts no process: the shared pool's serve it."""
    sandbox.start()
    monkeypatch.setattr(sandbox, "Pool", None)          # any new pool would fail
    result = grade({"ann": {"wn": "sqrt(k/m)"}, "bob": {"wn": "sqrt(m/k)"}},
                   {"wn": "sqrt(k/m)"}, workers=1)
    assert [result[s, "wn"].status for s in ("ann", "bob")] == ["right", "wrong"]


def test_more_workers_than_cores_get_a_pool_of_their_own(monkeypatch):
    monkeypatch.setattr(os, "cpu_count", lambda: 1)
    monkeypatch.setattr(sandbox, "Pool", _InProcessPool)
    _InProcessPool.sizes.clear()
    result = grade({"ann": {"wn": "sqrt(k/m)"}}, {"wn": "sqrt(k/m)"}, workers=2)
    assert result["ann", "wn"].status == "right" and _InProcessPool.sizes == [2]


@pytest.mark.parametrize("submissions, key, message", [
    ({"ann": {"q2": "1"}}, {"q1": "1"}, r"student 'ann' answers 'q2', which the key does not have"),
    (["ann"], {"q1": "1"}, r"submissions must map student ids"),
    ({"ann": "1"}, {"q1": "1"}, r"submissions\['ann'\] must map questions"),
    ({}, {}, r"key must map question ids to references"),
    ({}, {"q1": {"model": models.damped()}}, r"key\['q1'\]: a model needs a 'quantity'"),
    ({}, {"q1": {"reference": "1", "model": models.damped()}},
     r"key\['q1'\] must give either 'reference' or 'model'"),
    ({}, {"q1": {"model": models.damped(), "quantity": "speed"}},
     r"key\['q1'\]: quantity must be one of"),
])
def test_bad_submissions_or_key(submissions, key, message):
    with pytest.raises(SymvibTypeError, match=message):
        grade(submissions, key)


def test_a_bad_reference_in_the_key_is_an_error_at_once():
    with pytest.raises(ParseError, match=r"^key\['q1'\]: cannot read"):
        grade({"ann": {"q1": "1"}}, {"q1": "sqrt(("})


@pytest.mark.parametrize("options, message", [
    ({"workers": 0}, "workers must be a positive whole number, got 0"),
    ({"workers": 10**9}, "workers must be at most 64 .*got 1000000000; use a dask scheduler"),
    ({"timeout": -1}, "timeout must be a positive number"),
    ({"scheduler": 3}, "scheduler must be a dask scheduler address"),
])
def test_bad_options(options, message):
    with pytest.raises(SymvibTypeError, match=message):
        grade({"ann": {"q": "1"}}, {"q": "1"}, **options)


def test_a_bad_earlier_report(tmp_path):
    path = tmp_path / "old.json"
    path.write_text("{not json", encoding="utf-8")
    with pytest.raises(SymvibTypeError, match="an earlier report cannot be read as JSON"):
        grade({"ann": {"q": "1"}}, {"q": "1"}, previous=path)
    with pytest.raises(SymvibTypeError, match="cannot read the earlier report"):
        grade({"ann": {"q": "1"}}, {"q": "1"}, previous=tmp_path / "missing.json")


@pytest.mark.slow
def test_grading_through_dask_gives_the_same_report(report):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=1, processes=False, dashboard_address=None) \
            as cluster, distributed.Client(cluster) as client:
        on_dask = grade(SUBMISSIONS, KEY, timeout=20, scheduler=client)
    assert [(a.student, a.question, a.status, a.error) for a in on_dask.answers] == \
        [(a.student, a.question, a.status, a.error) for a in report.answers]
    assert on_dask["bob", "cc"].verdict == report["bob", "cc"].verdict


# --------------------------------------------------------------------------- the command

KEY_TOML = """
[questions.wn]
model = "damped"
quantity = "natural_frequency"

[questions.cc]
reference = "2*sqrt(k*m)"
"""

CSV_TEXT = "student,wn,cc\nann,sqrt(k/m),2*sqrt(k*m)\nbob,sqrt(m/k),sqrt((\n"


@pytest.fixture
def files(tmp_path):
    key = tmp_path / "key.toml"
    key.write_text(KEY_TOML, encoding="utf-8")
    answers = tmp_path / "answers.csv"
    answers.write_text(CSV_TEXT, encoding="utf-8")
    return key, answers


def test_command_prints_the_summary(files, capsys):
    key, answers = files
    assert main(["grade", str(key), str(answers), "--workers", "1", "--timeout", "20"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "2 students, 2 questions"
    assert out[2] == "cc: 1 right, 0 wrong, 1 unreadable"
    assert out[3:] == ["ann: 2/2", "bob: 0/2"]


def test_command_writes_csv_and_json(files, tmp_path, capsys):
    key, answers = files
    target = tmp_path / "report.csv"
    assert main(["grade", str(key), str(answers), "--format", "csv", "-o", str(target),
                 "--workers", "1"]) == 0
    rows = list(csv.DictReader(io.StringIO(target.read_text(encoding="utf-8"))))
    assert [(r["student"], r["question"], r["status"]) for r in rows] == [
        ("ann", "wn", "right"), ("ann", "cc", "right"), ("bob", "wn", "wrong"),
        ("bob", "cc", "unreadable")]
    assert main(["grade", str(key), str(answers), "--format", "json", "--workers", "1",
                 "--resume", str(target)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [a["status"] for a in data["answers"]] == ["right", "right", "wrong", "unreadable"]


@pytest.mark.parametrize("key_text, csv_text, message", [
    ("not toml [", CSV_TEXT, "the key .* is not TOML"),
    ("[other]\nx = 1\n", CSV_TEXT, r"must hold only \[questions.<id>\] tables"),
    ("[questions.q]\nquantity = 'period'\n", CSV_TEXT,
     r"\[questions.q\] must give reference"),
    ("[questions.q]\nmodel = 'nosuch'\nquantity = 'period'\n", CSV_TEXT, r"\[questions.q\]: "),
    ("[questions.wn]\nreference = 'x'\n", "name,wn\nann,1\n", "need a header row with a 'student'"),
    ("[questions.wn]\nreference = 'x'\n", "student,wn\nann,1,2\n", "line 2: 3 cells"),
    ("[questions.wn]\nreference = 'x'\n", "student,wn\nann,1\nann,2\n",
     "line 3: student 'ann' appears twice"),
    ("[questions.wn]\nreference = 'x'\n", "student,q9\nann,1\n",
     "student 'ann' answers 'q9', which the key does not have"),
])
def test_bad_files_give_one_line_and_status_2(tmp_path, capsys, key_text, csv_text, message):
    key = tmp_path / "key.toml"
    key.write_text(key_text, encoding="utf-8")
    answers = tmp_path / "answers.csv"
    answers.write_text(csv_text, encoding="utf-8")
    assert main(["grade", str(key), str(answers)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("symvib: error: ")
    assert pytest.importorskip("re").search(message, err)


def test_missing_files_give_status_2(tmp_path, capsys):
    assert main(["grade", str(tmp_path / "no.toml"), str(tmp_path / "no.csv")]) == 2
    assert capsys.readouterr().err.startswith("symvib: error: cannot read the key ")


NUMERIC_TORSIONAL = """
[model]
title = "Disc on a shaft, numeric"
coordinate = "theta"
angular = true
inertia = "J"

[symbols]
J = { assume = "positive", value = 0.5, unit = "kg*m^2" }
k_t = { assume = "positive", value = 200, unit = "N*m/rad" }

[[forces]]
kind = "torsional_spring"
stiffness = "k_t"
"""


def test_a_model_file_key_keeps_the_students_symbols(tmp_path, capsys):
    """Eq. 7 for a disc: sqrt(k_t/J) in the file's symbols is right, and so is 20 rad/s."""
    (tmp_path / "disc.toml").write_text(NUMERIC_TORSIONAL, encoding="utf-8")
    key = tmp_path / "key.toml"
    key.write_text("[questions.wn]\nmodel = 'disc.toml'\nquantity = 'natural_frequency'\n",
                   encoding="utf-8")
    answers = tmp_path / "answers.csv"
    answers.write_text("student,wn\nann,sqrt(k_t/J)\nbob,sqrt(J/k_t)\ncy,20\ndee,sqrt(2*k_t)\n"
                       "eve,21\n", encoding="utf-8")
    assert main(["grade", str(key), str(answers), "--format", "json", "--workers", "1",
                 "--timeout", "20"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [(a["student"], a["status"]) for a in data["answers"]] == [
        ("ann", "right"), ("bob", "wrong"), ("cy", "right"), ("dee", "right"), ("eve", "wrong")]
