"""QA walk 8, the language as a GAP programmer uses it: infinity arithmetic,
Sum/Product with an initial value, Test() of a transcript next to the script,
the Session's view of constants, sorting words of an fp group."""
from __future__ import annotations

import math

import pytest

from braidlang import Session
from braidlang.errors import BraidlangError


def _views(src: str) -> list[str]:
    return Session(out=lambda s: None).run_interactive(src)


# ---------------------------------------------------------------- infinity
def test_negative_infinity_and_sums_as_in_gap():
    # GAP's tst/testinstall/infinity.tst
    assert _views("-infinity; infinity + infinity; -infinity - infinity; infinity + 1; "
                  "1 + infinity; -infinity + 1; 1 - infinity; 2/3 - infinity; -(-infinity);") == [
        "-infinity", "infinity", "-infinity", "infinity", "infinity", "-infinity", "-infinity",
        "-infinity", "infinity"]


def test_negative_infinity_compares_below_every_number():
    assert _views("-infinity < 1; 1 < -infinity; -infinity < infinity; infinity < -infinity; "
                  "-infinity = -infinity; -infinity = infinity; -10^100 > -infinity;") == [
        "true", "false", "true", "false", "true", "false", "true"]
    assert _views("Set([infinity, 3, -infinity, 0, -infinity]); Maximum([-infinity, -5]); "
                  "String(-infinity); -[1, infinity];") == [
        "[ -infinity, 0, 3, infinity ]", "-5", '"-infinity"', "[ -1, -infinity ]"]


def test_negative_infinity_as_a_start_value():
    # the everyday idiom: best := -infinity, then the largest rank of a table
    s = Session(out=lambda t: None)
    s.run("best := -infinity;; for G in [Triod(), Star(4), Path(3)] do "
          "r := Length(AbelianInvariants(BraidGroup(G, 2))); if r > best then best := r; fi; od;")
    assert s["best"] == 3


@pytest.mark.parametrize("src", ["infinity - infinity;", "infinity + -infinity;",
                                 "-infinity - (-infinity);"])
def test_infinity_minus_infinity_has_no_value(src):
    with pytest.raises(BraidlangError, match="infinity - infinity has no value"):
        _views(src)


def test_infinity_times_a_number_is_still_an_error():
    with pytest.raises(BraidlangError, match=r"operation '\*' is not defined for infinity"):
        _views("infinity * 2;")


def test_negative_infinity_to_and_from_python():
    s = Session(out=lambda t: None)
    assert s.run("-infinity;") == -math.inf
    s["y"] = -math.inf
    assert s.run_interactive("y; y < -10^100;") == ["-infinity", "true"]


# ------------------------------------------------------- Sum/Product init
def test_product_with_an_initial_identity_word():
    src = ("B := BraidGroup(Triod(), 2);; Product([], One(B)); Product([B.1, B.1], One(B)); "
           "Product([1, 2], k -> B.1^k, One(B)); Product([], One(B)) = One(B); Product([]);")
    assert _views(src) == ["<identity ...>", "g1^2", "g1^3", "true", "1"]


def test_sum_with_an_initial_value_as_in_gap():
    assert _views("Sum([1, 2, 3], 10); Sum([1, 2], x -> x^2, 100); Sum([], [0, 0]); "
                  "Sum([1..4], x -> x); Product([2, 3], 5);") == ["16", "105", "[ 0, 0 ]", "10", "30"]


def test_a_word_from_random_letters_needs_the_initial_value():
    # a GAP user builds random words with Product(..., One(B)); on an empty
    # list the word must stay a word (it was the number 1, then 1 = One(B) failed)
    s = Session(out=lambda t: None)
    s.run("B := BraidGroup(CompleteGraph(4), 2);; gens := GeneratorsOfGroup(B);; "
          "w := Product(List([], i -> gens[i]), One(B));;")
    assert s.run_interactive("w = One(B); Order(w);") == ["true", "1"]


def test_sum_with_a_non_function_and_an_init_names_the_function_argument():
    with pytest.raises(BraidlangError, match="the second argument must be a function"):
        _views("Sum([1], 2, 3);")
    with pytest.raises(BraidlangError, match=r"wrong number of arguments \(4\); usage: Sum\(L\)"):
        _views("Sum([1], x -> x, 3, 4);")


# ------------------------------------------------------------------ Test()
def test_test_finds_a_transcript_next_to_the_script(tmp_path, monkeypatch):
    d = tmp_path / "sub"
    d.mkdir()
    (d / "t.tst").write_text("brd> Size(FreeGroup(1));\ninfinity\n")
    (d / "run.brd").write_text('ok := Test("t.tst");\n')
    monkeypatch.chdir(tmp_path)
    s = Session(out=lambda t: None)
    s.run('Read("sub/run.brd");')
    assert s["ok"] is True


def test_test_of_a_missing_transcript_says_it_cannot_read_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(BraidlangError) as e:
        _views('Test("nonexist.tst");')
    assert "Test: cannot read 'nonexist.tst': no such file" in str(e.value)
    assert "Errno" not in str(e.value)


# ----------------------------------------------------- Session constants
def test_session_reads_and_protects_the_constant_infinity():
    s = Session(out=lambda t: None)
    assert s["infinity"] == math.inf and "infinity" in s
    with pytest.raises(ValueError, match="constant"):
        s["infinity"] = 3
    with pytest.raises(ValueError, match="constant"):
        s.register("infinity", lambda: 3)
    assert s.run_interactive("infinity;") == ["infinity"]


# ----------------------------------------------------- words of fp groups
def test_sorting_words_of_an_fp_group_says_to_compare_with_equality():
    with pytest.raises(BraidlangError) as e:
        _views("f := FreeGroup(2);; S := f / [f.1^2];; Set([S.1, S.2]);")
    msg = str(e.value)
    assert "no normal form" in msg and "compare them with =" in msg
    assert "equal elements cannot be recognised" not in msg
    # equality itself works there, and Position/in use it
    assert _views("f := FreeGroup(2);; S := f / [f.1^2, f.2^3, (f.1*f.2)^2];; "
                  "S.1*S.2 in [S.2^-1*S.1]; Position([S.2, S.1], S.1^-1);") == ["true", "2"]


def test_test_refuses_a_gap_transcript_that_would_pass_empty(tmp_path, monkeypatch):
    # every line of a GAP .tst ("gap> " prompts) was a comment: "ok", nothing tested
    monkeypatch.chdir(tmp_path)
    (tmp_path / "g.tst").write_text("gap> 1 + 1;\n3\n")
    with pytest.raises(BraidlangError, match="only GAP's 'gap> ' prompts: write 'brd> '"):
        _views('Test("g.tst");')
    (tmp_path / "b.tst").write_text("brd> 1 + 1;\n2\n")
    assert _views('Test("b.tst");') == ["true"]


# --------------------------------------------------- standard-library names
def test_a_stdlib_name_cannot_be_assigned_before_it_loads():
    # Cycle := ... was silently replaced by the stdlib's function when
    # Wheel(4) loaded families.brd
    s = Session(out=lambda t: None)
    with pytest.raises(BraidlangError, match="'Cycle' is a standard-library function "
                                             r"\(families.brd\) and cannot be assigned"):
        s.run("Cycle := [1, 2, 3];")
    s.run("B := BraidGroup(Wheel(4), 2);;")
    assert s.run_interactive("Size(Cycle(5));") == ["5"]


def test_a_stdlib_name_cannot_be_assigned_after_it_loads():
    # Star := 4 after Triod() broke the next Triod() inside families.brd
    s = Session(out=lambda t: None)
    s.run("T := Triod();;")
    with pytest.raises(BraidlangError, match="'Star' is a standard-library function"):
        s.run("Star := 4;")
    assert s.run_interactive("Triod() = T;") == ["true"]
    with pytest.raises(ValueError, match="standard-library function"):
        s["Path"] = [1, 2]


def test_a_local_may_still_be_called_like_a_stdlib_function():
    assert _views("f := function() local Star; Star := 4; return Star + Size(Triod()); end;; "
                  "f();") == ["8"]


def test_word_in_a_group_without_motions_says_what_the_group_is():
    with pytest.raises(BraidlangError) as e:
        _views("B := BraidGroup(CompleteGraph(4), 2);; Q := B / [B.1];; Word(Q, Motion(B.1));")
    assert "cannot write loops as words: it is no braid group" in str(e.value)
    assert "rewriter" not in str(e.value)
    # a quotient by null-homotopic loops is the same braid group and still rewrites
    assert _views("B := BraidGroup(CompleteGraph(4), 2);; Q := B / [Comm(B.1, B.1)];; "
                  "Word(Q, Motion(B.1)^2);") == ["g1^2"]


# ------------------------------------------------------------ big powers
def test_a_power_of_a_conjugate_is_built_without_all_its_copies():
    # (a*b*a^-1)^k is a*b^k*a^-1: 10^6 copies were 3*10^6 letters, reduced after
    assert _views("f := FreeGroup(2);; x := (f.1*f.2*f.1^-1)^(10^6);; Length(x); "
                  "LettersOfWord((f.1*f.2*f.1^-1)^-2); (f.1*f.2)^3; (f.2^-1*f.1*f.2)^0;") == [
        "1000002", "[ 1, -2, -2, -1 ]", "f1*f2*f1*f2*f1*f2", "<identity ...>"]


def test_a_power_too_long_to_keep_is_an_error_not_an_exhausted_memory():
    # (f.1^(10^9) took all the memory; 2*10^7 letters took seconds and 160 MB)
    with pytest.raises(BraidlangError, match="the power would be a word of 20000000 letters"):
        _views("f := FreeGroup(2);; y := f.1^(2*10^7);")


def test_a_python_word_is_not_called_a_word_in_messages():
    s = Session(out=lambda t: None)
    s.run("f := FreeGroup(2);; S := f / [f.1^2];;")
    s["w"] = s.run("S.1;")  # run gives the library's Word: letters without the group
    with pytest.raises(BraidlangError) as e:
        s.run("Order(w);")
    assert "not a Python Word (letters without their group" in str(e.value)
    assert "not a word" not in str(e.value)


def test_stdlib_names_and_constants_cannot_be_unbound():
    # Unbind(Star) after Triod() made every later Triod() fail inside families.brd
    s = Session(out=lambda t: None)
    s.run("T := Triod();;")
    with pytest.raises(BraidlangError, match="'Star' is a standard-library function "
                                             r"\(families.brd\) and cannot be unbound"):
        s.run("Unbind(Star);")
    with pytest.raises(BraidlangError, match="'infinity' is a constant and cannot be unbound"):
        s.run("Unbind(infinity);")
    assert s.run_interactive("Triod() = T; x := 1;; Unbind(x);; IsBound(x);") == ["true", "false"]


# ------------------------------------------------------- strings for tables
def test_splitstring_as_gap_documents_it():
    # GAP's manual: a trailing separator makes no empty string, and the third
    # argument is white space (runs separate once); braidlang gave
    # [ "a", "b", "c", "d", "" ] and [ "home//user//dir" ]
    assert _views('SplitString("a;b;c;d;", ";"); SplitString("/home//user//dir/", "", "/"); '
                  'SplitString("substr1:substr2::substr4", ":"); SplitString("a,b,,c", ","); '
                  'SplitString("  x  y ", "", " "); SplitString(",", ",");') == [
        '[ "a", "b", "c", "d" ]', '[ "home", "user", "dir" ]',
        '[ "substr1", "substr2", "", "substr4" ]', '[ "a", "b", "", "c" ]', '[ "x", "y" ]',
        '[ "" ]']


def test_string_with_a_width_pads_like_gap():
    assert _views('String(5, 4); String("ab", -4); String(12345, 3); String(infinity, 9); '
                  'String([1], 6);') == ['"   5"', '"ab  "', '"12345"', '" infinity"', '" [ 1 ]"']
    with pytest.raises(BraidlangError, match="String: the width must be an integer"):
        _views('String(1, "a");')


def test_a_table_of_invariants_lines_up():
    s = Session(out=lambda t: None)
    s.run('rows := List([Triod(), Star(4)], G -> Concatenation(String(NumberOfVertices(G), 3), '
          'String(Length(AbelianInvariants(BraidGroup(G, 2))), 4)));')
    assert s["rows"] == ["  4   1", "  5   3"]


# ------------------------------------------------------------------ syntax
@pytest.mark.parametrize("src", ["local x;", "f := function(a)\n  Print(a);\n  local b;\n  return a;\nend;"])
def test_a_misplaced_local_says_where_local_belongs(src):
    # it was "expected ';' or '->' but found 'x'": 'local' read as a name
    with pytest.raises(BraidlangError) as e:
        Session(out=lambda t: None).run(src)
    assert "'local' declares a function's local variables: it must come first" in str(e.value)


def test_isnullhomotopic_of_a_path_says_where_it_goes():
    # it was "IsNullHomotopic: IsNullHomotopic needs a loop ..." (the name twice)
    with pytest.raises(BraidlangError) as e:
        _views('G := Triod();; m := PlanMotion(G, ["1", "2"], ["2", "3"]);; IsNullHomotopic(m);')
    msg = str(e.value)
    assert "the motion goes from [1, 2] to [2, 3], and IsNullHomotopic needs a loop" in msg
    assert "IsNullHomotopic: IsNullHomotopic" not in msg


# ------------------------------------------------------ lists with holes
def test_positions_in_a_list_with_holes_count_the_holes():
    # Positions(L, 5) was [ 2 ] and PositionProperty 2 for L = [ 1,, 5, 6 ]
    # (positions in a copy without the hole), while Position said 3
    assert _views("L := [1];; L[3] := 5;; L[4] := 6;; L; Position(L, 5); Positions(L, 5); "
                  "PositionProperty(L, x -> x = 5); PositionsProperty(L, x -> x > 1); "
                  "PositionSublist(L, [5, 6]); PositionSublist(L, [1, 5]);") == [
        "[ 1,, 5, 6 ]", "3", "[ 3 ]", "3", "[ 3, 4 ]", "3", "fail"]


def test_list_keeps_the_holes_as_gap_does():
    # GAP's manual: List([,1,,3,4], x-> x > 2) is [ , false,, true, true ]; the
    # holes were dropped, so entry i of the result was not f(L[i])
    assert _views("L := [];; L[2] := 1;; L[4] := 3;; L[5] := 4;; List(L, x -> x > 2); "
                  "List(L); List([1..3], x -> x^2);") == [
        "[ , false,, true, true ]", "[ , 1,, 3, 4 ]", "[ 1, 4, 9 ]"]


def test_concatenation_and_append_keep_the_holes_as_gap_does():
    # they were compacted: Concatenation([ 1,, 3 ], [ 7 ]) was [ 1, 3, 7 ], so
    # the 7 moved from position 4 to 3
    assert _views("L := [1];; L[3] := 3;; Concatenation(L, [7]); Concatenation([L, [7]]); "
                  "M := [0];; Append(M, L);; M; Length(M); Concatenation(\"ab\", \"c\");") == [
        "[ 1,, 3, 7 ]", "[ 1,, 3, 7 ]", "[ 0, 1,, 3 ]", "4", '"abc"']


# ---- review follow-ups (the docs walkthrough's findings in the language layer)
def test_library_errors_number_edges_from_one(tmp_path):
    from braidlang import Session
    from braidlang.errors import BraidlangError
    s = Session(out=__import__("io").StringIO())
    s.run('G := Graph(["a", "b"], [["a", "b"], ["a", "b"]]);;')
    for src, text in [('Motion(G, ["a"], [2, 2]);', "along edge 2"),
                      ('Motion(G, [["a"], ["b"]]);', "edges [1, 2] all join"),
                      ('Park(Motion(Triod(), ["1"], [1, 2]), "2");', "step 2 uses edge 2"),
                      ('InducedSubgraph(Triod(), ["1", "v"], [2]);', "edge 2 = v - 2")]:
        with pytest.raises(BraidlangError) as e:
            s.run(src)
        assert text in e.value.message, (src, e.value.message)


def test_pictures_number_edges_from_one_and_name_unwritable_files(tmp_path):
    from braidlang import Session
    from braidlang.errors import BraidlangError
    s = Session(out=__import__("io").StringIO())
    s.run(f'B := BraidGroup(Triod(), 2);; GeneratorSheet(B, "{tmp_path / "s.svg"}");')
    sheet = (tmp_path / "s.svg").read_text()
    assert "edges 3, 2, 1" in sheet and "edges 2, 1, 0" not in sheet
    s.run(f'Animate(Motion(B.1), "{tmp_path / "a.svg"}");')
    assert "edge 3:" in (tmp_path / "a.svg").read_text()
    for call in ('Animate(Motion(B.1), "/nonexistent/a.svg");',
                 'GeneratorSheet(B, "/nonexistent/s.svg");'):
        with pytest.raises(BraidlangError, match="cannot write '/nonexistent/"):
            s.run(call)


def test_help_for_last_and_light_planar():
    from braidlang import Session
    s = Session(out=__import__("io").StringIO())
    s.run("x := 5;;")
    assert s.help("last").startswith("last, last2, last3: the values")
    assert "cor:2pointGroups" in s.help("IsLightPlanar") and "converse" in s.help("IsLightPlanar")


def test_gap_prompt_transcripts_refused_by_the_command_line_too(tmp_path, capsys):
    from braidlang.cli import main
    t = tmp_path / "g.tst"
    t.write_text("gap> 1;\n1\n")
    assert main(["--test", str(t)]) == 1
    assert "only GAP's 'gap> ' prompts" in capsys.readouterr().err


def test_json_infinity_is_valid_json(capsys):
    import json
    from braidlang.cli import main
    assert main(["--json", "-e", "infinity; [infinity, -infinity]; Size(FreeGroup(1));"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [json.loads(x) for x in lines] == ["infinity", ["infinity", "-infinity"], "infinity"]
