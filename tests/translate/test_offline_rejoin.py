"""Rejoining a piece cut too short: which joins are offered, in which order, and what a join keeps."""

from __future__ import annotations

from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.rejoin import rejoinings
from autotamp.translate.offline.splitting import Piece
from autotamp.translate.offline.text import Token


def _piece(words: str, sentence: int = 0, link: str | None = None) -> Piece:
    return Piece([Token(Kind.FILLER, w) for w in words.split()], sentence, link, shown=words.split())


def _words(pieces: list[Piece]) -> list[str]:
    return [" ".join(t.text for t in p.tokens) for p in pieces]


def test_a_join_keeps_the_words_in_order_and_the_first_connective() -> None:
    joined = _piece("proceed", link="after").followed_by(_piece("to the bedroom", link="then"))
    assert [t.text for t in joined.tokens] == ["proceed", "to", "the", "bedroom"]
    assert joined.shown == ["proceed", "to", "the", "bedroom"]
    assert joined.link == "after"


def test_a_join_takes_the_second_connective_when_the_first_has_none() -> None:
    assert _piece("proceed").followed_by(_piece("to the bedroom", link="then")).link == "then"


def test_the_next_neighbour_is_tried_before_the_previous_one() -> None:
    pieces = [_piece("a"), _piece("b"), _piece("c")]
    assert [_words(p) for p in rejoinings(pieces, 1)] == [["a", "b c"], ["a b", "c"]]


def test_the_first_and_last_piece_have_one_neighbour_each() -> None:
    pieces = [_piece("a"), _piece("b")]
    assert [_words(p) for p in rejoinings(pieces, 0)] == [["a b"]]
    assert [_words(p) for p in rejoinings(pieces, 1)] == [["a b"]]


def test_no_join_crosses_a_sentence() -> None:
    pieces = [_piece("a", 0), _piece("b", 1), _piece("c", 2)]
    assert list(rejoinings(pieces, 1)) == []
