#!/usr/bin/python3
"""Checks the relative links of the repository's markdown documentation.

Usage: check_doc_links.py [--root DIR] [FILE ...]

Without FILE arguments it checks README.md and docs/*.md under the root (default: the
repository this script sits in). For every inline link or image [text](target) and every link
reference definition [label]: target outside code:

  - http(s), mailto and other URLs with a scheme are not fetched (skipped);
  - the target file or directory must exist and lie inside the root (a path starting with '/'
    is relative to the root, as GitHub reads it);
  - a '#anchor' on a markdown target (or a bare '#anchor', the file itself) must be the slug of
    one of its headings by GitHub's rules (lowercase; punctuation removed except '-' and '_';
    each space becomes '-'; the second heading with the same slug gets '-1', the third '-2')
    or an explicit <a name="..."> / id="..." anchor; '#L12' or '#L12-L20' on another file must
    name lines it has.

Every problem is printed as FILE:LINE: message; the exit status is 1 if there is any, 0
otherwise, 2 for a usage error. With --expect-problem TEXT (repeatable) the check is run to
fail: the status is 0 only if there are exactly as many problems as expectations and each
problem contains its expectation's TEXT (the checker's own test, on a fixture with planted
broken links). Debian's python3, standard library only.
"""

import argparse
import os
import re
import sys
import unicodedata

HEADING = re.compile(r"^ {0,3}(#{1,6})[ \t]+(.*?)[ \t]*#*[ \t]*$")
SETEXT = re.compile(r"^ {0,3}(=+|-+)[ \t]*$")
REFERENCE = re.compile(r"^ {0,3}\[[^\]]+\]:[ \t]*<?([^\s>]+)>?")
FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
HTML_ANCHOR = re.compile(r"""<a\s[^>]*?(?:name|id)\s*=\s*["']([^"']+)["']""", re.IGNORECASE)
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
LINE_ANCHOR = re.compile(r"^L(\d+)(?:-L(\d+))?$")


def strip_code_spans(line):
    """The line with the contents of `code spans` blanked (their links are not links)."""
    out, i = [], 0
    while i < len(line):
        if line[i] == "`":
            j = i
            while j < len(line) and line[j] == "`":
                j += 1
            ticks = line[i:j]
            end = line.find(ticks, j)
            if end < 0:
                out.append(line[i:j])
                i = j
                continue
            out.append(" " * (end + len(ticks) - i))
            i = end + len(ticks)
        else:
            out.append(line[i])
            i += 1
    return "".join(out)


def heading_text(raw):
    """The text GitHub renders for a heading's markdown: code spans as they are, and outside
    them links as their text, no inline HTML tags, no emphasis marks."""
    parts = re.split(r"(`+)(.*?)\1", raw)
    text = []
    for k in range(0, len(parts), 3):
        plain = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", parts[k])
        plain = re.sub(r"<[^>]+>", "", plain)
        plain = re.sub(r"(?<![\w\\])(_{1,2})(?=\S)(.+?)(?<=\S)\1(?!\w)", r"\2", plain)
        text.append(plain)
        if k + 2 < len(parts):
            text.append(parts[k + 2])
    return "".join(text)


def slug(text):
    """GitHub's anchor of a heading with this rendered text (before de-duplication)."""
    out = []
    for ch in text.strip().lower():
        if ch in "-_" or ch == " ":
            out.append("-" if ch == " " else ch)
        elif unicodedata.category(ch)[0] in "LNM":
            out.append(ch)
    return "".join(out)


class Document:
    """A markdown file: its links (line, target) and anchors, outside fenced code."""

    def __init__(self, path):
        self.path = path
        self.links = []
        self.anchors = set()
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        counts = {}

        def add_heading(raw):
            base = slug(heading_text(raw))
            n = counts.get(base, 0)
            counts[base] = n + 1
            self.anchors.add(base if n == 0 else "%s-%d" % (base, n))

        fence = None
        previous = ""
        for number, line in enumerate(lines, start=1):
            m = FENCE.match(line)
            if fence is not None:
                if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence):
                    fence = None
                continue
            if m:
                fence = m.group(1)
                previous = ""
                continue
            for a in HTML_ANCHOR.findall(line):
                self.anchors.add(a)
            h = HEADING.match(line)
            if h:
                add_heading(h.group(2))
            elif SETEXT.match(line) and previous.strip() and not previous.startswith(" " * 4):
                add_heading(previous.strip())
            previous = line
            r = REFERENCE.match(line)
            if r:
                self.links.append((number, r.group(1)))
                continue
            for target in self._targets(strip_code_spans(line)):
                self.links.append((number, target))

    @staticmethod
    def _targets(line):
        """Targets of the inline links and images [text](target "title") on one line."""
        i = 0
        while True:
            i = line.find("](", i)
            if i < 0:
                return
            j = i + 2
            if j < len(line) and line[j] == "<":
                end = line.find(">", j)
                if end < 0:
                    return
                yield line[j + 1:end]
                i = end
                continue
            depth, k = 0, j
            while k < len(line):
                c = line[k]
                if c == "(":
                    depth += 1
                elif c == ")":
                    if depth == 0:
                        break
                    depth -= 1
                elif c in " \t" and depth == 0:
                    break
                k += 1
            target = line[j:k]
            if target:
                yield target
            i = k


def check(root, files):
    root = os.path.realpath(root)
    documents = {}

    def document(path):
        if path not in documents:
            documents[path] = Document(path)
        return documents[path]

    problems = []
    links = 0
    for name in files:
        path = os.path.realpath(os.path.join(root, name) if not os.path.isabs(name) else name)
        shown = os.path.relpath(path, root)
        doc = document(path)
        links += len(doc.links)
        for line, target in doc.links:
            where = "%s:%d" % (shown, line)
            if SCHEME.match(target):
                continue  # http(s), mailto, ...: not fetched
            file_part, _, anchor = target.partition("#")
            file_part = file_part.split("?", 1)[0]
            if not file_part:
                resolved = path
            elif file_part.startswith("/"):
                resolved = os.path.realpath(os.path.join(root, file_part.lstrip("/")))
            else:
                resolved = os.path.realpath(os.path.join(os.path.dirname(path), file_part))
            if os.path.commonpath([root, resolved]) != root:
                problems.append("%s: link '%s' points outside the repository" % (where, target))
                continue
            if not os.path.exists(resolved):
                problems.append("%s: link '%s': no such file '%s'" %
                                (where, target, os.path.relpath(resolved, root)))
                continue
            if not anchor:
                continue
            if resolved.endswith(".md") and os.path.isfile(resolved):
                if anchor not in document(resolved).anchors:
                    problems.append("%s: link '%s': no heading '#%s' in %s" %
                                    (where, target, anchor, os.path.relpath(resolved, root)))
                continue
            m = LINE_ANCHOR.match(anchor)
            if m and os.path.isfile(resolved):
                with open(resolved, encoding="utf-8", errors="replace") as f:
                    count = sum(1 for _ in f)
                last = int(m.group(2) or m.group(1))
                if not 1 <= int(m.group(1)) <= last <= count:
                    problems.append("%s: link '%s': %s has %d lines" %
                                    (where, target, os.path.relpath(resolved, root), count))
                continue
            problems.append("%s: link '%s': anchor '#%s' on a file that has no headings" %
                            (where, target, anchor))
    return problems, links


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser.add_argument("--root", default=here, help="repository root (default: %(default)s)")
    parser.add_argument("--expect-problem", action="append", default=[], metavar="TEXT",
                        help="expect a problem containing TEXT (repeatable): succeed only if "
                        "the problems are exactly the expected ones")
    parser.add_argument("files", nargs="*", help="markdown files (default: README.md docs/*.md)")
    args = parser.parse_args()
    root = args.root
    if not os.path.isdir(root):
        print("check_doc_links: no directory %s" % root, file=sys.stderr)
        return 2
    files = args.files
    if not files:
        files = [f for f in ["README.md"] if os.path.isfile(os.path.join(root, f))]
        docs = os.path.join(root, "docs")
        if os.path.isdir(docs):
            files += sorted(os.path.join("docs", f) for f in os.listdir(docs) if f.endswith(".md"))
    if not files:
        print("check_doc_links: no markdown files under %s" % root, file=sys.stderr)
        return 2
    problems, links = check(root, files)
    for p in problems:
        print(p)
    print("check_doc_links: %d file(s), %d link(s), %d problem(s)" %
          (len(files), links, len(problems)))
    if args.expect_problem:
        unmatched = list(problems)
        missing = []
        for text in args.expect_problem:
            hit = next((p for p in unmatched if text in p), None)
            if hit is None:
                missing.append(text)
            else:
                unmatched.remove(hit)
        for text in missing:
            print("check_doc_links: expected a problem containing '%s', none reported" % text)
        for p in unmatched:
            print("check_doc_links: unexpected problem: %s" % p)
        ok = not missing and not unmatched
        print("check_doc_links: %s" % ("every expected problem found, no other"
                                       if ok else "the expected problems were not found"))
        return 0 if ok else 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
