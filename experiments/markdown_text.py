"""Strings from files (mapping descriptions, task and variable names, agent names) put into a
report's Markdown as text, never as markup: a name holding a backtick, a pipe, a newline or an
HTML tag must not end a code span, split a table row, start a heading or become live HTML in a
viewer that renders the report."""
import html
import re

# What can open markup inside a line (the text never starts one: it is placed mid-line).
_MARKDOWN_SPECIAL = re.compile(r"([\\`*_\[\]|#~])")


def text(value):
    """`value` as literal Markdown text on one line, for inside a line: HTML-escaped, the
    characters that open emphasis, code, links, tables and headings escaped."""
    one_line = " ".join(str(value).split())
    return _MARKDOWN_SPECIAL.sub(r"\\\1", html.escape(one_line, quote=False))


def code(value, in_table=False):
    """`value` as an inline code span on one line: fenced by more backticks than any run inside
    (CommonMark; code spans show their text literally, '<' included). In a table cell its pipes
    are escaped, as GitHub's tables split a row at any other pipe, code spans included."""
    one_line = " ".join(str(value).split())
    if in_table:
        one_line = one_line.replace("|", "\\|")
    longest = max((len(run) for run in re.findall(r"`+", one_line)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if one_line.startswith("`") or one_line.endswith("`") or longest else ""
    return f"{fence}{pad}{one_line}{pad}{fence}"
