"""``tangy new activity NAME``: a pip-installable activity plugin to start from.

The package is written from the templates in :mod:`tangy_bt.templates` (the activity, its
behaviors, a game engine with simulated players, a scripted teacher, starter
demonstrations and a test that plays whole games), so that right after ``pip install DIR``
``tangy run NAME`` plays and the package's own ``pytest`` passes.
"""

from __future__ import annotations

import argparse
import keyword
import re
from importlib import resources
from pathlib import Path

from tangy_bt.atomic_files import write_bytes_atomic, write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.registry import PluginRegistry

NAME = re.compile(r"^[a-z][a-z0-9_]{1,30}$")


def add_parsers(sub: argparse._SubParsersAction, parser_class: type) -> None:
    new = sub.add_parser("new", help="start a new plugin package from a template")
    kinds = new.add_subparsers(dest="new_kind", required=True, parser_class=parser_class, metavar="KIND")
    activity = kinds.add_parser("activity", help="a pip-installable activity plugin that plays out of the box")
    activity.add_argument("name", help="the activity's name: lower-case letters, digits and _, e.g. charades")
    activity.add_argument("--title", help="the name people see (default: the name, capitalised)")
    activity.add_argument("--out", type=Path, help="the folder to create (default: ./tangy-NAME)")


def _fields(name: str, title: str) -> dict[str, str]:
    return {"{{name}}": name, "{{title}}": title, "{{package}}": f"tangy_{name}",
            "{{class_name}}": "".join(part.capitalize() for part in name.split("_"))}


def write_activity(name: str, out: Path, title: str | None = None) -> list[Path]:
    """Write the package; returns the files written. Refuses a bad name or a non-empty folder."""
    if not NAME.match(name) or keyword.iskeyword(name):
        raise TangyError(f"activity name {name!r}: use 2-31 lower-case letters, digits or _, starting with a letter")
    title = title or name.replace("_", " ").capitalize()
    if not title.strip() or any(ch in title for ch in '"\\{}\n'):
        raise TangyError(f"title {title!r}: give plain words (no quotes, braces or backslashes)")
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise TangyError(f"{out} already exists and is not an empty folder; choose another --out")
    fields = _fields(name, title)
    template = resources.files("tangy_bt.templates") / "activity"
    written = []
    with resources.as_file(template) as source:
        for path in sorted(p for p in Path(source).rglob("*") if p.is_file()):
            relative = path.relative_to(source)
            parts = [fields["{{package}}"] if part == "package" else part for part in relative.parts]
            target = out.joinpath(*parts)
            if path.suffix == ".tmpl":
                text = path.read_text(encoding="utf-8")
                for key, value in fields.items():
                    text = text.replace(key, value)
                target = target.with_suffix("")
                write_text_atomic(target, text)
            else:
                write_bytes_atomic(target, path.read_bytes())
            written.append(target)
    return written


def cmd_new(args: argparse.Namespace, registry: PluginRegistry) -> int:
    if args.name in registry.activity_names:
        raise TangyError(f"an activity named {args.name!r} is already installed; choose another name")
    out = args.out or Path(f"tangy-{args.name.replace('_', '-')}")
    written = write_activity(args.name, out, args.title)
    print(f"wrote {len(written)} files to {out}. Next:\n"
          f"  pip install -e '{out}[test]'\n"
          f"  tangy run {args.name}\n"
          f"  cd {out} && pytest\n"
          f"then change it into your activity: {out / 'README.md'} says where.")
    return 0
