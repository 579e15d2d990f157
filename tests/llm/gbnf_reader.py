"""A small, independent reader of GBNF grammar text, for tests: recognise strings, draw random ones.

It reads the grammar back from its text (not from autotamp's data), so a test of it checks the
text that a server receives.  Supported: rules ``name ::= ...`` (a rule ends where the next
``name ::=`` line starts), ``|``, sequences, ``( )``, ``"..."`` with escapes, ``[...]`` classes
(ranges, ``^``), ``.``, the postfix ``? * +`` and ``{m}``, ``{m,}``, ``{m,n}``, and ``#`` comments.
Recognition computes, for each rule and position, every position where the rule can end
(memoised; the grammar must not be left-recursive, as llama.cpp also requires).
"""

from __future__ import annotations

import math
import random
import re
from dataclasses import dataclass
from typing import Union

_RULE_START = re.compile(r"^\s*([A-Za-z0-9_-]+)\s*::=")
_ESCAPES = {"n": "\n", "r": "\r", "t": "\t", "\\": "\\", '"': '"', "[": "[", "]": "]", "-": "-", "^": "^"}


@dataclass(frozen=True)
class Lit:
    text: str


@dataclass(frozen=True)
class Cls:
    ranges: tuple[tuple[str, str], ...]
    negated: bool = False

    def matches(self, char: str) -> bool:
        inside = any(lo <= char <= hi for lo, hi in self.ranges)
        return inside != self.negated


@dataclass(frozen=True)
class Name:
    name: str


@dataclass(frozen=True)
class Sq:
    items: tuple[Node, ...]


@dataclass(frozen=True)
class Alt:
    options: tuple[Node, ...]


@dataclass(frozen=True)
class Rep:
    item: Node
    low: int
    high: int | None


Node = Union[Lit, Cls, Name, Sq, Alt, Rep]


class GbnfError(ValueError):
    pass


class _Reader:
    def __init__(self, text: str) -> None:
        self.text = text
        self.pos = 0

    def peek(self) -> str:
        return self.text[self.pos] if self.pos < len(self.text) else ""

    def skip_space(self) -> None:
        while self.pos < len(self.text):
            if self.text[self.pos].isspace():
                self.pos += 1
            elif self.text[self.pos] == "#":
                while self.pos < len(self.text) and self.text[self.pos] != "\n":
                    self.pos += 1
            else:
                return

    def expression(self) -> Node:
        options = [self.sequence()]
        while True:
            self.skip_space()
            if self.peek() != "|":
                break
            self.pos += 1
            options.append(self.sequence())
        return options[0] if len(options) == 1 else Alt(tuple(options))

    def sequence(self) -> Node:
        items: list[Node] = []
        while True:
            self.skip_space()
            if self.peek() in ("", "|", ")"):
                break
            items.append(self.postfix(self.primary()))
        return items[0] if len(items) == 1 else Sq(tuple(items))

    def primary(self) -> Node:
        char = self.peek()
        if char == '"':
            self.pos += 1
            out = []
            while self.peek() != '"':
                if not self.peek():
                    raise GbnfError("unterminated string")
                out.append(self.char())
            self.pos += 1
            return Lit("".join(out))
        if char == "[":
            self.pos += 1
            negated = self.peek() == "^"
            self.pos += negated
            ranges = []
            while self.peek() != "]":
                if not self.peek():
                    raise GbnfError("unterminated class")
                lo = self.char()
                hi = lo
                if self.peek() == "-" and self.text[self.pos + 1 : self.pos + 2] != "]":
                    self.pos += 1
                    hi = self.char()
                ranges.append((lo, hi))
            self.pos += 1
            return Cls(tuple(ranges), negated)
        if char == "(":
            self.pos += 1
            inner = self.expression()
            self.skip_space()
            if self.peek() != ")":
                raise GbnfError(f"expected ')' at {self.pos}")
            self.pos += 1
            return inner
        if char == ".":
            self.pos += 1
            return Cls((), negated=True)
        match = re.match(r"[A-Za-z0-9_-]+", self.text[self.pos :])
        if not match:
            raise GbnfError(f"unexpected {char!r} at {self.pos}")
        self.pos += match.end()
        return Name(match.group())

    def char(self) -> str:
        char = self.text[self.pos]
        self.pos += 1
        if char != "\\":
            return char
        code = self.text[self.pos]
        self.pos += 1
        if code in "xuU":
            width = {"x": 2, "u": 4, "U": 8}[code]
            value = self.text[self.pos : self.pos + width]
            self.pos += width
            return chr(int(value, 16))
        if code not in _ESCAPES:
            raise GbnfError(f"unknown escape \\{code}")
        return _ESCAPES[code]

    def postfix(self, node: Node) -> Node:
        while True:
            char = self.peek()
            if char in ("?", "*", "+"):
                self.pos += 1
                node = Rep(node, 1 if char == "+" else 0, 1 if char == "?" else None)
            elif char == "{":
                end = self.text.index("}", self.pos)
                low, _, high = self.text[self.pos + 1 : end].partition(",")
                node = Rep(node, int(low), int(low) if "," not in self.text[self.pos:end] else (int(high) if high.strip() else None))
                self.pos = end + 1
            else:
                return node


def read_gbnf(text: str) -> dict[str, Node]:
    """The rules of a GBNF text (``root`` is the start rule)."""
    chunks: list[tuple[str, str]] = []
    for line in text.splitlines():
        start = _RULE_START.match(line)
        if start:
            chunks.append((start.group(1), line[start.end() :]))
        elif line.strip() and not line.strip().startswith("#"):
            if not chunks:
                raise GbnfError(f"text before the first rule: {line!r}")
            chunks[-1] = (chunks[-1][0], chunks[-1][1] + "\n" + line)
    rules: dict[str, Node] = {}
    for name, body in chunks:
        if name in rules:
            raise GbnfError(f"rule {name!r} defined twice")
        reader = _Reader(body)
        rules[name] = reader.expression()
        reader.skip_space()
        if reader.pos != len(body):
            raise GbnfError(f"rule {name!r}: cannot read {body[reader.pos:reader.pos + 20]!r}")
    for name, node in rules.items():
        for ref in _names(node):
            if ref not in rules:
                raise GbnfError(f"rule {name!r} uses the undefined rule {ref!r}")
    if "root" not in rules:
        raise GbnfError("no root rule")
    return rules


def _names(node: Node):
    if isinstance(node, Name):
        yield node.name
    elif isinstance(node, (Sq, Alt)):
        for child in node.items if isinstance(node, Sq) else node.options:
            yield from _names(child)
    elif isinstance(node, Rep):
        yield from _names(node.item)


class Gbnf:
    """A grammar read from GBNF text: ``accepts(text)``, ``longest()`` and ``sample(rng)``."""

    def __init__(self, text: str) -> None:
        self.rules = read_gbnf(text)
        self._height = self._heights()

    # -- recognition -------------------------------------------------------------------------

    def accepts(self, text: str, start: str = "root") -> bool:
        memo: dict[tuple[str, int], frozenset[int]] = {}
        return len(text) in self._ends(Name(start), text, 0, memo)

    def _ends(self, node: Node, text: str, pos: int, memo: dict) -> frozenset[int]:
        if isinstance(node, Lit):
            return frozenset({pos + len(node.text)}) if text.startswith(node.text, pos) else frozenset()
        if isinstance(node, Cls):
            return frozenset({pos + 1}) if pos < len(text) and node.matches(text[pos]) else frozenset()
        if isinstance(node, Name):
            key = (node.name, pos)
            if key not in memo:
                memo[key] = frozenset()  # left recursion would find nothing, not loop
                memo[key] = self._ends(self.rules[node.name], text, pos, memo)
            return memo[key]
        if isinstance(node, Sq):
            positions = frozenset({pos})
            for item in node.items:
                positions = frozenset().union(*(self._ends(item, text, p, memo) for p in positions))
                if not positions:
                    break
            return positions
        if isinstance(node, Alt):
            return frozenset().union(*(self._ends(option, text, pos, memo) for option in node.options))
        assert isinstance(node, Rep)
        result: set[int] = set()
        visited: set[int] = set()
        frontier, count = {pos}, 0
        while True:
            if count >= node.low:
                frontier -= visited  # expanded before: nothing new comes of it
                result |= frontier
                visited |= frontier
            if not frontier or (node.high is not None and count == node.high):
                return frozenset(result)
            frontier = set().union(*(self._ends(node.item, text, p, memo) for p in frontier))
            count += 1

    # -- length ------------------------------------------------------------------------------

    def longest(self, start: str = "root") -> float:
        """The length of the grammar's longest string (``math.inf``: a rule that can reach itself, a
        ``*``/``+`` or a negated class, so no longest one); only matching strings count."""
        known: dict[str, float] = {}

        def of(node: Node) -> float:
            if isinstance(node, Lit):
                return len(node.text)
            if isinstance(node, Cls):
                return 1
            if isinstance(node, Name):
                if node.name not in known:
                    known[node.name] = math.inf  # reached again while measuring itself: unbounded
                    known[node.name] = of(self.rules[node.name])
                return known[node.name]
            if isinstance(node, Sq):
                return sum(of(item) for item in node.items)
            if isinstance(node, Alt):
                return max(of(option) for option in node.options)
            return math.inf if node.high is None else node.high * of(node.item)

        return of(Name(start))

    # -- sampling ----------------------------------------------------------------------------

    def _heights(self) -> dict[str, int]:
        """How many rule expansions each rule needs at least to finish (a fixed point)."""
        infinite = 10**9
        heights = dict.fromkeys(self.rules, infinite)
        changed = True
        while changed:
            changed = False
            for name, node in self.rules.items():
                value = self._node_height(node, heights) + 1
                if value < heights[name]:
                    heights[name], changed = value, True
        return heights

    def _node_height(self, node: Node, heights: dict[str, int]) -> int:
        if isinstance(node, (Lit, Cls)):
            return 0
        if isinstance(node, Name):
            return heights[node.name]
        if isinstance(node, Sq):
            return max((self._node_height(item, heights) for item in node.items), default=0)
        if isinstance(node, Alt):
            return min(self._node_height(option, heights) for option in node.options)
        return 0 if node.low == 0 else self._node_height(node.item, heights)

    def sample(self, rng: random.Random, max_depth: int = 12, start: str = "root") -> str:
        """A random string of the grammar; past ``max_depth`` rule expansions it takes the shortest ways out."""
        out: list[str] = []
        self._draw(Name(start), rng, 0, max_depth, out)
        return "".join(out)

    def _draw(self, node: Node, rng: random.Random, depth: int, limit: int, out: list[str]) -> None:
        if isinstance(node, Lit):
            out.append(node.text)
        elif isinstance(node, Cls):
            if node.negated or not node.ranges:
                choices = [chr(c) for c in range(32, 127) if node.matches(chr(c))]
                out.append(rng.choice(choices))
            else:
                lo, hi = rng.choice(node.ranges)
                out.append(chr(rng.randint(ord(lo), ord(hi))))
        elif isinstance(node, Name):
            self._draw(self.rules[node.name], rng, depth + 1, limit, out)
        elif isinstance(node, Sq):
            for item in node.items:
                self._draw(item, rng, depth, limit, out)
        elif isinstance(node, Alt):
            options = list(node.options)
            if depth >= limit:
                best = min(self._node_height(o, self._height) for o in options)
                options = [o for o in options if self._node_height(o, self._height) == best]
            self._draw(rng.choice(options), rng, depth, limit, out)
        else:
            most = node.low + 3 if node.high is None else min(node.high, node.low + 3)
            count = node.low if depth >= limit else rng.randint(node.low, most)
            for _ in range(count):
                self._draw(node.item, rng, depth, limit, out)
