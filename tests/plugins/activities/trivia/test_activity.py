"""Whole Trivia games from the shipped policy, with the simulation's ground truth and with the
real paddle reader, and Trivia through the command line (schema, teaching, starter data)."""

from __future__ import annotations

import json
import subprocess
import sys
from collections import Counter
from importlib import resources

import pytest

from tangy_bt.runtime.session import Session, SessionSettings, default_policy
from tangy_bt.teaching.teacher_model import TeacherModel
from tangy_plugins.activities.trivia.residents import TriviaResident

#: "Question asked, no answer yet": the robot has just asked, at the front, nobody is asking for help.
JUST_ASKED = {"robot_behavior": "ask_question", "robot_location": "front", "question": "open", "answers": "none",
              "correct": "no", "hint": "not_given", "time": "early", "help": "not_requested"}
VISION = {"paddles": "vision", "help_requests": "vision"}


@pytest.fixture(scope="module")
def trivia(registry):
    return registry.activity("trivia")


@pytest.fixture(scope="module")
def starter_policy(trivia):
    return default_policy(trivia)


@pytest.fixture(scope="module")
def games(registry, trivia, starter_policy):
    """In the plain room, whose trips are straight: the game is under test, not the room."""
    played = []
    for seed in range(100):
        with Session(trivia, starter_policy, registry, SessionSettings(seed=seed, room=None)) as session:
            played.append((session, session.run()))
    return played


def test_a_hundred_games_all_end_with_goodbye_said_and_every_question_asked(games):
    assert all(ok for _, ok in games)
    for session, _ in games:
        game = session.game
        assert game.goodbye_said and game.asked == len(game.questions) == 10
        assert [e["number"] for e in session.events.of_type("reveal")] == list(range(1, 11))
        assert session.events.of_type("end")[-1]["outcome"] == "completed"


def test_after_asking_the_robot_waits_or_hints_as_often_as_the_scripted_teacher_documents(games, trivia):
    """The teacher's documented shares at "question asked, no answer yet", against what the
    policy learned from the starter demonstrations chose there, pooled over 100 games."""
    teacher = TeacherModel.load(trivia.scripted_teacher(), trivia.schema).distribution(JUST_ASKED)
    chosen = Counter(e["name"] for session, _ in games for e in session.events.of_type("behavior")
                     if e["state"] == JUST_ASKED)
    total = sum(chosen.values())
    assert total > 800 and set(chosen) == {"wait_for_answers", "give_hint"}
    for behavior in chosen:
        assert abs(chosen[behavior] / total - teacher[behavior]) <= 0.03, (behavior, chosen, teacher)


def test_residents_are_sometimes_wrong_sometimes_silent_and_some_ask_for_help(games):
    reveals = [e for session, _ in games for e in session.events.of_type("reveal")]
    assert any(e["answered"] < 6 for e in reveals) and any(e["answered"] == 6 for e in reveals)
    assert any(not e["right"] for e in reveals) and any(len(e["right"]) == e["answered"] for e in reveals)
    helped = [e for session, _ in games for e in session.events.of_type("behavior") if e["name"] == "navigate_to_player"]
    assert helped


def test_the_starter_demonstrations_are_labelled_as_the_projects_own_scripted_teacher(trivia):
    text = (resources.files("tangy_plugins.activities.trivia") / "data" / "starter_demonstrations.csv").read_text()
    assert {line.split(",")[-2] for line in text.splitlines()[1:]} == {"scripted (project)"}
    assert len(trivia.default_demonstrations()) > 30_000


@pytest.fixture(scope="module")
def vision_games(registry, trivia, starter_policy):
    """Games where the robot reads the paddles with the real detector on rendered frames; every
    paddle a resident really held up is recorded, to check no answer is credited wrongly."""
    held: list[tuple[str, str]] = []
    original = TriviaResident.hold_up

    def hold_up(self, letter, knew=False):
        held.append((self.id, letter))
        original(self, letter, knew)

    TriviaResident.hold_up = hold_up
    try:
        played = []
        for seed in range(20):
            held.clear()
            with Session(trivia, starter_policy, registry, SessionSettings(seed=seed, drivers=VISION)) as session:
                played.append((session, session.run(), list(held)))
    finally:
        TriviaResident.hold_up = original
    return played


def test_games_read_with_the_paddle_camera_complete_and_credit_only_real_answers(vision_games):
    assert all(ok for _, ok, _ in vision_games)
    for session, _, held in vision_games:
        credited = {(e["user"], e["letter"]) for e in session.events.of_type("answer")}
        assert credited and credited <= set(held)


def tangy(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "tangy_bt.cli", *args], capture_output=True, text=True, check=False,
                          timeout=600)


def test_the_schema_a_caregiver_reads_names_the_answers_hint_time_and_help():
    shown = json.loads(tangy("schema", "trivia", "--json").stdout)
    features = {f["name"]: f["values"] for f in shown["features"]}
    assert features["answers"] == ["none", "some", "all"] and features["time"] == ["none", "early", "late", "up"]
    assert {o["name"] for o in shown["options"]} == {"questions", "categories", "seconds"}


def test_a_game_with_options_from_the_command_line(tmp_path):
    done = tangy("run", "trivia", "--questions", "3", "--categories", "music,food", "--seconds", "30", "--seed", "2")
    assert done.returncode == 0, done.stderr
    assert "3 of 3 questions asked" in done.stdout and "about music" in done.stdout
    refused = tangy("run", "trivia", "--categories", "sport")
    assert refused.returncode == 2 and "no trivia category 'sport'" in refused.stderr


def test_teaching_trivia_at_the_prompt_offers_its_scenarios_and_auto_teaching_stores_games(tmp_path):
    script = ("scenarios\ndo greet\ndo ask_question\nstage answer_right p1\nstage nobody_answers\n"
              "do reveal_answer\nquit\n")
    prompt = subprocess.run([sys.executable, "-m", "tangy_bt.cli", "teach", "trivia", "--store", str(tmp_path / "t.db"),
                             "--teacher-id", "ann", "--skip-motion"], input=script, capture_output=True, text=True,
                            check=False, timeout=300)
    assert prompt.returncode == 0, prompt.stderr
    for scenario in ("answer_right", "answer_wrong", "nobody_answers", "ask_for_help"):
        assert scenario in prompt.stdout
    assert "answers=some, correct=yes" in prompt.stdout and "time=up" in prompt.stdout
    auto = tangy("teach", "trivia", "--auto", "--teacher", "scripted", "--games", "2", "--store", str(tmp_path / "t.db"))
    assert auto.returncode == 0 and "scripted demonstrated 2 games" in auto.stdout
