#!/usr/bin/env bash
# Checks that the built book shows its maths with no network: run after
# `mdbook build book`.
#
# 1. The maths is rendered at build time: the HTML of every page has no
#    MathJax and loads no stylesheet, script or font from another host, and
#    KaTeX's stylesheet and every font it names are in the built book.
# 2. A reader sees no raw TeX: headless Chromium opens maths-heavy pages from
#    the disk and dumps their DOM, and the text outside KaTeX's markup (and
#    outside code) must not contain `\(`, `\)`, `\[`, `\]`, `$$` or a `$`
#    opening a formula,
#    nor any KaTeX error; each page must hold many rendered formulas.
#
# Usage: book/check-maths.sh [--screenshot FILE]  (from anywhere). Needs
# python3 and Debian's `chromium` (`apt-get install chromium`). Exits 1 and
# says what is wrong, or prints what it checked and exits 0.
set -euo pipefail

book_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
html_dir="$book_dir/book"
screenshot=""
if [[ "${1:-}" == "--screenshot" && -n "${2:-}" ]]; then
    screenshot="$2"
elif [[ $# -gt 0 ]]; then
    echo "usage: book/check-maths.sh [--screenshot FILE]" >&2
    exit 2
fi

for tool in python3 chromium; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "check-maths: $tool not found (on Debian: apt-get install $tool)" >&2
        exit 2
    fi
done
if [[ ! -f "$html_dir/index.html" ]]; then
    echo "check-maths: no built book at $html_dir; run 'mdbook build book' first" >&2
    exit 2
fi

# The pages with the most maths: the sampling appendix and chapter 2's
# derivation of the light integral.
pages=(appendix-sampling.html chapter-2/light-integral.html)

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Chromium's own profile in the temporary folder, so the check neither
# reads nor writes the user's; no GPU on a CI machine.
chromium_flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars
    --user-data-dir="$work/profile" --no-first-run)

for page in "${pages[@]}"; do
    if [[ ! -f "$html_dir/$page" ]]; then
        echo "check-maths: the book has no page $page" >&2
        exit 1
    fi
    # --virtual-time-budget lets the page's scripts run before the dump.
    timeout 120 chromium "${chromium_flags[@]}" --virtual-time-budget=5000 \
        --dump-dom "file://$html_dir/$page" > "$work/$(basename "$page").dom" 2> "$work/chromium.log" || {
        echo "check-maths: chromium could not open $page:" >&2
        tail -5 "$work/chromium.log" >&2
        exit 1
    }
done

if [[ -n "$screenshot" ]]; then
    timeout 120 chromium "${chromium_flags[@]}" --window-size=1000,1400 \
        --screenshot="$screenshot" "file://$html_dir/${pages[0]}" 2> "$work/chromium.log"
    echo "check-maths: screenshot of ${pages[0]} in $screenshot"
fi

python3 - "$html_dir" "$work" "${pages[@]}" <<'PYTHON'
"""The checks on the built HTML and on Chromium's DOM dumps (see the script)."""
import html.parser
import pathlib
import re
import sys

html_dir = pathlib.Path(sys.argv[1])
work = pathlib.Path(sys.argv[2])
pages = sys.argv[3:]
problems = []

# 1. No maths from the network, on any page.
remote = re.compile(r'<(?:link|script)\b[^>]*\b(?:href|src)="(?:https?:)?//[^"]*"', re.I)
for page in sorted(html_dir.rglob("*.html")):
    text = page.read_text(encoding="utf-8")
    name = page.relative_to(html_dir)
    if "mathjax" in text.lower():
        problems.append(f"{name}: mentions MathJax")
    for match in remote.finditer(text):
        problems.append(f"{name}: loads from another host: {match.group(0)}")
stylesheet = html_dir / "katex" / "katex.min.css"
if not stylesheet.is_file():
    problems.append(f"KaTeX's stylesheet is missing from the built book ({stylesheet})")
else:
    urls = re.findall(r"url\(([^)]+)\)", stylesheet.read_text(encoding="utf-8"))
    if not urls:
        problems.append("KaTeX's stylesheet names no font")
    for url in urls:
        url = url.strip("'\"")
        if re.match(r"(?:https?:)?//", url):
            problems.append(f"KaTeX's stylesheet loads {url} from another host")
        elif not (stylesheet.parent / url).is_file():
            problems.append(f"KaTeX's stylesheet names {url}, missing from the built book")
for page in pages:
    if 'katex/katex.min.css"' not in (html_dir / page).read_text(encoding="utf-8"):
        problems.append(f"{page}: does not link the book's KaTeX stylesheet")


class VisibleText(html.parser.HTMLParser):
    """The text a reader sees outside KaTeX's markup, code and scripts, and
    the number of rendered formulas and of KaTeX errors."""

    SKIPPED = {"script", "style", "code", "pre", "template", "noscript"}
    VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input",
            "link", "meta", "source", "track", "wbr"}

    def __init__(self):
        super().__init__()
        self.stack = []  # (tag, hidden) for every open element
        self.text = []
        self.formulas = 0
        self.errors = 0

    def hidden(self):
        return bool(self.stack) and self.stack[-1][1]

    def handle_starttag(self, tag, attrs):
        classes = (dict(attrs).get("class") or "").split()
        if "katex" in classes:
            self.formulas += 1
        if "katex-error" in classes:
            self.errors += 1
        if tag in self.VOID:
            return
        hidden = self.hidden() or tag in self.SKIPPED or "katex" in classes
        self.stack.append((tag, hidden))

    def handle_endtag(self, tag):
        if tag in self.VOID:
            return
        # Pop up to the matching element; the DOM dump is well nested.
        for depth in range(len(self.stack) - 1, -1, -1):
            if self.stack[depth][0] == tag:
                del self.stack[depth:]
                break

    def handle_data(self, data):
        if not self.hidden():
            self.text.append(data)


# Raw maths: a TeX delimiter, or a dollar sign opening a formula (`$x`,
# `$\alpha`); a price-like "\$5" in prose is allowed.
raw_tex = re.compile(r"\\\(|\\\)|\\\[|\\\]|\$\$|\$[A-Za-z\\{]")
for page in pages:
    parser = VisibleText()
    parser.feed((work / (pathlib.Path(page).name + ".dom")).read_text(encoding="utf-8"))
    text = "".join(parser.text)
    found = []
    for match in raw_tex.finditer(text):
        context = text[max(0, match.start() - 40) : match.end() + 40].replace("\n", " ")
        found.append(f"{page}: raw TeX visible: ...{context}...")
    if parser.errors:
        found.append(f"{page}: {parser.errors} formulas KaTeX could not render")
    # Both pages hold dozens of formulas: a page whose maths did not render
    # has none in KaTeX's markup.
    if parser.formulas < 20:
        found.append(f"{page}: only {parser.formulas} rendered formulas")
    if not found:
        print(f"check-maths: {page}: {parser.formulas} rendered formulas, no raw TeX visible")
    problems.extend(found)

if problems:
    print("check-maths: the book's maths would not show without a network:", file=sys.stderr)
    for problem in problems[:40]:
        print(f"  {problem}", file=sys.stderr)
    sys.exit(1)
print(f"check-maths: {len(list(html_dir.rglob('*.html')))} pages load nothing from another host")
PYTHON
