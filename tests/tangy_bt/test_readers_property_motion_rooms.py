"""Random bytes given to the motion and room readers (BVH, skeleton CSV, room TOML, map YAML, the
map's PGM image): each gives a valid result or a TangyError, never another exception, never a
hang. Same shape as test_readers_property.py, whose table holds the other readers."""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tangy_bt.errors import TangyError
from tangy_bt.motion.bvh import read_bvh
from tangy_bt.motion.skeleton import read_csv
from tangy_bt.navigation.floor_plan import load as load_room
from tangy_bt.navigation.grid import read_ros

MAP_YAML = "image: map.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"


def _map_image(path: Path) -> object:
    """The bytes are the PGM a valid map YAML names."""
    path.rename(path.with_name("map.pgm"))
    (path.parent / "map.yaml").write_text(MAP_YAML)
    return read_ros(path.parent / "map.yaml")


#: (name, file name, reader, bytes that start a plausible file, so the fuzz gets past the first check)
READERS: list[tuple[str, str, Callable[[Path], object], bytes]] = [
    ("bvh", "clip.bvh", read_bvh, b"HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 "),
    ("skeleton csv", "clip.csv", read_csv, b"t,hips_x,hips_y,hips_z\n"),
    ("room toml", "room.toml", load_room, b"size = [10.0, 8.0]\nfront = [0.0, 0.5, 90]\n"),
    ("map yaml", "map.yaml", read_ros, b"image: map.pgm\nresolution: "),
    ("map pgm", "raw.pgm", _map_image, b"P5\n"),
]


def _read(reader: Callable[[Path], object], name: str, data: bytes) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / name
        path.write_bytes(data)
        try:
            reader(path)
        except TangyError:
            pass


@pytest.mark.parametrize("name, file_name, reader, start", READERS, ids=[r[0] for r in READERS])
@settings(max_examples=60, deadline=2000, derandomize=True)
@given(data=st.binary(max_size=400), prefixed=st.booleans())
def test_random_bytes_give_a_result_or_one_tangy_error(name, file_name, reader, start, data, prefixed):
    _read(reader, file_name, start + data if prefixed else data)


@pytest.mark.parametrize("name, file_name, reader, start", READERS, ids=[r[0] for r in READERS])
@settings(max_examples=40, deadline=2000, derandomize=True)
@given(text=st.text(alphabet=st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=300))
def test_random_text_gives_a_result_or_one_tangy_error(name, file_name, reader, start, text):
    _read(reader, file_name, start + text.encode("utf-8"))
