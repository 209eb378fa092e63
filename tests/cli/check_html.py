#!/usr/bin/python3
"""Check a report.html: balanced tags, every linked file present, a metrics table, a video."""
import os
import sys
from html.parser import HTMLParser

VOID = {"meta", "img", "br", "hr", "link", "input", "source"}


class Checker(HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.errors, self.links, self.tables, self.videos = [], [], [], 0, 0

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for key in ("src", "href"):
            if key in attrs:
                self.links.append(attrs[key])
        self.tables += tag == "table"
        self.videos += tag == "video"
        if tag not in VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"unexpected </{tag}> (open: {self.stack[-3:]})")
        else:
            self.stack.pop()


path = sys.argv[1]
checker = Checker()
checker.feed(open(path).read())
folder = os.path.dirname(path)
missing = [link for link in checker.links if not os.path.exists(os.path.join(folder, link))]
problems = checker.errors + [f"unclosed {t}" for t in checker.stack] + [f"missing {m}" for m in missing]
if checker.tables < 2:
    problems.append("no metrics table")
if checker.videos < 1:
    problems.append("no video")
if problems:
    sys.exit("; ".join(problems))
print(f"{len(checker.links)} links, {checker.tables} tables, {checker.videos} video(s)")
