#!/usr/bin/env python3
"""Replaces the generated block between `<!-- NAME:begin ... -->` and `<!-- NAME:end -->` of a docs
page with the given text (the scripts that measure write their tables this way).

    docs_block.py PAGE NAME BEGIN_NOTE TEXT
"""
import re
import sys

page, name, note, body = sys.argv[1:5]
text = open(page).read()
block = f"<!-- {name}:begin ({note}) -->\n{body}\n<!-- {name}:end -->"
new, n = re.subn(rf"<!-- {name}:begin.*?<!-- {name}:end -->", lambda m: block, text, flags=re.S)
if n != 1:
    sys.exit(f"{page}: no {name} markers")
open(page, "w").write(new)
