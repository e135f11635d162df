#!/usr/bin/env python3
"""Prints every command of the ```sh / ```bash / ```shell / ```console blocks of the given Markdown
files, one per line as FILE:LINE<TAB>COMMAND, for doc_examples_test.sh.

- A line ending in a backslash continues on the next one (joined with one space).
- A comment (# at the start of a word, outside quotes) is dropped, so is a line that is only one.
- A leading "$ " prompt is dropped; in a console block only such lines are commands (the rest is output).
- Blanks outside quotes are collapsed to one space, so the test's tables can name a command exactly.
"""
import re
import sys

SHELL_BLOCKS = {"sh", "bash", "shell", "console"}
FENCE = re.compile(r"^\s*(```|~~~)\s*([\w+-]*)")


def strip_comment(line):
    """The line without its comment and with blanks outside quotes collapsed."""
    out, quote = [], None
    for i, c in enumerate(line):
        if quote:
            out.append(c)
            if c == quote:
                quote = None
        elif c in "'\"":
            quote = c
            out.append(c)
        elif c == "#" and (i == 0 or line[i - 1] in " \t"):
            break
        elif c in " \t":
            if out and out[-1] != " ":
                out.append(" ")
        else:
            out.append(c)
    return "".join(out).strip()


def commands(path):
    lang, pending, start = None, "", 0
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            fence = FENCE.match(line)
            if fence:
                lang = None if lang is not None else fence.group(2).lower()
                continue
            if lang not in SHELL_BLOCKS:
                continue
            if not pending:
                start = number
                text = line.strip()
                if text.startswith("$ "):
                    text = text[2:]
                elif lang == "console":
                    continue
                line = text
            if line.endswith("\\"):
                pending += line[:-1] + " "
                continue
            command = strip_comment(pending + line)
            pending = ""
            if command:
                yield start, command


def main(paths):
    for path in paths:
        for number, command in commands(path):
            print(f"{path}:{number}\t{command}")


if __name__ == "__main__":
    main(sys.argv[1:])
