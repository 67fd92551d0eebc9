from __future__ import annotations

import csv
import errno
import os
from pathlib import Path

import pytest

from tangy_bt.atomic_files import WriteError, atomic_writer, write_bytes_atomic, write_text_atomic


def leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


def test_a_write_replaces_the_file_and_keeps_its_permissions(tmp_path):
    target = tmp_path / "policy.json"
    target.write_text("old", encoding="utf-8")
    target.chmod(0o640)
    write_text_atomic(target, "new")
    assert target.read_text(encoding="utf-8") == "new"
    assert target.stat().st_mode & 0o777 == 0o640
    assert leftovers(tmp_path) == []


def test_a_new_file_gets_the_usual_permissions_and_its_folders(tmp_path):
    target = tmp_path / "a" / "b" / "out.bin"
    write_bytes_atomic(target, b"\x00\x01")
    umask = os.umask(0)
    os.umask(umask)
    assert target.read_bytes() == b"\x00\x01"
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask


def test_a_full_disk_at_the_end_leaves_the_previous_file_and_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "residents.csv"
    target.write_text("name,seat\nAda,1\n", encoding="utf-8")

    def full(_fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(WriteError, match="disk is full"):
        write_text_atomic(target, "name,seat\nBob,2\n")
    assert target.read_text(encoding="utf-8") == "name,seat\nAda,1\n"
    assert leftovers(tmp_path) == []


def test_a_failure_in_the_middle_of_a_streamed_write_changes_nothing(tmp_path):
    target = tmp_path / "sheet.csv"
    target.write_text("kept\n", encoding="utf-8")
    with pytest.raises(RuntimeError), atomic_writer(target, newline="") as out:
        writer = csv.writer(out)
        writer.writerow(["half", "a", "sheet"])
        raise RuntimeError("the process is interrupted here")
    assert target.read_text(encoding="utf-8") == "kept\n"
    assert leftovers(tmp_path) == []


def test_a_real_full_disk_keeps_the_previous_file(small_disk):
    target = small_disk / "policy.json"
    write_text_atomic(target, "the previous policy")
    with pytest.raises(WriteError, match=f"cannot write {target}: the disk is full"):
        write_bytes_atomic(target, b"x" * 1024 * 1024)
    assert target.read_text(encoding="utf-8") == "the previous policy"
    assert leftovers(small_disk) == []


@pytest.mark.parametrize("target", ["/dev/full", "/dev/null"])
def test_a_device_is_refused_never_replaced(target):
    before = os.stat(target)
    with pytest.raises(WriteError, match="not a regular file"):
        write_text_atomic(target, "x")
    after = os.stat(target)
    assert (after.st_rdev, after.st_ino) == (before.st_rdev, before.st_ino)
    assert leftovers(Path("/dev")) == []


def test_a_folder_is_refused_in_one_line(tmp_path):
    with pytest.raises(WriteError, match="it is a folder"):
        write_text_atomic(tmp_path, "x")


def test_a_link_is_kept_and_its_target_rewritten(tmp_path):
    real = tmp_path / "real.json"
    real.write_text("old", encoding="utf-8")
    link = tmp_path / "link.json"
    link.symlink_to(real)
    write_text_atomic(link, "new")
    assert link.is_symlink() and real.read_text(encoding="utf-8") == "new"


def test_a_read_only_folder_says_so(tmp_path, make_read_only):
    folder = make_read_only(tmp_path / "facility")
    with pytest.raises(WriteError, match=f"the folder {folder} is read-only"):
        write_text_atomic(folder / "behaviors" / "bingo" / "wave.json", "{}")
    assert list(folder.iterdir()) == []


def test_only_whole_file_modes(tmp_path):
    with pytest.raises(ValueError), atomic_writer(tmp_path / "x", "a"):
        pass
