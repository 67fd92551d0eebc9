"""The API reference is built from the code (docs/build_api.py, pdoc) and cannot drift: it
builds without a warning, and every public class and function an activity may use has a
docstring for it to show."""

from __future__ import annotations

import importlib
import runpy
import warnings
from pathlib import Path

import pdoc
import pdoc.doc
import pytest

import tangy_bt

ROOT = Path(__file__).resolve().parents[1]
BUILD = runpy.run_path(str(ROOT / "docs" / "build_api.py"))["build"]


def undocumented(module_name: str) -> list[str]:
    """Public classes and functions defined in the module (not imported into it) without a docstring."""
    module = pdoc.doc.Module(importlib.import_module(module_name))
    missing = [module_name] if not module.docstring.strip() else []
    return missing + [m.fullname for m in module.members.values()
                      if not m.name.startswith("_") and m.modulename == module_name
                      and isinstance(m, (pdoc.doc.Class, pdoc.doc.Function)) and not m.docstring.strip()]


def test_the_reference_builds_without_a_warning_and_covers_every_plugin_api_module(tmp_path):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        BUILD(tmp_path)
    assert [str(w.message) for w in caught] == []
    built = {p.relative_to(tmp_path).with_suffix("").as_posix().replace("/", ".") for p in tmp_path.rglob("*.html")}
    assert set(tangy_bt.PLUGIN_API) <= built
    assert "tangy_register_activities" in (tmp_path / "tangy_bt" / "hookspecs.html").read_text(encoding="utf-8")


def test_a_warning_while_building_fails_the_build(tmp_path, monkeypatch):
    def warns(*modules, output_directory):
        warnings.warn("cannot parse this docstring", stacklevel=1)

    monkeypatch.setattr(pdoc, "pdoc", warns)
    with pytest.raises(UserWarning, match="cannot parse"):
        BUILD(tmp_path)


@pytest.mark.parametrize("module_name", tangy_bt.PLUGIN_API)
def test_every_public_class_and_function_of_the_plugin_api_has_a_docstring(module_name):
    assert undocumented(module_name) == []
