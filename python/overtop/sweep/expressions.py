"""Derived case values: small arithmetic expressions over other case values, evaluated without eval.

An expression is text such as ``"-8 * {fluid.region.0.level} / sqrt(3 * {wave.height})"``: numbers,
``+ - * / // % **``, parentheses, the constant ``pi``, the functions in :data:`FUNCTIONS`, and
``{key.path}`` references to values of the case being built. It is parsed once with :mod:`ast` and
every node is checked against this whitelist; evaluation walks the tree, so nothing else (names,
attributes, calls to anything but :data:`FUNCTIONS`) can ever run. An expression that is a single
reference, ``"{wave.height}"``, copies the value as it is (any type).
"""

from __future__ import annotations

import ast
import math
import operator
import re
from collections.abc import Callable
from typing import Any

#: Functions an expression may call (math module semantics; angles in radians).
FUNCTIONS: dict[str, Callable[..., float]] = {
    "sqrt": math.sqrt,
    "exp": math.exp,
    "log": math.log,
    "log10": math.log10,
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "tanh": math.tanh,
    "atan": math.atan,
    "atan2": math.atan2,
    "cosh": math.cosh,
    "sinh": math.sinh,
    "abs": abs,
    "min": min,
    "max": max,
    "floor": math.floor,
    "ceil": math.ceil,
}
CONSTANTS: dict[str, float] = {"pi": math.pi}

_BINARY: dict[type[ast.operator], Callable[[Any, Any], Any]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.FloorDiv: operator.floordiv,
    ast.Mod: operator.mod,
    ast.Pow: operator.pow,
}
_UNARY: dict[type[ast.unaryop], Callable[[Any], Any]] = {
    ast.UAdd: operator.pos,
    ast.USub: operator.neg,
}
_REFERENCE = re.compile(r"\{([^{}]+)\}")


class ExpressionSyntaxError(ValueError):
    """The expression text is not a valid expression (a mistake in the campaign file)."""


class ExpressionValueError(ValueError):
    """The expression could not be evaluated for one case (division by zero, sqrt of a negative)."""


class Expression:
    """A parsed, whitelisted arithmetic expression with ``{key.path}`` references."""

    def __init__(self, text: str) -> None:
        if not isinstance(text, str):
            raise ExpressionSyntaxError(f"must be a string expression, got {text!r}")
        self.text = text
        self.references: tuple[str, ...] = tuple(m.strip() for m in _REFERENCE.findall(text))
        slots = iter(range(len(self.references)))
        python = _REFERENCE.sub(lambda _: f" _ref{next(slots)} ", text)
        self._single = python.strip() == "_ref0" and len(self.references) == 1
        try:
            self._tree = ast.parse(python.strip(), mode="eval").body
        except SyntaxError as exc:
            raise ExpressionSyntaxError(f"invalid expression {text!r}: {exc.msg}") from None
        self._check(self._tree)

    def _check(self, node: ast.AST) -> None:
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            self._check(node.left)
            self._check(node.right)
        elif isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
            self._check(node.operand)
        elif isinstance(node, ast.Constant) and type(node.value) in (int, float):
            pass
        elif isinstance(node, ast.Name) and (
            node.id in CONSTANTS or re.fullmatch(r"_ref\d+", node.id)
        ):
            pass
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in FUNCTIONS
            and not node.keywords
        ):
            for arg in node.args:
                self._check(arg)
        else:
            raise ExpressionSyntaxError(
                f"{self.text!r}: {ast.unparse(node)!r} is not allowed (numbers, "
                f"+ - * / // % **, pi, {{key.path}} references and the functions "
                f"{', '.join(sorted(FUNCTIONS))})"
            )

    def evaluate(self, lookup: Callable[[str], Any]) -> Any:
        """The value, with each ``{key.path}`` replaced by ``lookup(path)``."""
        values = [lookup(path) for path in self.references]
        if self._single:
            return values[0]
        for path, value in zip(self.references, values, strict=True):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ExpressionValueError(f"{{{path}}} is {value!r}, not a number")
        try:
            result = self._evaluate(self._tree, values)
        except (ArithmeticError, ValueError, TypeError) as exc:
            raise ExpressionValueError(f"{self.text!r}: {exc}") from None
        if isinstance(result, complex) or not math.isfinite(result):
            raise ExpressionValueError(f"{self.text!r}: result {result} is not a finite number")
        return float(result)

    def _evaluate(self, node: ast.AST, values: list[Any]) -> Any:
        if isinstance(node, ast.BinOp):
            return _BINARY[type(node.op)](
                self._evaluate(node.left, values), self._evaluate(node.right, values)
            )
        if isinstance(node, ast.UnaryOp):
            return _UNARY[type(node.op)](self._evaluate(node.operand, values))
        if isinstance(node, ast.Constant):
            return node.value
        if isinstance(node, ast.Name):
            if node.id in CONSTANTS:
                return CONSTANTS[node.id]
            return values[int(node.id[4:])]
        assert isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
        return FUNCTIONS[node.func.id](*(self._evaluate(arg, values) for arg in node.args))
