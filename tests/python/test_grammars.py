"""Parametric and context-sensitive L-systems and user-defined interpretation from Python
(kernel/procedural/parametric_lsystem.h, lsystem_interpretation.h, python/bind_grammars.cpp)."""
import numpy as np
import pytest

import gestalt


def test_parametric_conditional_rules_derive_as_by_hand():
    s = gestalt.ParametricLSystem("B(2)A(4,4)", ["A(x,y): y <= 3 -> A(x*2, x+y)", "A(x,y): y > 3 -> B(x)A(x/y,0)",
                                                 "B(x): x < 1 -> C", "B(x): x >= 1 -> B(x-1)"])
    assert [s.derive(n) for n in range(5)] == ["B(2)A(4,4)", "B(1)B(4)A(1,0)", "B(0)B(3)A(2,1)", "CB(2)A(4,3)",
                                               "CB(1)A(8,7)"]
    assert s.derive_modules(5)[3] == ("A", [8 / 7, 0.0])
    signal = gestalt.ParametricLSystem("baaa", ["b < a -> b", "b -> a"])
    assert signal.derive(2) == "aaba"


def test_zk_grammar_and_a_python_callable_per_symbol():
    zk = gestalt.ParametricLSystem("zK", ["K -> (K)[K]zK"], paren_branches=True)
    assert zk.derive(1) == "z(K)[K]zK"
    d = gestalt.interpret("z(z)[z]zI", base="zk", angle=90)
    assert np.array_equal(d.path.ends, [[1, 0, 0], [1, 1, 0], [1, -1, 0], [2, 0, 0]])
    leaf = gestalt.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    assert np.array_equal(d.instance_mesh([leaf]).positions, [[2, 0, 0], [3, 0, 0], [2, 1, 0]])
    seen = []

    def grow(turtle, length, angle):
        seen.append((length, angle))
        turtle.forward(2 * length)
        turtle.turn(angle)

    d = gestalt.interpret("A(1,90)A(0.5,0)", {"A": grow})
    assert seen == [(1.0, 90.0), (0.5, 0.0)]
    assert np.allclose(d.path.ends, [[2, 0, 0], [2, 1, 0]], atol=0)
    d = gestalt.interpret("X(3)F", {"X": "move(p0)"})
    assert np.array_equal(d.path.starts, [[3, 0, 0]])


def test_errors_name_the_rule_and_the_symbol():
    with pytest.raises(gestalt.InvalidInput, match="rule 0 'A B': expected '->'"):
        gestalt.ParametricLSystem("A", ["A B"])
    with pytest.raises(gestalt.InvalidInput, match="unknown command 'jump'"):
        gestalt.interpret("A", {"A": "jump"})

    def bad(turtle):
        raise RuntimeError("from the callable")

    with pytest.raises(RuntimeError, match="from the callable"):
        gestalt.interpret("Q", {"Q": bad})
