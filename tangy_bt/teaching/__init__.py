"""Teaching by demonstration: the session a teacher drives (from the prompt or the app), the
scripted teachers, and what to teach next."""
