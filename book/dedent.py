#!/usr/bin/env python3
"""mdBook preprocessor: removes the common indentation of every fenced code block.

mdBook's `{{#include file:anchor}}` keeps the lines' indentation, so an
excerpt from inside an `impl` or a nested block starts 4 to 20 columns to the
right and runs off the page. This runs after mdBook's `links` preprocessor
(book.toml), when the includes have been expanded, and shifts each fenced
block left until its least indented line sits at the fence's own
indentation. Markdown outside code blocks is left as it is.

book.toml marks it optional: without python3 the book still builds, with the
listings indented as in the source.
"""

import json
import re
import sys

FENCE = re.compile(r"^( *)(```+|~~~+)")


def dedent_code_blocks(markdown):
    """The markdown with every fenced code block's common indentation removed."""
    lines = markdown.split("\n")
    out = []
    i = 0
    while i < len(lines):
        opening = FENCE.match(lines[i])
        if not opening:
            out.append(lines[i])
            i += 1
            continue
        indent, fence = opening.group(1), opening.group(2)
        closing = None
        for j in range(i + 1, len(lines)):
            match = FENCE.match(lines[j])
            if match and match.group(2)[0] == fence[0] and len(match.group(2)) >= len(fence):
                closing = j
                break
        if closing is None:
            # An unclosed fence runs to the end of the page: leave it alone.
            out.extend(lines[i:])
            break
        body = lines[i + 1 : closing]
        widths = [len(line) - len(line.lstrip(" ")) for line in body if line.strip()]
        extra = min(widths, default=len(indent)) - len(indent)
        out.append(lines[i])
        for line in body:
            out.append(line[extra:] if extra > 0 and line.strip() else line)
        out.append(lines[closing])
        i = closing + 1
    return "\n".join(out)


def visit(items):
    for item in items:
        chapter = item.get("Chapter") if isinstance(item, dict) else None
        if chapter is not None:
            chapter["content"] = dedent_code_blocks(chapter["content"])
            visit(chapter.get("sub_items", []))


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "supports":
        return 0  # plain markdown: any renderer
    _context, book = json.load(sys.stdin)
    visit(book.get("items", []))
    json.dump(book, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
