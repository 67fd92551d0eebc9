"""Files a caregiver uploads: checked for size and for being what their name says, and kept
only inside the facility's folder under a name the app chose.

A browser sends whatever it is given: a 200 MB video named ``wave.bvh``, a photo renamed
``.csv``, a name like ``../../etc/passwd``. Nothing is written until the content has been
checked, and a refusal is one sentence naming the file and what is wrong with it. A body
larger than the largest upload never gets here: the server refuses it while it streams in
(:class:`tangy_bt.app.limits.BodyLimit`), so no more than that is ever read.
"""

from __future__ import annotations

import json
import re
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any

from tangy_bt.atomic_files import write_bytes_atomic
from tangy_bt.errors import TangyError
from tangy_bt.facility_folder import FacilityFolder

#: The largest recording or photo the app takes (a minute of 120 Hz BVH is about 5 MB).
MAX_UPLOAD_BYTES = 25 * 1024 * 1024


def _is_text(data: bytes) -> bool:
    try:
        data.decode("utf-8")
    except UnicodeDecodeError:
        return False
    return b"\x00" not in data


def _bvh(data: bytes) -> str | None:
    return None if data.lstrip()[:9].upper() == b"HIERARCHY" else "it does not start with HIERARCHY, as a BVH file does"


def _json(data: bytes) -> str | None:
    try:
        json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError):
        return "it is not JSON text"
    return None


def _csv(data: bytes) -> str | None:
    return None if _is_text(data) and b"," in data[:4096] else "it is not comma-separated text"


def _image(data: bytes) -> str | None:
    signatures = (b"\x89PNG\r\n\x1a\n", b"\xff\xd8\xff", b"RIFF")
    return None if data.startswith(signatures) else "it is not a PNG, JPEG or WebP picture"


def _video(data: bytes) -> str | None:
    looks = data[4:8] in (b"ftyp", b"moov") or data.startswith((b"RIFF", b"\x1a\x45\xdf\xa3"))
    return None if looks else "it is not an MP4, MOV, AVI or MKV video"


#: What a file of each suffix must look like: None, or the reason it does not.
CHECKS: dict[str, Callable[[bytes], str | None]] = {
    ".bvh": _bvh, ".json": _json, ".csv": _csv, ".png": _image, ".jpg": _image, ".jpeg": _image,
    ".webp": _image, ".mp4": _video, ".mov": _video, ".avi": _video, ".mkv": _video,
}


def check_upload(name: str, data: bytes, suffixes: tuple[str, ...], max_bytes: int = MAX_UPLOAD_BYTES) -> str:
    """The file's suffix, once size, suffix and content agree; else :class:`TangyError`."""
    shown = Path(name).name or "the file"
    suffix = Path(shown).suffix.lower()
    if len(data) > max_bytes:
        raise TangyError(f"{shown} is {len(data) / 2**20:.0f} MB; the largest file taken is "
                         f"{max_bytes / 2**20:.0f} MB")
    if suffix not in suffixes:
        raise TangyError(f"{shown}: choose a {', '.join(suffixes)} file")
    if not data:
        raise TangyError(f"{shown} is empty")
    reason = CHECKS[suffix](data)
    if reason is not None:
        raise TangyError(f"{shown} is not a {suffix} file: {reason}")
    return suffix


async def received(event: Any) -> tuple[str, bytes]:
    """The name and bytes of a NiceGUI upload, the uploader emptied again: the same file can be
    chosen twice, and its list keeps no (unlabelled) remove buttons."""
    data = await event.file.read()
    event.sender.reset()
    return event.file.name, data


def keep_upload(facility: Path, name: str, data: bytes, suffixes: tuple[str, ...],
                max_bytes: int = MAX_UPLOAD_BYTES) -> Path:
    """Check the file, then write it as ``FACILITY/uploads/<random>-<safe name>``."""
    suffix = check_upload(name, data, suffixes, max_bytes)
    folder = FacilityFolder(facility).uploads.resolve()
    stem = re.sub(r"[^A-Za-z0-9_-]+", "_", Path(Path(name).name).stem)[:40] or "upload"
    path = folder / f"{uuid.uuid4().hex[:8]}-{stem}{suffix}"  # the name is the app's: no path from the browser
    write_bytes_atomic(path, data)
    return path
