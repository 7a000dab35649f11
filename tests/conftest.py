"""Shared fixtures, and the ``slow`` marker for the tests a contributor skips while iterating.

``pytest -m "not slow"`` leaves out the notebooks (a Jupyter kernel each), the
command run as a subprocess (tests/test_cli.py marks its few; the rest run it
in-process), the property-based tests (every ``hypothesis`` test), the PDF
compiles and the tests listed in :data:`SLOW_TESTS` (measured with
``--durations``: several seconds each on a 2-core machine); CI runs everything.
"""

import os
import shutil
from pathlib import Path

import pytest

#: Test files whose every test is slow: a kernel or many generated examples each.
SLOW_FILES = {"test_notebooks.py"}
SLOW_SUFFIX = "_properties.py"


#: Tests (``file::name``, every parametrization) that took over 2 s (one of their cases) in
#: ``python -m pytest -n 2 --durations=0`` of the whole suite on the shared 2-core machine
#: under load (about 0.7 s unloaded): the comparison table of the checker, the model
#: derivations, the numeric cross-checks.
SLOW_TESTS: set[str] = {
    "test_body.py::test_eq5_static_balance_without_a_unique_solution",
    "test_cli.py::test_derive_default_prints_the_fig3_derivation",
    "test_cli.py::test_every_listed_model_works_in_every_subcommand",
    "test_cli.py::test_text_fits_the_terminal",
    "test_check.py::test_atan_against_atan2_in_the_right_quadrant",
    "test_check.py::test_diagnoses_of_the_undamped_response",
    "test_check.py::test_diagnosis_omega_n_where_omega_d_belongs",
    "test_check.py::test_diagnosis_quadrant",
    "test_check.py::test_diagnosis_residual_of_the_equation_of_motion",
    "test_check.py::test_diagnosis_satisfies_the_ode_but_not_x0",
    "test_check.py::test_diagnosis_with_an_explicit_ode",
    "test_check.py::test_hanging_simplification_is_stopped_within_the_limit",
    "test_check.py::test_piecewise_reference_names_the_branch",
    "test_check.py::test_slow_evaluation_gives_a_verdict_within_the_limit",
    "test_check.py::test_student_answers",
    "test_check.py::test_sympy_candidates",
    "test_check.py::test_underdamped_form_continues_into_the_overdamped_case",
    "test_check_exact.py::test_a_truncated_digit_is_named",
    "test_check_exact.py::test_typed_decimals_stand_for_their_rounding_and_no_more",
    "test_check_steps.py::test_a_value_that_is_not_a_root_is_rejected_with_its_own_message",
    "test_check_steps.py::test_after_one_root_the_next_step_is_checked_against_that_root",
    "test_check_steps.py::test_one_root_of_the_characteristic_equation_is_accepted_as_one_of_the_roots",
    "test_derivation.py::test_fig3_follows_the_seed_order",
    "test_derivation.py::test_forced_model_shows_the_steady_state_and_total_response",
    "test_derivation.py::test_json_reloads_to_equal_relations",
    "test_derivation.py::test_renderings_use_textbook_notation",
    "test_derivation.py::test_unbalance_model_cites_eqs_38_to_41",
    "test_design.py::test_damping_ratio_from_the_amplitude_ratio_over_five_cycles",
    "test_design.py::test_off_the_main_thread_the_exact_route_still_runs",
    "test_display.py::test_derivation_latex_has_no_labels_to_collide",
    "test_display.py::test_free_body_step_and_check_results_show_latex",
    "test_display.py::test_the_table_names_every_result",
    "test_energy.py::test_equilibria_of_a_huge_balance_are_refused",
    "test_energy.py::test_equilibria_of_the_bead_on_a_spinning_hoop_name_the_condition",
    "test_energy.py::test_inverted_pendulum_has_negative_stiffness",
    "test_energy.py::test_linearized_equation_is_the_first_order_series",
    "test_energy.py::test_natural_frequency_and_rayleigh_agree",
    "test_evaluator_edges.py::test_dsolve_on_extreme_coefficients_is_fast_and_agrees",
    "test_excitation.py::test_all_case_step_and_impulse_lambdify_stably_at_every_zeta",
    "test_excitation.py::test_base_excitation_amplitudes_in_r_and_zeta",
    "test_excitation.py::test_base_excitation_phase_read_off_solve_ivp",
    "test_excitation.py::test_duhamel_agrees_with_dsolve",
    "test_excitation.py::test_duhamel_agrees_with_solve_ivp",
    "test_excitation.py::test_duhamel_of_a_pulse_is_the_laplace_response",
    "test_excitation.py::test_duhamel_of_a_symbolic_model_is_the_step_response_per_case",
    "test_excitation.py::test_duhamel_with_initial_conditions_agrees_with_dsolve",
    "test_excitation.py::test_force_transmissibility_from_the_force_excited_system",
    "test_excitation.py::test_impulse_response_is_the_derivative_of_the_step",
    "test_excitation.py::test_step_response_of_a_symbolic_model_is_a_piecewise_over_the_cases",
    "test_excitation.py::test_step_response_solves_the_ode_from_rest",
    "test_excitation.py::test_transmissibility_peak_is_stationary_symbolically",
    "test_forced.py::test_eq35_peak_of_the_magnification_factor",
    "test_forced.py::test_periodic_steady_state_is_the_sum_of_the_harmonics_steady_states",
    "test_forced.py::test_response_symbolic_frequency_undamped_piecewise",
    "test_forced.py::test_response_with_possibly_zero_damping_includes_resonance",
    "test_forced.py::test_steady_amplitude_and_phase_match_solve_ivp",
    "test_free.py::test_amplitude_phase_eq26_equals_standard_form",
    "test_free.py::test_amplitude_phase_eq26_numeric",
    "test_free.py::test_amplitude_phase_in_zeta_and_omega_n",
    "test_free.py::test_critical_symbolic_is_eq28_exactly",
    "test_free.py::test_numeric_response_solves_eq16",
    "test_free.py::test_overdamped_exponents_eq27_in_zeta_and_omega_n",
    "test_free.py::test_overdamped_symbolic_eq20_eq21",
    "test_free.py::test_piecewise_branches_solve_their_case",
    "test_free.py::test_piecewise_zeta_model_conditions_and_branches",
    "test_free.py::test_symbolic_response_solves_eq16",
    "test_friction.py::test_each_piece_solves_its_half_cycle_equation",
    "test_friction.py::test_the_response_evaluates_like_solve_ivp_between_the_stops",
    "test_friction.py::test_x_and_velocity_are_continuous_at_every_switch",
    "test_grade.py::test_a_changed_reference_is_graded_again_on_resume",
    "test_grade.py::test_a_check_that_runs_out_of_time_is_recorded",
    "test_grade.py::test_command_prints_the_summary",
    "test_grade.py::test_command_writes_csv_and_json",
    "test_grade.py::test_every_answer_gets_its_status",
    "test_grade.py::test_grading_through_dask_gives_the_same_report",
    "test_grade.py::test_resuming_checks_only_the_new_or_changed_answers",
    "test_loads.py::test_series_converges_to_the_wave",
    "test_loads.py::test_series_error_is_parseval_against_quadrature",
    "test_mdof.py::test_exact_chain_modes_agree_with_scipy_eigh",
    "test_mdof.py::test_modal_model_decouples_proportional_damping",
    "test_mdof.py::test_numeric_two_dof_free_response_is_exact",
    "test_mdof.py::test_symbolic_two_dof_free_response_satisfies_the_equations",
    "test_mdof.py::test_symbolic_two_dof_modes_are_orthonormal",
    "test_mdof.py::test_three_dof_crootof_free_response_agrees_with_solve_ivp",
    "test_mdof.py::test_two_dof_free_response_agrees_with_solve_ivp",
    "test_modelfile.py::test_latex_round_trip_holds_for_every_step_of_every_shipped_model",
    "test_modelfile_types.py::test_a_value_of_any_type_anywhere_is_read_or_refused_naming_the_key",
    "test_parsing.py::test_every_derivation_step_parses_back_from_its_latex",
    "test_readme.py::test_every_python_example_in_the_readme_runs",
    "test_sandbox.py::test_eight_concurrent_slow_checks_time_out_at_the_limit",
    "test_sandbox.py::test_many_checks_and_timeouts_leak_nothing",
    "test_sandbox.py::test_threads_and_processes_in_parallel_give_correct_answers",
    "test_sandbox.py::test_worker_killed_mid_check",
    "test_sandbox.py::test_worker_that_died_idle_is_replaced",
    "test_support.py::test_symbolic_response_solves_the_relative_equation",
    "test_transient.py::test_every_case_against_solve_ivp",
    "test_verify_structure.py::test_sdof_responses_use_the_cheap_stage",
}


def _is_slow(item) -> bool:
    name = Path(str(item.fspath)).name
    return (name in SLOW_FILES or name.endswith(SLOW_SUFFIX)
            or "pdflatex" in getattr(item, "fixturenames", ())
            or getattr(getattr(item, "obj", None), "is_hypothesis_test", False)
            or _key(item) in SLOW_TESTS)


#: The longest tests of the suite (``file::name``, every parametrization), from
#: ``--durations`` of the whole suite: under xdist they are collected first, so that no
#: worker starts one when the others have run out of tests (``--dist worksteal`` in
#: pyproject.toml lets an idle worker take the tests still queued on a busy one).
LONGEST = (
    "test_check_corpus.py::test_no_wrong_answer_is_accepted",
    "test_voila.py::test_a_student_moves_a_slider_and_gets_a_verdict_in_voila",
    "test_forced_properties.py::test_total_response_meets_ode_and_initial_conditions",
    "test_mdof.py::test_exact_chain_modes_agree_with_scipy_eigh",
    "test_mdof_derivation.py::test_the_pdf_of_each_model_of_several_coordinates",
    "test_support.py::test_symbolic_response_solves_the_relative_equation",
    "test_modelfile.py::test_latex_round_trip_holds_for_every_step_of_every_shipped_model",
    "test_readme.py::test_every_python_example_in_the_readme_runs",
    "test_mdof.py::test_modal_model_decouples_proportional_damping",
    "test_forced.py::test_periodic_steady_state_is_the_sum_of_the_harmonics_steady_states",
    "test_mdof.py::test_two_dof_free_response_agrees_with_solve_ivp",
    "test_check_corpus.py::test_the_oracle_agrees_with_the_labels",
)


def _key(item) -> str:
    return f"{Path(str(item.fspath)).name}::{getattr(item, 'originalname', item.name)}"


def pytest_collection_modifyitems(config, items):
    for item in items:
        if _is_slow(item):
            item.add_marker(pytest.mark.slow)
    if hasattr(config, "workerinput"):      # an xdist worker: every worker sorts alike
        rank = {key: index for index, key in enumerate(LONGEST)}
        items.sort(key=lambda item: rank.get(_key(item), len(rank)))   # stable: the rest keep


@pytest.fixture
def pdflatex():
    """The path of pdflatex: skipped when it is missing locally, a failure in CI."""
    found = shutil.which("pdflatex")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is required in CI (.ci/run installs TeX Live)")
        pytest.skip("pdflatex is not installed (Debian: texlive-latex-base, -recommended)")
    return found


# The checker's time limit is the caller's wall time, and the stages inside a check count
# CPU time (so a verdict does not depend on load). The suite runs its checks on a shared
# machine, two test processes at once: give each check the wall time of a busy server
# (the stages' shares grow with it too, so not more than needed: 20 s is 4x the default).
# The limit itself is tested with explicit timeouts (tests/test_sandbox.py, test_check.py).
os.environ.setdefault("SYMVIB_CHECK_TIMEOUT", "20")
