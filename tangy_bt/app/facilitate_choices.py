"""What the Facilitate form offers and remembers: the policies this facility trained (to choose
from, not to type) and the caregiver's last choices, kept per facility so the form opens as she
left it.

The trained policies are the facility's (:meth:`Facility.policies`); the choices are kept in
its folder (``FacilityFolder.form_choices``).
"""

from __future__ import annotations

import json
from typing import Any

from tangy_bt.atomic_files import write_text_atomic
from tangy_bt.errors import TangyError
from tangy_bt.facility import Facility
from tangy_bt.reading import read_json

#: The policy chooser's value for the activity's own demonstrations (no file).
BUILT_IN = ""
BUILT_IN_LABEL = "Built-in demonstrations"


def policy_options(facility: Facility, activity: str) -> dict[str, str]:
    """The chooser's options: the built-in demonstrations first, then the policies the facility
    trained, newest first (when, from how many demonstrations, by whom)."""
    return {BUILT_IN: BUILT_IN_LABEL, **{str(p.path): p.in_words() for p in facility.policies(activity)}}


def remembered(facility: Facility) -> dict[str, Any]:
    """The form's last choices in this facility ({} the first time, or when the file is damaged:
    the form then opens with its defaults, which is all the file is for)."""
    path = facility.folder.form_choices("facilitate")
    if not path.is_file():
        return {}
    try:
        document = read_json(path, what="the Facilitate form's last choices")
    except TangyError:
        return {}
    return document if isinstance(document, dict) else {}


def remember(facility: Facility, *, activity: str, policy: str, room: str, supervised: bool, supervisor: str,
             foxglove: bool = False, autonomy: str | None = None) -> None:
    """Keep the form's choices for next time; the policy per activity (each has its own)."""
    kept = remembered(facility)
    policies = kept.get("policies") if isinstance(kept.get("policies"), dict) else {}
    kept.update(activity=activity, room=room, supervised=supervised, supervisor=supervisor, foxglove=foxglove,
                policies={**policies, activity: policy}, **({"autonomy": autonomy} if autonomy else {}))
    path = facility.folder.form_choices("facilitate")
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(path, json.dumps(kept, indent=1))
