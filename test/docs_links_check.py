#!/usr/bin/env python3
"""Every relative link and image in README.md and docs/*.md points at
a file that exists, and every #anchor at a heading of its page (GitHub's anchor rules).

Needs no build and no ROS: `python3 test/docs_links_check.py` (exit 1 and the broken links on
failure), or `python3 -m unittest discover -s test -p docs_links_check.py`.
"""
import glob
import os
import re
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^\s*```")
CODE_SPAN = re.compile(r"`[^`]*`")


def pages():
    return [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))


def prose_lines(path):
    """The lines outside fenced code blocks, with inline code spans removed."""
    in_fence = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if FENCE.match(line):
                in_fence = not in_fence
                continue
            if not in_fence:
                yield number, CODE_SPAN.sub("", line)


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    found, seen = set(), {}
    for _, line in prose_lines(path):
        match = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if not match:
            continue
        base = slug(match.group(2))
        count = seen.get(base, 0)
        seen[base] = count + 1
        found.add(base if count == 0 else "%s-%d" % (base, count))
    return found


def broken_links():
    problems = []
    for page in pages():
        for number, line in prose_lines(page):
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
                    continue
                path, _, anchor = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
                where = "%s:%d: %s" % (os.path.relpath(page, ROOT), number, target)
                if not os.path.exists(resolved):
                    problems.append(where + " (no such file)")
                elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                    problems.append(where + " (no such heading)")
    return problems


class DocsLinksTest(unittest.TestCase):
    def test_every_relative_link_resolves(self):
        self.assertEqual(broken_links(), [])


if __name__ == "__main__":
    broken = broken_links()
    for problem in broken:
        print(problem)
    links = sum(len(LINK.findall(line)) for page in pages() for _, line in prose_lines(page))
    print("%d pages, %d links, %d broken" % (len(pages()), links, len(broken)))
    sys.exit(1 if broken else 0)
