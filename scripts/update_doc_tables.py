#!/usr/bin/env python3
"""Regenerates the key tables of docs/*.md from the declarations of the readers.

A generated table sits between two comments naming the command that prints it:

    <!-- generated: aiauv-sim schema scenario --markdown integrator -->
    | key | type | unit | default | meaning |
    ...
    <!-- end generated -->

    scripts/update_doc_tables.py build/aiauv-sim            rewrites every such table
    scripts/update_doc_tables.py build/aiauv-sim --check    exits 1 naming each table that differs

--root DIR reads DIR/docs/*.md instead of the repository's (the test of the check itself).
"""
import argparse
import pathlib
import re
import subprocess
import sys

BLOCK = re.compile(r"(<!-- generated: aiauv-sim (?P<args>[^>]*?) -->\n)(?P<body>.*?)(<!-- end generated -->)",
                   re.S)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("binary", help="the aiauv-sim executable")
    parser.add_argument("--check", action="store_true", help="compare only; exit 1 on a difference")
    parser.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parent.parent))
    opts = parser.parse_args()

    stale = []
    blocks = 0
    for doc in sorted(pathlib.Path(opts.root, "docs").glob("*.md")):
        text = doc.read_text(encoding="utf-8")

        def regenerate(m):
            nonlocal blocks
            blocks += 1
            args = m.group("args").split()
            out = subprocess.run([opts.binary] + args, capture_output=True, text=True)
            if out.returncode != 0:
                sys.exit(f"{doc}: `aiauv-sim {' '.join(args)}` failed ({out.returncode}): {out.stderr.strip()}")
            if out.stdout != m.group("body"):
                line = text.count("\n", 0, m.start()) + 1
                stale.append(f"{doc}:{line}: the table of `aiauv-sim {' '.join(args)}` differs from "
                             "the declarations")
            return m.group(1) + out.stdout + m.group(4)

        new = BLOCK.sub(regenerate, text)
        if not opts.check and new != text:
            doc.write_text(new, encoding="utf-8")
    if blocks == 0:
        sys.exit(f"no generated tables found under {opts.root}/docs")
    if opts.check and stale:
        print("\n".join(stale), file=sys.stderr)
        print("regenerate them with: scripts/update_doc_tables.py build/aiauv-sim", file=sys.stderr)
        return 1
    if not opts.check:
        print(f"update_doc_tables: {blocks} tables, {len(stale)} rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main())
