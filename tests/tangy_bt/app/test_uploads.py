"""Uploads are checked for size, suffix and content before anything is written, and kept only
in the facility's uploads folder under the app's own name."""

from __future__ import annotations

import pytest

from tangy_bt.app.uploads import check_upload, keep_upload
from tangy_bt.errors import TangyError
from tangy_bt.facility_folder import FacilityFolder

BVH = b"HIERARCHY\nROOT Hips\n{\n}\nMOTION\n"


def test_a_file_too_large_is_refused_by_its_size():
    with pytest.raises(TangyError, match=r"^big\.bvh is 2 MB; the largest file taken is 1 MB$"):
        check_upload("big.bvh", BVH + bytes(2 * 2**20), (".bvh",), max_bytes=2**20)


@pytest.mark.parametrize("name, data, message", [
    ("wave.bvh", b"\x89PNG\r\n\x1a\n....", "wave.bvh is not a .bvh file: it does not start with HIERARCHY"),
    ("wave.json", b"HIERARCHY", "wave.json is not a .json file: it is not JSON text"),
    ("wave.csv", b"\xff\xfe\x00bin", "wave.csv is not a .csv file: it is not comma-separated text"),
    ("wave.gif", b"GIF89a", r"wave.gif: choose a .bvh, .json, .csv file"),
    ("wave.bvh", b"", "wave.bvh is empty"),
])
def test_a_misleading_or_empty_file_is_named_with_what_is_wrong(name, data, message):
    with pytest.raises(TangyError, match=message):
        check_upload(name, data, (".bvh", ".json", ".csv"))


def test_a_kept_upload_never_leaves_the_facility_folder(tmp_path):
    kept = keep_upload(tmp_path, "../../../etc/pass wd.bvh", BVH, (".bvh",))
    assert kept.parent == FacilityFolder(tmp_path).uploads.resolve()
    assert kept.name.endswith("-pass_wd.bvh") and kept.read_bytes() == BVH
    with pytest.raises(TangyError):
        keep_upload(tmp_path, "x.bvh", b"not bvh", (".bvh",))
    assert list(FacilityFolder(tmp_path).uploads.iterdir()) == [kept]  # the refused one wrote nothing
