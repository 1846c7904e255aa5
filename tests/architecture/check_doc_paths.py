#!/usr/bin/env python3
"""Every path the README and docs/ name exists in the repository, and none points outside it.

A path is a `code span` or a markdown link target whose first part is a top-level folder of the
repository (components/..., tools/...), a folder of config/ (experiments/..., worlds/..., which
the tools resolve against config/), or a header named as its include path (runtime/service.hpp
for runtime/include/snake_dc/runtime/service.hpp). Globs, placeholders (<...>, {...}, $...) and
URLs are not paths. Prints file:line: what is wrong, and exits 1 if anything is.

usage: check_doc_paths.py REPOSITORY
"""
import glob
import os
import re
import sys

SPAN = re.compile(r"`([^`\s]+)`|\]\(([^)\s]+)\)")


def main():
    root = os.path.abspath(sys.argv[1])
    skip = {"build", "install", "log", "runs"}
    tops = {d for d in os.listdir(root) if os.path.isdir(os.path.join(root, d)) and d not in skip}
    config = {d for d in os.listdir(os.path.join(root, "config")) if os.path.isdir(os.path.join(root, "config", d))}
    headers = set()
    for h in glob.glob(os.path.join(root, "**", "include", "snake_dc", "**", "*.hpp"), recursive=True):
        if not any(part in skip for part in os.path.relpath(h, root).split(os.sep)):
            headers.add(h.split(os.sep + "include" + os.sep + "snake_dc" + os.sep, 1)[1])
    docs = ["README.md"] + sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs", "**", "*.md"),
                                                                              recursive=True))
    problems = []
    for doc in docs:
        text = open(os.path.join(root, doc), encoding="utf-8").read()
        for m in SPAN.finditer(text):
            span, link = m.group(1), m.group(2)
            name = (span or link).split("#")[0].rstrip(".,:;")
            line = text.count("\n", 0, m.start()) + 1
            where = "%s:%d" % (doc, line)
            if not name or "://" in name or name.startswith("mailto:") or any(c in name for c in "*<>{}$"):
                continue
            if name.startswith("../"):
                base = os.path.dirname(doc) if link else ""
                target = os.path.normpath(os.path.join(root, base, name))
                if not target.startswith(root + os.sep):
                    problems.append("%s: `%s` points outside the repository" % (where, name))
                    continue
                name = os.path.relpath(target, root)
            elif link and not name.startswith("/"):
                name = os.path.normpath(os.path.join(os.path.dirname(doc), name))
            first = name.split("/")[0]
            if name.endswith(".hpp") and name in headers:
                continue
            if first in tops or first == ".ci":
                if not os.path.exists(os.path.join(root, name)):
                    problems.append("%s: `%s` names no file or folder of the repository" % (where, name))
            elif first in config and "." in os.path.basename(name):
                if not os.path.exists(os.path.join(root, "config", name)):
                    problems.append("%s: `%s` names no file of config/" % (where, name))
    for p in problems:
        print(p)
    print("%d docs, %d paths that do not exist or point outside" % (len(docs), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
