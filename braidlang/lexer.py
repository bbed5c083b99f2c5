"""Pygments lexers for braidlang: scripts (``*.brd``) and transcripts (``*.tst``).

The REPL highlights input with :class:`BraidlangLexer`; documentation can use
both (Sphinx: ``.. code-block:: braidlang`` once the lexer is registered, or
``pygmentize -l braidlang/lexer.py:BraidlangLexer -x file.brd``).

>>> from pygments.token import Keyword, Name
>>> toks = [(t, v) for t, v in BraidlangLexer().get_tokens("G := graph segment a - b; end;") if v.strip()]
>>> toks[:3] == [(Name.Variable, "G"), (Token.Operator, ":="), (Keyword, "graph")]
True
"""
from __future__ import annotations

from pygments.lexer import Lexer, RegexLexer, bygroups, do_insertions, words
from pygments.token import (Comment, Generic, Keyword, Name, Number, Operator,
                            Punctuation, String, Text, Token, Whitespace)

#: Keywords of the language proper (GAP's, as braidlang has them).
KEYWORDS = (
    "if", "then", "elif", "else", "fi", "for", "in", "do", "od", "while",
    "repeat", "until", "function", "local", "return", "end", "break",
    "continue", "not", "and", "or", "mod", "rec", "quit",
)
#: Constants: shown like keywords but a distinct token, as GAP's manuals do.
CONSTANTS = ("true", "false", "fail", "infinity", "last", "last2", "last3")
#: The words of the ``graph ... end`` construction block (the paper's steps).
GRAPH_WORDS = ("graph", "segment", "add", "hanging", "edge", "stretch", "close", "cycle", "vertex")

ALL_WORDS = KEYWORDS + CONSTANTS + GRAPH_WORDS

_IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
# Only `graph` is reserved: `segment`, `edge`, `cycle`, ... are ordinary names outside a
# `graph ... end` block (`for edge in Edges(G) do`).  A step word is a keyword when a vertex
# name or another step word follows it (as in a block), or when it stands alone.
_STEP_FOLLOWS = (r"\b(?=\s*\Z|\s+(?!(?:" + "|".join(KEYWORDS + CONSTANTS) + r")\b)[A-Za-z0-9_\"])")


class BraidlangLexer(RegexLexer):
    """Lexer for braidlang source (GAP-style statements and ``graph ... end`` blocks)."""

    name = "braidlang"
    aliases = ["braidlang", "brd"]
    filenames = ["*.brd"]
    mimetypes = ["text/x-braidlang"]

    tokens = {
        "root": [
            # `?Name` help request (the REPL allows blanks before the `?`)
            (r"^([ \t]*)(\?.*)$", bygroups(Whitespace, Generic.Prompt)),
            (r"\s+", Whitespace),
            (r"#.*?$", Comment.Single),
            (r'"', String.Double, "string"),
            (r"'(?:\\.|[^'\\])'", String.Char),
            (words(KEYWORDS, suffix=r"\b"), Keyword),
            (words(CONSTANTS, suffix=r"\b"), Keyword.Constant),
            (words(("graph",), suffix=r"\b"), Keyword),
            (words(GRAPH_WORDS[1:], suffix=_STEP_FOLLOWS), Keyword),
            # A capitalised name followed by '(' is a call: builtins and stdlib are
            # written that way; the lexer must not import the evaluator to know them.
            (r"(" + _IDENT + r")(\s*)(\()", bygroups(Name.Function, Whitespace, Punctuation)),
            (r"(\.)(" + _IDENT + r")", bygroups(Punctuation, Name.Attribute)),
            (_IDENT, Name.Variable),
            (r"\d+\.\d+(?:[eE][+-]?\d+)?", Number.Float),
            (r"\d+", Number.Integer),
            (r":=|->|\.\.\.|\.\.|<>|<=|>=|[=<>+\-*/^~!]", Operator),
            (r"[()\[\]{},;:.]", Punctuation),
            (r".", Text),
        ],
        "string": [
            (r'\\.', String.Escape),
            (r'[^"\\\n]+', String.Double),
            (r'"', String.Double, "#pop"),
            (r"\n", String.Double),
        ],
    }


class BraidlangTranscriptLexer(Lexer):
    """Lexer for GAP-style transcripts: ``brd> `` / ``> `` input lines, output after.

    >>> toks = list(BraidlangTranscriptLexer().get_tokens("brd> 1 + 1;\\n2\\n"))
    >>> toks[0], toks[-1]
    ((Token.Generic.Prompt, 'brd> '), (Token.Generic.Output, '2\\n'))
    """

    name = "braidlang transcript"
    aliases = ["braidlang-session", "brd-tst"]
    filenames = ["*.tst"]
    mimetypes = ["text/x-braidlang-session"]

    def get_tokens_unprocessed(self, text):
        code_lexer = BraidlangLexer(**self.options)
        pos = 0
        code = ""
        insertions: list = []
        in_input = False
        for line in text.splitlines(keepends=True):
            prompt = None
            if line.startswith("brd>"):
                prompt = "brd> " if line.startswith("brd> ") else "brd>"
            elif in_input and line.startswith(">"):
                prompt = "> " if line.startswith("> ") else ">"
            if prompt is not None:
                in_input = True
                insertions.append((len(code), [(0, Generic.Prompt, prompt)]))
                code += line[len(prompt):]
            else:
                in_input = False
                if code:
                    yield from do_insertions(insertions, code_lexer.get_tokens_unprocessed(code))
                    code, insertions = "", []
                tok = Comment.Single if line.startswith("#") else Generic.Output
                yield pos, tok, line
            pos += len(line)
        if code:
            yield from do_insertions(insertions, code_lexer.get_tokens_unprocessed(code))


__all__ = ["BraidlangLexer", "BraidlangTranscriptLexer", "KEYWORDS", "CONSTANTS", "GRAPH_WORDS", "ALL_WORDS"]
