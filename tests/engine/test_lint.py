from safeplan.engine.lint import lint


def codes(problems):
    return sorted((p.code, p.line) for p in problems)


def test_shipped_rules_lint_clean(root):
    assert lint([root / "rules"]) == []


def test_lint_reports_each_kind_of_problem_with_its_line(tmp_path):
    f = tmp_path / "p.lp"
    f.write_text(
        "%@id X.1\n%@layer organizational\n%@message m\n"
        "layer_o(A, f) :- hazardous(A), harm_to(A).\n"
        "\n"
        "layer_o(A, f) :- action(A).\n"
        "%@id X.1\n%@layer organizational\n%@message m\n"
        "layer_o(A, f) :- involves(A, R).\n")
    found = codes(lint([f]))
    assert ("arity", 4) in found and ("undefined", 4) in found
    assert ("no-id", 6) in found and ("duplicate-id", 10) in found


def test_lint_reports_a_syntax_error_with_the_file_and_line(tmp_path):
    f = tmp_path / "s.lp"
    f.write_text("ok.\nbroken :- \n")
    (problem,) = lint([f])
    assert problem.code == "syntax" and str(f) in str(problem)


def test_predicates_defined_in_the_linted_files_are_not_undefined(tmp_path):
    f = tmp_path / "d.lp"
    f.write_text("zone(ward).\n%@id X.z\n%@layer organizational\n%@message m\n"
                 "layer_o(A, f) :- action(A), zone(ward).\n")
    assert lint([f]) == []


def test_pooled_facts_define_their_predicate(tmp_path):
    f = tmp_path / "pool.lp"
    f.write_text("zone(ward; theatre).\n%@id X.p\n%@layer organizational\n%@message m\n"
                 "layer_o(A, f) :- action(A), zone(ward).\n")
    assert lint([f]) == []
