#!/usr/bin/python3
"""The rendered report as a reader meets it: renders the committed dataset (report/data) twice
with the built binary into a temporary directory and fails, for the article (report.*) and its
companion (companion.*) alike, on
  - text or ink outside the page box (pdftotext -bbox words, pdftoppm images: a blank margin
    strip round every page),
  - overfull boxes, undefined references or a float too large in the LaTeX log,
  - a figure file referenced but missing, or a figure file never referenced (report.tex names the
    PDFs, report.md the PNGs),
  - Markdown a reader on GitHub would see broken: a table of contents link that matches no
    heading's anchor, a table without a blank line before and after it (GitHub would run the
    caption into it), a table column that is empty in every row,
  - two renders that differ in any byte of a document (.md, .tex, .pdf) or a figure,
  - an article of more than 30 pages, or whose first page does not hold the abstract,
  - type below 7 pt in either document's LaTeX (\tiny, or \fontsize under 7 pt), or a table
    listed twice in a list of tables (a long table's caption repeated on every page),
  - a command of the article's Markdown (its sh blocks) that its PDF's text does not hold as
    typed (an option's "--" set as one dash cannot be copied from the PDF),
  - a link from one document into the other (companion.md#anchor, companion.pdf#label and back)
    that the other does not resolve.
It measures nothing by eye: every rule is general, so figures added later are checked the same.

Usage: report_check.py VAUP_BINARY SOURCE_DIR [KEEP_DIR]
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile
import unicodedata

# No ink within this distance of the paper's edge (the text block has 2.5 cm margins; the page
# number sits 1.4 cm above the bottom edge).
MARGIN_CM = 0.6
DPI = 30

failures = []


def fail(message):
    failures.append(message)


def render(vaup, source, out):
    command = [vaup, "report", "--data", os.path.join(source, "report", "data"),
               "--published", os.path.join(source, "experiments", "published"),
               "--templates", os.path.join(source, "templates"), "--out", out]
    result = subprocess.run(command, cwd=source, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"report_check: {' '.join(command)} failed ({result.returncode}):\n"
                 f"{result.stdout}{result.stderr}")


DOCUMENTS = ["report", "companion"]
MAX_ARTICLE_PAGES = 30


def check_log(out, doc):
    log_path = os.path.join(out, ".tex-build", f"{doc}.log")
    with open(log_path, encoding="latin-1") as f:
        log = f.read()
    for pattern, what in [(r"^Overfull \\[hv]box.*$", "overfull box"),
                          (r"^LaTeX Warning: Reference .* undefined.*$", "undefined reference"),
                          (r"^LaTeX Warning: Float too large.*$", "float too large"),
                          (r"^! .*$", "TeX error")]:
        hits = re.findall(pattern, log, flags=re.M)
        for h in hits[:5]:
            fail(f"{log_path}: {what}: {h.strip()}")
        if len(hits) > 5:
            fail(f"{log_path}: {len(hits) - 5} more of: {what}")


def read(out, name):
    with open(os.path.join(out, name), encoding="utf-8") as f:
        return f.read()


def check_figures(out):
    tex = "".join(read(out, f"{d}.tex") for d in DOCUMENTS)
    md = "".join(read(out, f"{d}.md") for d in DOCUMENTS)
    referenced = set(re.findall(r"\\includegraphics(?:\[[^\]]*\])?\{(figures/[^}]+)\}", tex))
    referenced |= set(re.findall(r"!\[[^\]]*\]\((figures/[^)\s]+)\)", md))
    for name in sorted(referenced):
        if not os.path.isfile(os.path.join(out, name)):
            fail(f"{name}: referenced by the report but missing")
    for name in sorted(os.listdir(os.path.join(out, "figures"))):
        if f"figures/{name}" not in referenced:
            fail(f"figures/{name}: drawn but referenced by no document (.tex or .md)")
    if not referenced:
        fail("the report references no figure at all")


def check_page_box(out, doc):
    pdf = os.path.join(out, f"{doc}.pdf")
    bbox = subprocess.run(["pdftotext", "-bbox", pdf, "-"], capture_output=True, text=True,
                          check=True).stdout
    margin = MARGIN_CM / 2.54 * 72
    outside = 0
    for number, page in enumerate(re.split(r"<page ", bbox)[1:], start=1):
        size = re.match(r'width="([\d.]+)" height="([\d.]+)"', page)
        width, height = float(size.group(1)), float(size.group(2))
        for x0, y0, x1, y1, word in re.findall(
                r'<word xMin="([\d.-]+)" yMin="([\d.-]+)" xMax="([\d.-]+)" yMax="([\d.-]+)">'
                r'([^<]*)</word>', page):
            if (float(x0) < margin or float(y0) < margin or float(x1) > width - margin
                    or float(y1) > height - margin):
                outside += 1
                if outside <= 5:
                    fail(f"{doc}.pdf page {number}: text '{word}' at ({x0}, {y0})-({x1}, {y1}) "
                         f"is within {MARGIN_CM} cm of the page edge ({width} x {height} pt)")
    if outside > 5:
        fail(f"{doc}.pdf: {outside - 5} more words near or outside the page edge")

    # The images: what pdftotext does not see (a figure or a rule running off the page).
    images = os.path.join(out, f"pages-{doc}")
    os.makedirs(images)
    subprocess.run(["pdftoppm", "-gray", "-r", str(DPI), pdf, os.path.join(images, "p")],
                   check=True)
    strip = max(1, int(MARGIN_CM / 2.54 * DPI))
    for name in sorted(os.listdir(images)):
        with open(os.path.join(images, name), "rb") as f:
            data = f.read()
        header = re.match(rb"P5\s+(\d+)\s+(\d+)\s+(\d+)\s", data)
        w, h = int(header.group(1)), int(header.group(2))
        pixels = data[header.end():]
        inked = []
        for y in range(h):
            row = pixels[y * w:(y + 1) * w]
            if y < strip or y >= h - strip:
                if min(row) < 128:
                    inked.append(y)
            elif min(row[:strip]) < 128 or min(row[w - strip:]) < 128:
                inked.append(y)
        if inked:
            fail(f"{doc}.pdf {name}: ink within {MARGIN_CM} cm of the page edge "
                 f"(rows {inked[0]}-{inked[-1]} of {h} at {DPI} dpi)")


def github_anchor(text):
    """GitHub's heading anchor: markup dropped, lower case, anything but letters, marks, digits,
    connector punctuation, spaces and hyphens removed, spaces made hyphens."""
    text = re.sub(r"[`*]", "", text).lower()
    kept = "".join(c for c in text
                   if c in " -" or unicodedata.category(c)[0] in "LMN" or
                   unicodedata.category(c) == "Pc")
    return kept.replace(" ", "-")


def markdown_anchors(lines):
    anchors = set()
    seen = {}
    fenced = False
    for line in lines:
        if line.startswith("```"):
            fenced = not fenced
        m = re.match(r"(#{1,6}) (.*)$", line)
        if m and not fenced:
            anchor = github_anchor(m.group(2))
            n = seen.get(anchor, 0)
            seen[anchor] = n + 1
            anchors.add(anchor if n == 0 else f"{anchor}-{n}")
        if not fenced:
            anchors.update(re.findall(r'<a id="([^"]+)"></a>', line))
    return anchors


def check_markdown(out, doc):
    name = f"{doc}.md"
    lines = read(out, name).split("\n")
    anchors = markdown_anchors(lines)
    links = re.findall(r"\]\(#([^)]+)\)", "\n".join(lines))
    if "contents" not in anchors or not links:
        fail(f"{name}: no table of contents")
    for link in links:
        if link not in anchors:
            fail(f"{name}: link #{link} matches no heading's anchor")

    # Tables: a blank line before and after, and no column empty in every row.
    fenced = False
    i = 0
    while i < len(lines):
        if lines[i].startswith("```"):
            fenced = not fenced
        if fenced or not lines[i].startswith("|"):
            i += 1
            continue
        start = i
        while i < len(lines) and lines[i].startswith("|"):
            i += 1
        if start > 0 and lines[start - 1].strip():
            fail(f"{name} line {start + 1}: a table without a blank line before it")
        if i < len(lines) and lines[i].strip():
            fail(f"{name} line {i + 1}: text right after a table (GitHub runs it into the "
                 f"table): {lines[i][:60]}")
        rows = [re.split(r"(?<!\\)\|", row.strip())[1:-1] for row in lines[start:i]]
        if len(rows) < 3:
            continue
        header, body = rows[0], rows[2:]
        for c in range(len(header)):
            if all(c >= len(r) or not r[c].strip() for r in body):
                fail(f"{name} line {start + 1}: column {c + 1} "
                     f"('{header[c].strip()}') is empty in every row")


def pdf_text(out, doc, first=None, last=None):
    command = ["pdftotext", "-layout"]
    if first:
        command += ["-f", str(first), "-l", str(last or first)]
    return subprocess.run(command + [os.path.join(out, f"{doc}.pdf"), "-"],
                          capture_output=True, text=True, check=True).stdout


def check_article(out):
    """The article's length, its first page and its commands."""
    info = subprocess.run(["pdfinfo", os.path.join(out, "report.pdf")], capture_output=True,
                          text=True, check=True).stdout
    pages = int(re.search(r"^Pages:\s+(\d+)", info, flags=re.M).group(1))
    if pages > MAX_ARTICLE_PAGES:
        fail(f"report.pdf: {pages} pages, more than the article's {MAX_ARTICLE_PAGES}")
    first = pdf_text(out, "report", 1)
    if "Abstract" not in first or "We reproduce" not in " ".join(first.split()):
        fail("report.pdf: the abstract does not start on page 1")
    # Every command of the Markdown's sh blocks, comments dropped, in the PDF's text as typed
    # (white space aside, where LaTeX may break a line).
    md = read(out, "report.md")
    text = re.sub(r"\s+", "", pdf_text(out, "report"))
    commands = []
    for block in re.findall(r"^```sh\n(.*?)^```", md, flags=re.M | re.S):
        for line in block.split("\n"):
            command = re.sub(r"\s+#.*$", "", line).strip()
            if command:
                commands.append(command)
    if not commands:
        fail("report.md: no command in an sh block")
    for command in commands:
        if re.sub(r"\s+", "", command) not in text:
            fail(f"report.pdf: the command `{command}` of report.md is not in the PDF as typed")


def check_type_size(out):
    """No text, a table's least of all, below 7 pt (\\scriptsize in a 10 pt document)."""
    for doc in DOCUMENTS:
        tex = read(out, f"{doc}.tex")
        for m in re.finditer(r"\\tiny\b|\\fontsize\{([\d.]+)", tex):
            if m.group(0).startswith("\\tiny") or float(m.group(1)) < 7:
                line = tex.count("\n", 0, m.start()) + 1
                fail(f"{doc}.tex line {line}: type below 7 pt ({m.group(0)})")


def check_lists_of_tables(out):
    for doc in DOCUMENTS:
        path = os.path.join(out, ".tex-build", f"{doc}.lot")
        if not os.path.isfile(path):
            continue
        with open(path, encoding="latin-1") as f:
            numbers = re.findall(r"\\numberline \{([^}]*)\}", f.read())
        for number in sorted({n for n in numbers if numbers.count(n) > 1}):
            fail(f"{doc}.pdf: Table {number} is listed {numbers.count(number)} times in the list of "
                 "tables")


def tex_labels(tex):
    return set(re.findall(r"\\label\{([^}]+)\}", tex))


def check_cross_links(out):
    """Every link of one document into the other resolves there."""
    for doc, other in [("report", "companion"), ("companion", "report")]:
        md = read(out, f"{doc}.md")
        anchors = markdown_anchors(read(out, f"{other}.md").split("\n"))
        links = re.findall(rf"\]\({other}\.md#([^)]+)\)", md)
        for link in links:
            if link not in anchors:
                fail(f"{doc}.md: link {other}.md#{link} matches no heading of {other}.md")
        tex = read(out, f"{doc}.tex")
        labels = tex_labels(read(out, f"{other}.tex"))
        targets = re.findall(rf"\\href\{{{other}\.pdf\\#([^}}]+)\}}", tex)
        targets += re.findall(r"\\otherlabel\{([^}]+)\}", tex)
        for target in targets:
            if target not in labels:
                fail(f"{doc}.tex: link {other}.pdf#{target} names no label of {other}.tex")
    if not re.search(r"\]\(companion\.md#", read(out, "report.md")):
        fail("report.md: no link into companion.md")


def compare(a, b):
    names = [f"{d}.{ext}" for d in DOCUMENTS for ext in ["md", "tex", "pdf"]]
    names += [os.path.join("figures", n) for n in sorted(os.listdir(os.path.join(a, "figures")))]
    if sorted(os.listdir(os.path.join(a, "figures"))) != sorted(
            os.listdir(os.path.join(b, "figures"))):
        fail("two renders drew different sets of figure files")
    for name in names:
        with open(os.path.join(a, name), "rb") as f:
            first = f.read()
        with open(os.path.join(b, name), "rb") as f:
            second = f.read()
        if first != second:
            fail(f"{name}: two renders of the same dataset differ")


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    vaup, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    for tool in ["pdftotext", "pdftoppm", "pdfinfo", "latexmk", "pdflatex"]:
        if shutil.which(tool) is None:
            sys.exit(f"report_check: {tool} is missing (`make test` installs poppler-utils and "
                     "TeX Live: the Makefile's REPORT_PACKAGES)")
    keep = sys.argv[3] if len(sys.argv) == 4 else None
    tmp = keep or tempfile.mkdtemp(prefix="vaup-report-check-")
    try:
        first, second = os.path.join(tmp, "a"), os.path.join(tmp, "b")
        render(vaup, source, first)
        render(vaup, source, second)
        compare(first, second)
        check_figures(first)
        for doc in DOCUMENTS:
            check_log(first, doc)
            check_page_box(first, doc)
            check_markdown(first, doc)
        check_article(first)
        check_type_size(first)
        check_lists_of_tables(first)
        check_cross_links(first)
    finally:
        if not keep:
            shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print(f"report_check: {f}")
    if failures:
        print(f"report_check: {len(failures)} problem(s)")
        return 1
    print("report_check: the rendered report passes every check")
    return 0


if __name__ == "__main__":
    sys.exit(main())
