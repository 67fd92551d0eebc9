"""Build the API reference for activity authors from the code's own docstrings: every module in
``tangy_bt.PLUGIN_API`` (the hook specifications, ``tangy_bt.hookspecs``, among them), with pdoc.

pdoc rather than Sphinx: it needs no configuration tree or stub pages to keep in step with the
code (it documents what the modules export, signatures and type hints included), and it builds
the whole API in seconds. pdoc has no ``-W``, so every warning is turned into an error here: a
docstring or annotation pdoc cannot read fails the build (``.ci/run`` builds it, and
``tests/test_api_reference.py`` does too).

    python docs/build_api.py docs/api      # then open docs/api/index.html
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import pdoc
import pdoc.render

import tangy_bt


def build(out: Path) -> None:
    """Write the reference into ``out``; raises on the first warning."""
    pdoc.render.configure(docformat="restructuredtext", show_source=False,
                          footer_text=f"tangy_bt {tangy_bt.__version__}: the API an activity plugin may use")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pdoc.pdoc(*tangy_bt.PLUGIN_API, output_directory=out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python docs/build_api.py OUT_FOLDER")
    build(Path(sys.argv[1]))
    print(f"API reference for {len(tangy_bt.PLUGIN_API)} modules in {sys.argv[1]}/index.html")
