"""The study toolkit: score the paper's questionnaires, measure teaching and games from the
system's own files, correlate, and write a report (Sect. 5.3–5.4, Tables 2 and 4)."""
