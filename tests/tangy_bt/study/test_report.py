"""The Markdown report shows user-provided text as text: no HTML, no links, no extra columns."""

from __future__ import annotations

from tangy_bt.study import report, sus


def test_participant_ids_and_the_title_are_escaped_in_the_markdown(tmp_path, monkeypatch):
    monkeypatch.setattr(report, "charts_available", lambda: False)
    scores = [sus.SusScore("<img src=x onerror=alert(1)>|P1", {}, 70.0), sus.SusScore("[link](javascript:x)", {}, 50.0)]
    text = report.write(report.StudyData(sus=scores), tmp_path, title="<b>Pilot</b> | *one*").read_text()
    assert "<img" not in text and "<b>" not in text and "[link](" not in text
    assert "| \\[link\\](javascript:x) | 50.0 |" in text
    assert "# &lt;b&gt;Pilot&lt;/b&gt; \\| \\*one\\*" in text
    row = next(line for line in text.splitlines() if "onerror" in line)
    assert row.startswith("| &lt;img src=x onerror=alert(1)&gt;\\|P1 | 70.0 |")
    assert row.replace("\\|", "").count("|") == 5  # four columns, as the header has
